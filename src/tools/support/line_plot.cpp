#include "line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>


namespace oneshot_calib::tools {
namespace {

constexpr int kMarginLeft_px = 90, kMarginRight_px = 30, kMarginTop_px = 50, kMarginBottom_px = 60;
const cv::Scalar kBlack{0, 0, 0}, kGrey{215, 215, 215};

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double value) {
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  double span() const { return hi - lo; }
  /// Padded by 5 % and never empty.
  Range padded() const {
    Range r = *this;
    if (!(r.span() > 0.0)) {
      const double half = std::max(std::abs(r.lo) * 0.05, 1e-9);
      r.lo -= half;
      r.hi += half;
    }
    const double pad = 0.05 * r.span();
    r.lo -= pad;
    r.hi += pad;
    return r;
  }
};

/// A round tick step (1, 2 or 5 times a power of ten) giving about `count` ticks.
double tickStep(const Range& range, int count) {
  const double raw = range.span() / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0}) {
    if (factor * power >= raw) return factor * power;
  }
  return 10.0 * power;
}

std::string tickText(double value, double step) {
  char text[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(text, sizeof(text), "%.*f", decimals, std::abs(value) < step * 1e-6 ? 0.0 : value);
  return text;
}

enum class Align { kLeft, kCentre, kRight };

void putText(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.5, Align align = Align::kLeft) {
  int baseline = 0;
  const cv::Size extent = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  if (align == Align::kCentre) at.x -= extent.width / 2;
  if (align == Align::kRight) at.x -= extent.width;
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 1, cv::LINE_AA);
}

