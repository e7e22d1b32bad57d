#include "heat_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::tools {
namespace {

constexpr int kLeft = 130, kRight = 150, kTop = 64, kLegendLine = 20;
const cv::Scalar kBlack(0, 0, 0), kGrey(190, 190, 190), kWhite(255, 255, 255);

std::string numberText(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

/// Every k-th of n labels so that at most ~10 are drawn.
int labelStride(size_t n) { return static_cast<int>(std::max<size_t>(1, (n + 9) / 10)); }

void putText(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 1, cv::LINE_AA);
}

size_t indexOf(const std::vector<double>& values, double v) {
  return std::lower_bound(values.begin(), values.end(), v) - values.begin();
}

}  // namespace

cv::Mat drawHeatMap(const std::vector<HeatCell>& cells, const HeatMapLabels& labels, const cv::Size& size,
                    const std::vector<HeatMark>& marks) {
  if (cells.empty()) throw core::InvalidInputError("a heat map needs at least one cell");
  std::set<double> xs_set, ys_set;
  double lo = INFINITY, hi = -INFINITY;
  for (const HeatCell& c : cells) {
    xs_set.insert(c.x);
    ys_set.insert(c.y);
    if (!std::isfinite(c.value)) continue;
    lo = std::min(lo, c.value);
    hi = std::max(hi, c.value);
  }
  const std::vector<double> xs(xs_set.begin(), xs_set.end()), ys(ys_set.begin(), ys_set.end());
  cv::Mat image(size, CV_8UC3, kWhite);
  const int bottom = 70 + kLegendLine * static_cast<int>(labels.legend.size());
  const cv::Rect area(kLeft, kTop, size.width - kLeft - kRight, size.height - kTop - bottom);
  const double w = static_cast<double>(area.width) / xs.size(), h = static_cast<double>(area.height) / ys.size();
  const auto cellRect = [&](size_t i, size_t j) {  // row j counted from the bottom
    return cv::Rect(cv::Point(area.x + static_cast<int>(i * w), area.y + static_cast<int>((ys.size() - 1 - j) * h)),
                    cv::Point(area.x + static_cast<int>((i + 1) * w), area.y + static_cast<int>((ys.size() - j) * h)));
  };
  // Colours: the viridis map of OpenCV over [lo, hi].
  cv::Mat ramp(1, 256, CV_8UC1);
  for (int k = 0; k < 256; ++k) ramp.at<uchar>(0, k) = static_cast<uchar>(k);
  cv::Mat colours;
  cv::applyColorMap(ramp, colours, cv::COLORMAP_VIRIDIS);
  const auto colour = [&](double value) {
    const double t = hi > lo ? (value - lo) / (hi - lo) : 0.0;
    const cv::Vec3b c = colours.at<cv::Vec3b>(0, std::clamp(static_cast<int>(std::lround(t * 255.0)), 0, 255));
    return cv::Scalar(c[0], c[1], c[2]);
  };
  cv::rectangle(image, area, kGrey, cv::FILLED);
  for (const HeatCell& c : cells) {
    const cv::Rect r = cellRect(indexOf(xs, c.x), indexOf(ys, c.y));
    if (std::isfinite(c.value)) cv::rectangle(image, r, colour(c.value), cv::FILLED);
    if (c.dotted)
      cv::circle(image, (r.tl() + r.br()) / 2, std::max(2, static_cast<int>(std::min(w, h) / 10)), kWhite,
                 cv::FILLED, cv::LINE_AA);
  }
  for (const HeatMark& m : marks)
    cv::rectangle(image, cellRect(indexOf(xs, m.x), indexOf(ys, m.y)), m.colour, 3);
  cv::rectangle(image, area, kBlack, 1);
  // Axes: the relative value, the absolute one (origin + relative) under or beside it.
  for (size_t i = 0; i < xs.size(); i += labelStride(xs.size())) {
    const int u = cellRect(i, 0).x + static_cast<int>(w / 2) - 12;
    putText(image, numberText(xs[i]), {u, area.br().y + 16}, 0.38);
    putText(image, numberText(labels.origin.x + xs[i]), {u - 10, area.br().y + 32}, 0.32);
  }
  for (size_t j = 0; j < ys.size(); j += labelStride(ys.size()))
    putText(image, numberText(ys[j]) + " (" + numberText(labels.origin.y + ys[j]) + ")",
            {4, cellRect(0, j).y + static_cast<int>(h / 2) + 4}, 0.36);
  putText(image, labels.plot.title, {10, 24}, 0.55);
  putText(image, labels.plot.x_label, {area.x + area.width / 2 - 120, area.br().y + 54});
  putText(image, labels.plot.y_label, {4, kTop - 12});
  for (size_t k = 0; k < labels.legend.size(); ++k)
    putText(image, labels.legend[k], {10, area.br().y + 54 + kLegendLine * static_cast<int>(k + 1)}, 0.42);
  // Colour bar with ticks at five levels and its label (the unit).
  const cv::Rect bar(area.br().x + 20, area.y, 20, area.height);
  for (int r = 0; r < bar.height; ++r) {
    const double t = 1.0 - static_cast<double>(r) / std::max(1, bar.height - 1);
    cv::line(image, {bar.x, bar.y + r}, {bar.br().x, bar.y + r}, colour(lo + t * (hi - lo)));
  }
  cv::rectangle(image, bar, kBlack, 1);
  if (std::isfinite(lo))
    for (int k = 0; k <= 4; ++k) {
      const int v = bar.br().y - static_cast<int>(std::lround(k / 4.0 * (bar.height - 1)));
      cv::line(image, {bar.br().x, v}, {bar.br().x + 4, v}, kBlack);
      putText(image, numberText(lo + k / 4.0 * (hi - lo)), {bar.br().x + 6, v + 4}, 0.36);
    }
  putText(image, labels.value_label, {bar.x - 20, bar.y - 8}, 0.4);
  return image;
}

}  // namespace oneshot_calib::tools
