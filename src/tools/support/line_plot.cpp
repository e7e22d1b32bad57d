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

}  // namespace

cv::Mat drawLinePlot(const std::vector<PlotSeries>& series, const PlotLabels& labels, const cv::Size& size,
                     bool equal_aspect, const cv::Point2d& highlight) {
  cv::Mat image(size, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(kMarginLeft_px, kMarginTop_px, size.width - kMarginLeft_px - kMarginRight_px,
                      size.height - kMarginTop_px - kMarginBottom_px);
  Range x, y;
  for (const PlotSeries& s : series) {
    for (const cv::Point2d& p : s.points) {
      x.add(p.x);
      y.add(p.y);
    }
  }
  if (x.lo > x.hi) {
    x = {0.0, 1.0};
    y = {0.0, 1.0};
  }
  x = x.padded();
  y = y.padded();
  if (equal_aspect) {
    // Grow the narrower range so that both axes have the same metres per pixel.
    const double per_px = std::max(x.span() / area.width, y.span() / area.height);
    const double cx = 0.5 * (x.lo + x.hi), cy = 0.5 * (y.lo + y.hi);
    x = {cx - 0.5 * per_px * area.width, cx + 0.5 * per_px * area.width};
    y = {cy - 0.5 * per_px * area.height, cy + 0.5 * per_px * area.height};
  }
  const auto toPixel = [&](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(area.x + (p.x - x.lo) / x.span() * area.width)),
                     static_cast<int>(std::lround(area.y + area.height - (p.y - y.lo) / y.span() * area.height)));
  };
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
  cv::rectangle(image, area, kBlack);
  // Series and legend.
  int legend_v = area.y + 20;
  for (const PlotSeries& s : series) {
    std::vector<cv::Point> pixels;
    for (const cv::Point2d& p : s.points) pixels.push_back(toPixel(p));
    if (pixels.size() > 1) cv::polylines(image, pixels, false, s.colour, 2, cv::LINE_AA);
    if (s.markers)
      for (const cv::Point& p : pixels) cv::circle(image, p, 4, s.colour, 2, cv::LINE_AA);
    if (!s.label.empty()) {
      const int u = area.x + area.width - 190;
      cv::line(image, {u, legend_v - 5}, {u + 30, legend_v - 5}, s.colour, 2, cv::LINE_AA);
      putText(image, s.label, {u + 38, legend_v});
      legend_v += 22;
    }
  }
  if (std::isfinite(highlight.x) && std::isfinite(highlight.y)) {
    const cv::Point p = toPixel(highlight);
    cv::rectangle(image, {p.x - 5, p.y - 5}, {p.x + 5, p.y + 5}, kBlack, 2);
  }
  putText(image, labels.title, {size.width / 2, 30}, 0.65, Align::kCentre);
  putText(image, labels.x_label, {area.x + area.width / 2, size.height - 15}, 0.55, Align::kCentre);
  // The y label stands rotated along the axis.
  int baseline = 0;
  const cv::Size extent = cv::getTextSize(labels.y_label, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &baseline);
  cv::Mat label(extent.height + baseline + 4, extent.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, labels.y_label, {2, extent.height + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kBlack, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = std::max(0, area.y + area.height / 2 - label.rows / 2);
  if (label.rows <= size.height - top && label.cols < kMarginLeft_px) {
    label.copyTo(image(cv::Rect(0, top, label.cols, label.rows)));
  }
  return image;
}

}  // namespace oneshot_calib::tools
