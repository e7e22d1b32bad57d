#pragma once
/// Every field of DetectorOptions by name, for code that sets options from named
/// values (the detector node's private parameters, config/detector.yaml). One list:
/// test_detector_option_fields checks it against the struct, the YAML file and the README.
#include "oneshot_calib/detection/board_detector.h"

namespace oneshot_calib::core {

/// Calls visit(name, field) for each field of `options`, in declaration order;
/// field is a double&, int& or bool&, name the field's name.
template <typename Options, typename Visitor>
void forEachDetectorOption(Options& options, Visitor&& visit) {
  visit("gaussian_sigma_px", options.gaussian_sigma_px);
  visit("min_gradient", options.min_gradient);
  visit("min_segment_length_px", options.min_segment_length_px);
  visit("max_segment_length_ratio", options.max_segment_length_ratio);
  visit("max_end_gap_px", options.max_end_gap_px);
  visit("max_end_gap_ratio", options.max_end_gap_ratio);
  visit("max_collinear_angle_deg", options.max_collinear_angle_deg);
  visit("corner_exclusion_px", options.corner_exclusion_px);
  visit("ransac_iterations", options.ransac_iterations);
  visit("ransac_inlier_px", options.ransac_inlier_px);
  visit("max_gradient_angle_deg", options.max_gradient_angle_deg);
  visit("fit_curvature", options.fit_curvature);
  visit("curvature_min_points", options.curvature_min_points);
  visit("repair_grid_outliers", options.repair_grid_outliers);
  visit("min_rows", options.min_rows);
  visit("min_cols", options.min_cols);
  visit("num_threads", options.num_threads);
}

}  // namespace oneshot_calib::core