/// An axis label standing rotated along a vertical axis, its left edge at u.
void putVerticalLabel(cv::Mat& image, const std::string& text, int u, int centre_v, int max_width) {
  int baseline = 0;
  const cv::Size extent = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &baseline);
  cv::Mat label(extent.height + baseline + 4, extent.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, text, {2, extent.height + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kBlack, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = std::max(0, centre_v - label.rows / 2);
  if (label.rows <= image.rows - top && label.cols < max_width && u + label.cols <= image.cols) {
    label.copyTo(image(cv::Rect(u, top, label.cols, label.rows)));
  }
}

void dashedLine(cv::Mat& image, cv::Point from, cv::Point to, const cv::Scalar& colour) {
  const double length = std::hypot(to.x - from.x, to.y - from.y);
  for (double s = 0.0; s < length; s += 12.0) {
    const double e = std::min(length, s + 7.0);
    const auto at = [&](double t) {
      return cv::Point(static_cast<int>(from.x + (to.x - from.x) * t / length),
                       static_cast<int>(from.y + (to.y - from.y) * t / length));
    };
    cv::line(image, at(s), at(e), colour, 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat drawLinePlot(const std::vector<PlotSeries>& series, const PlotLabels& labels, const cv::Size& size,
                     bool equal_aspect, const cv::Point2d& highlight,
                     const std::vector<PlotVerticalLine>& vertical_lines, const std::string& y2_label) {
  cv::Mat image(size, CV_8UC3, cv::Scalar(255, 255, 255));
  bool second_axis = false;
  for (const PlotSeries& s : series) second_axis = second_axis || s.right_axis;
  const int margin_right = second_axis ? kMarginLeft_px : kMarginRight_px;
  const cv::Rect area(kMarginLeft_px, kMarginTop_px, size.width - kMarginLeft_px - margin_right,
                      size.height - kMarginTop_px - kMarginBottom_px);
  Range x, y, y2;
  for (const PlotSeries& s : series) {
    for (const cv::Point2d& p : s.points) {
      x.add(p.x);
      (s.right_axis ? y2 : y).add(p.y);
    }
  }
  for (const PlotVerticalLine& line : vertical_lines) x.add(line.x);
  if (x.lo > x.hi) x = {0.0, 1.0};
  if (y.lo > y.hi) y = {0.0, 1.0};
  if (y2.lo > y2.hi) y2 = {0.0, 1.0};
  x = x.padded();
  y = y.padded();
  y2 = y2.padded();
  if (equal_aspect) {
    // Grow the narrower range so that both axes have the same metres per pixel.
    const double per_px = std::max(x.span() / area.width, y.span() / area.height);
    const double cx = 0.5 * (x.lo + x.hi), cy = 0.5 * (y.lo + y.hi);
    x = {cx - 0.5 * per_px * area.width, cx + 0.5 * per_px * area.width};
    y = {cy - 0.5 * per_px * area.height, cy + 0.5 * per_px * area.height};
  }
  const auto toPixelOn = [&](const cv::Point2d& p, const Range& vertical) {
    return cv::Point(
        static_cast<int>(std::lround(area.x + (p.x - x.lo) / x.span() * area.width)),
        static_cast<int>(std::lround(area.y + area.height - (p.y - vertical.lo) / vertical.span() * area.height)));
  };
  const auto toPixel = [&](const cv::Point2d& p) { return toPixelOn(p, y); };
  // Grid, ticks and tick labels.
  const double x_step = tickStep(x, 8), y_step = tickStep(y, 6);
  for (double t = std::ceil(x.lo / x_step) * x_step; t <= x.hi; t += x_step) {
    const int u = toPixel({t, y.lo}).x;
    cv::line(image, {u, area.y}, {u, area.y + area.height}, kGrey);
    putText(image, tickText(t, x_step), {u, area.y + area.height + 18}, 0.45, Align::kCentre);
  }
  for (double t = std::ceil(y.lo / y_step) * y_step; t <= y.hi; t += y_step) {
    const int v = toPixel({x.lo, t}).y;
    cv::line(image, {area.x, v}, {area.x + area.width, v}, kGrey);
    putText(image, tickText(t, y_step), {area.x - 6, v + 5}, 0.45, Align::kRight);
  }
  if (second_axis) {
    const double y2_step = tickStep(y2, 6);
    for (double t = std::ceil(y2.lo / y2_step) * y2_step; t <= y2.hi; t += y2_step) {
      const int v = toPixelOn({x.lo, t}, y2).y;
      cv::line(image, {area.x + area.width - 5, v}, {area.x + area.width, v}, kBlack);
      putText(image, tickText(t, y2_step), {area.x + area.width + 6, v + 5}, 0.45);
    }
  }
  cv::rectangle(image, area, kBlack);
  // Vertical lines, series and legend.
  int legend_v = area.y + 20;
  const int legend_u = area.x + area.width - 190;
  for (const PlotVerticalLine& line : vertical_lines) {
    const int u = toPixel({line.x, y.lo}).x;
    dashedLine(image, {u, area.y}, {u, area.y + area.height}, line.colour);
    if (!line.label.empty()) {
      dashedLine(image, {legend_u, legend_v - 5}, {legend_u + 30, legend_v - 5}, line.colour);
      putText(image, line.label, {legend_u + 38, legend_v});
      legend_v += 22;
    }
  }
  for (const PlotSeries& s : series) {
    std::vector<cv::Point> pixels;
    for (const cv::Point2d& p : s.points) pixels.push_back(toPixelOn(p, s.right_axis ? y2 : y));
    if (pixels.size() > 1) cv::polylines(image, pixels, false, s.colour, 2, cv::LINE_AA);
    if (s.markers)
      for (const cv::Point& p : pixels) cv::circle(image, p, 4, s.colour, 2, cv::LINE_AA);
    if (!s.label.empty()) {
      cv::line(image, {legend_u, legend_v - 5}, {legend_u + 30, legend_v - 5}, s.colour, 2, cv::LINE_AA);
      putText(image, s.label, {legend_u + 38, legend_v});
      legend_v += 22;
    }
  }
  if (std::isfinite(highlight.x) && std::isfinite(highlight.y)) {
    const cv::Point p = toPixel(highlight);
    cv::rectangle(image, {p.x - 5, p.y - 5}, {p.x + 5, p.y + 5}, kBlack, 2);
  }
  putText(image, labels.title, {size.width / 2, 30}, 0.65, Align::kCentre);
  putText(image, labels.x_label, {area.x + area.width / 2, size.height - 15}, 0.55, Align::kCentre);
  putVerticalLabel(image, labels.y_label, 0, area.y + area.height / 2, kMarginLeft_px);
  if (second_axis)
    putVerticalLabel(image, y2_label, size.width - 28, area.y + area.height / 2, margin_right);
  return image;
}

}  // namespace oneshot_calib::tools
