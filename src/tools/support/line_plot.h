#pragma once
/// Line plots as PNG-ready images (OpenCV drawing only): axes with round tick values,
/// axis labels, a title, a legend, one polyline per series and optional point markers.
/// For the tools' figures (evaluate_odometry's trajectories and error curves, sensitivity's
/// curves with a second axis and sigma lines).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace oneshot_calib::tools {

struct PlotSeries {
  std::vector<cv::Point2d> points;  ///< in data units
  cv::Scalar colour{200, 80, 0};    ///< BGR
  std::string label;                ///< legend entry; empty: none
  bool markers = false;             ///< a small circle at every point
  bool right_axis = false;          ///< against the second y axis (drawLinePlot's y2_label)
};

/// A dashed vertical line across the plot, e.g. a parameter's value +- sigma.
struct PlotVerticalLine {
  double x = 0.0;  ///< in data units
  cv::Scalar colour{0, 0, 0};
  std::string label;  ///< legend entry; empty: none
};

struct PlotLabels {
  std::string title;
  std::string x_label;
  std::string y_label;
};

/// Draws the series into a white image of `size` [px]. With equal_aspect one data unit is
/// as long on both axes (trajectories seen from above). Marks `highlight` (if finite),
/// e.g. a trajectory's start, with a black square. Series with right_axis have a y axis
/// of their own on the right, labelled y2_label (not with equal_aspect).
cv::Mat drawLinePlot(const std::vector<PlotSeries>& series, const PlotLabels& labels, const cv::Size& size,
                     bool equal_aspect = false, const cv::Point2d& highlight = {NAN, NAN},
                     const std::vector<PlotVerticalLine>& vertical_lines = {}, const std::string& y2_label = "");


}  // namespace oneshot_calib::tools
