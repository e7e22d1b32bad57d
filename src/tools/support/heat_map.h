#pragma once
/// Heat maps as PNG-ready images (OpenCV drawing only): a value over a grid of two
/// parameters, one coloured cell per grid point (viridis, low = dark), cells without a
/// value grey, the least value framed, axes labelled with the grid values and a colour
/// bar. For refine_calibration's objective over (fx, cx) and (cx, cy) slices.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "line_plot.h"

namespace oneshot_calib::tools {

struct HeatCell {
  double x = 0.0, y = 0.0;  ///< grid coordinates in data units
  double value = 0.0;       ///< non-finite: no value
};

/// Draws the cells (their distinct x and y values are the columns and rows) into a
/// white image of `size` [px]. Throws core::InvalidInputError for no cells.
cv::Mat drawHeatMap(const std::vector<HeatCell>& cells, const PlotLabels& labels, const cv::Size& size);

}  // namespace oneshot_calib::tools
