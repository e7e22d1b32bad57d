#pragma once
/// Heat maps as PNG-ready images (OpenCV drawing only): a value over a grid of two
/// parameters, one coloured cell per grid point (viridis, low = dark), cells without a
/// value grey, dotted cells marked, chosen cells framed, axes labelled with the grid
/// values relative to an origin and absolute, and a colour bar with its unit. For
/// refine_calibration's objective over (fx, cx) and (cx, cy) slices.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "line_plot.h"

namespace oneshot_calib::tools {

struct HeatCell {
  double x = 0.0, y = 0.0;  ///< grid coordinates in data units, relative to HeatMapAxes::origin
  double value = 0.0;       ///< non-finite: no value (grey)
  bool dotted = false;      ///< a small dot in the cell (its meaning goes into the legend)
};

/// A cell framed in a colour, e.g. the best and the start.
struct HeatMark {
  double x = 0.0, y = 0.0;  ///< a cell's coordinates
  cv::Scalar colour{0, 0, 255};
};

struct HeatMapLabels {
  PlotLabels plot;            ///< title and the axes' names
  std::string value_label;    ///< the colour bar's name with its unit
  cv::Point2d origin{0, 0};   ///< absolute value of x = 0 and y = 0, printed under the relative one
  std::vector<std::string> legend;  ///< lines under the plot
};

/// Draws the cells (their distinct x and y values are the columns and rows: pass every
/// grid point, the ones without a value non-finite) into a white image of `size` [px].
/// Throws core::InvalidInputError for no cells.
cv::Mat drawHeatMap(const std::vector<HeatCell>& cells, const HeatMapLabels& labels, const cv::Size& size,
                    const std::vector<HeatMark>& marks = {});

}  // namespace oneshot_calib::tools
