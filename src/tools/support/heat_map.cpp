#include "heat_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::tools {
namespace {

constexpr int kLeft = 90, kRight = 130, kTop = 50, kBottom = 70;
const cv::Scalar kBlack(0, 0, 0), kGrey(190, 190, 190);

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

}  // namespace

cv::Mat drawHeatMap(const std::vector<HeatCell>& cells, const PlotLabels& labels, const cv::Size& size) {
  if (cells.empty()) throw core::InvalidInputError("a heat map needs at least one cell");
  std::set<double> xs_set, ys_set;
  double lo = INFINITY, hi = -INFINITY;
  const HeatCell* least = nullptr;
  for (const HeatCell& c : cells) {
    xs_set.insert(c.x);
    ys_set.insert(c.y);
    if (!std::isfinite(c.value)) continue;
    lo = std::min(lo, c.value);
    hi = std::max(hi, c.value);
    if (!least || c.value < least->value) least = &c;
  }
  const std::vector<double> xs(xs_set.begin(), xs_set.end()), ys(ys_set.begin(), ys_set.end());
  cv::Mat image(size, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(kLeft, kTop, size.width - kLeft - kRight, size.height - kTop - kBottom);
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
    const size_t i = std::lower_bound(xs.begin(), xs.end(), c.x) - xs.begin();
    const size_t j = std::lower_bound(ys.begin(), ys.end(), c.y) - ys.begin();
    if (std::isfinite(c.value)) cv::rectangle(image, cellRect(i, j), colour(c.value), cv::FILLED);
  }
  if (least) {
    const size_t i = std::lower_bound(xs.begin(), xs.end(), least->x) - xs.begin();
    const size_t j = std::lower_bound(ys.begin(), ys.end(), least->y) - ys.begin();
    cv::rectangle(image, cellRect(i, j), cv::Scalar(0, 0, 255), 2);
  }
  cv::rectangle(image, area, kBlack, 1);
  for (size_t i = 0; i < xs.size(); i += labelStride(xs.size()))
    putText(image, numberText(xs[i]), {cellRect(i, 0).x, area.br().y + 18}, 0.38);
  for (size_t j = 0; j < ys.size(); j += labelStride(ys.size()))
    putText(image, numberText(ys[j]), {4, cellRect(0, j).y + static_cast<int>(h / 2) + 4}, 0.38);
  putText(image, labels.title, {kLeft, 30}, 0.6);
  putText(image, labels.x_label, {area.x + area.width / 2 - 40, size.height - 18});
  putText(image, labels.y_label, {4, kTop - 8});
  // Colour bar with the range of the values.
  const cv::Rect bar(area.br().x + 20, area.y, 20, area.height);
  for (int r = 0; r < bar.height; ++r) {
    const double t = 1.0 - static_cast<double>(r) / std::max(1, bar.height - 1);
    cv::line(image, {bar.x, bar.y + r}, {bar.br().x, bar.y + r}, colour(lo + t * (hi - lo)));
  }
  cv::rectangle(image, bar, kBlack, 1);
  if (least) {
    putText(image, numberText(hi), {bar.x - 2, bar.y - 6}, 0.38);
    putText(image, numberText(lo), {bar.x - 2, bar.br().y + 16}, 0.38);
  }
  return image;
}

}  // namespace oneshot_calib::tools
