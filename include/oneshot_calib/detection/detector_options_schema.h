#pragma once
/// The schema of DetectorOptions (option_schema.h): every field once, in declaration
/// order. test_option_schema checks it against the struct, config/detector.yaml and
/// the documentation's tables.
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::core {

/// Calls visit(spec, field) for each field of `options` (a GridConsistencyOptions, const
/// or not): the grid-consistency stage, part of the detector's options.
template <typename Options, typename Visitor>
IfOptionsOf<Options, GridConsistencyOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"outlier_sigma", "", "grid consistency: a corner this many standard deviations from its grid "
                   "prediction is an outlier", 0.5, 100.0},
        options.outlier_sigma);
  visit(OptionSpec{"min_outlier_px", "px", "grid consistency: smallest deviation treated as an outlier", 0.0, 10.0},
        options.min_outlier_px);
  visit(OptionSpec{"gross_error_px", "px",
                   "grid consistency: a deviation above this (and outlier_sigma) is an outlier whatever the "
                   "corner's variance",
                   0.0, 100.0},
        options.gross_error_px);
  visit(OptionSpec{"max_replaced_fraction", "", "grid consistency: at most this share of a board's corners is replaced",
                   0.0, 1.0},
        options.max_replaced_fraction);
  visit(OptionSpec{"weak_variance_ratio", "",
                   "grid consistency: a corner whose variance exceeds this many times its prediction's is fused "
                   "with it",
                   1.0, 1e6},
        options.weak_variance_ratio);
}

/// Calls visit(spec, field) for each field of `options` (a JunctionModelOptions, const
/// or not): the junction-model stage, part of the detector's options.
template <typename Options, typename Visitor>
IfOptionsOf<Options, JunctionModelOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"junction_max_square_px", "px", "junction model: corners whose local square side is below this are "
                   "fitted by a 2-D blurred X-junction model (0: off)", 0.0, 1000.0},
        options.junction_max_square_px);
  visit(OptionSpec{"junction_window_ratio", "", "junction model: window radius as a share of the local square side",
                   0.1, 2.0},
        options.junction_window_ratio);
  visit(OptionSpec{"junction_max_window_px", "px", "junction model: largest window radius", 1.0, 8.0},
        options.junction_max_window_px);
  visit(OptionSpec{"junction_max_shift_px", "px", "junction model: a fit moving the corner farther than this is not "
                   "used", 0.0, 10.0},
        options.junction_max_shift_px);
  visit(OptionSpec{"junction_model_error_px", "px", "junction model: model error added to the corner's sigma per axis "
                   "(in quadrature)", 0.0, 10.0},
        options.junction_model_error_px);
}

/// Calls visit(spec, field) for each field of `options` (a DetectorOptions, const or not),
/// its junction_model's and grid_consistency's fields last.
template <typename Options, typename Visitor>
IfOptionsOf<Options, DetectorOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"gaussian_sigma_px", "px", "sigma of the 5x5 Gaussian before the Sobel filter", 0.1, 10.0},
        options.gaussian_sigma_px);
  visit(OptionSpec{"min_gradient", "grey levels / px", "smallest gradient magnitude of an edge pixel", 0.0, 65535.0},
        options.min_gradient);
  visit(OptionSpec{"min_segment_length_px", "px", "shorter edge segments are dropped", 0.0, 1000.0},
        options.min_segment_length_px);
  visit(OptionSpec{"max_segment_length_ratio", "",
                   "collinear segments meeting at a corner may differ in length by this factor", 1.0, 100.0},
        options.max_segment_length_ratio);
  visit(OptionSpec{"max_end_gap_px", "px", "ends of segments meeting at a corner may be this far apart ...", 0.0,
                   100.0},
        options.max_end_gap_px);
  visit(OptionSpec{"max_end_gap_ratio", "", "... plus this times the shorter segment's length", 0.0, 10.0},
        options.max_end_gap_ratio);
  visit(OptionSpec{"max_collinear_angle_deg", "deg", "segments meeting at a corner must be collinear within this",
                   0.0, 90.0},
        options.max_collinear_angle_deg);
  visit(OptionSpec{"corner_exclusion_px", "px", "edge points this close to a corner are left out of its line fits",
                   0.0, 100.0},
        options.corner_exclusion_px);
  visit(OptionSpec{"ransac_iterations", "", "RANSAC iterations per line fit", 1.0, 100000.0},
        options.ransac_iterations);
  visit(OptionSpec{"ransac_inlier_px", "px", "RANSAC inlier distance", 0.0, 100.0}, options.ransac_inlier_px);
  visit(OptionSpec{"max_gradient_angle_deg", "deg",
                   "an inlier's gradient must be perpendicular to the line within this", 0.0, 90.0},
        options.max_gradient_angle_deg);
  visit(OptionSpec{"fit_curvature", "",
                   "fit a quadratic (lens-bent) edge when both sides of a corner have enough points"},
        options.fit_curvature);
  visit(OptionSpec{"curvature_min_points", "", "edge points needed on each side for the quadratic fit", 3.0, 10000.0},
        options.curvature_min_points);
  visit(OptionSpec{"edge_noise_correlation", "",
                   "corner covariance: an edge offset's least-squares variance times this (correlated edge points)",
                   1.0, 1000.0},
        options.edge_noise_correlation);
  visit(OptionSpec{"edge_model_error_px", "px", "corner covariance: model error added to each edge offset's sigma "
                   "(in quadrature)", 0.0, 10.0},
        options.edge_model_error_px);
  visit(OptionSpec{"short_side_corners", "",
                   "corners of squares too small along one axis for their short sides' segments: from the long "
                   "sides' junctions, located along the long edge by the intensity's point symmetry"},
        options.short_side_corners);
  visit(OptionSpec{"max_short_side_ratio", "",
                   "short-side corners: neighbours across the short side at most this times the long side "
                   "(segments plus junction gap) apart",
                   0.0, 10.0},
        options.max_short_side_ratio);
  visit(OptionSpec{"complete_grids", "",
                   "extend each grid by the rows and columns predicted from its corners, each corner a kept "
                   "candidate near the prediction or refined from the segments meeting there"},
        options.complete_grids);
  visit(OptionSpec{"repair_grid_outliers", "",
                   "replace corners that disagree with their grid neighbours by the grid's prediction; fuse "
                   "imprecise corners with it"},
        options.repair_grid_outliers);
  visit(OptionSpec{"min_rows", "inner corners", "smallest board returned: rows ...", 2.0, 1000.0}, options.min_rows);
  visit(OptionSpec{"min_cols", "inner corners", "... and columns", 2.0, 1000.0}, options.min_cols);
  visit(OptionSpec{"detector_threads", "", "threads of the detector (stages 1-4, 6 and 7 split among them, "
                   "docs/detector.md), 0: one per core (same output for any number)", 0.0, 64.0},
        options.detector_threads);
  forEachOption(options.junction_model, visit);
  forEachOption(options.grid_consistency, visit);
}

}  // namespace oneshot_calib::core
