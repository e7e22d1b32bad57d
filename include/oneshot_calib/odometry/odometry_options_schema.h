#pragma once
/// The schemas of the odometry's option structs (option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/odometry/odometry_back_end.h"
#include "oneshot_calib/odometry/odometry_front_end.h"

namespace oneshot_calib::core {

template <typename Options, typename Visitor>
IfOptionsOf<Options, OdometryBackEndOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"min_disparity_px", "px", "features with less disparity at frame t are not used", 0.0, 1000.0},
        options.min_disparity_px);
  visit(OptionSpec{"inlier_threshold_px", "px", "RANSAC inlier: reprojection error below this in both images", 0.01,
                   100.0},
        options.inlier_threshold_px);
  visit(OptionSpec{"ransac_iterations", "", "most minimal samples (3 points) per frame", 1.0, 100000.0},
        options.ransac_iterations);
  visit(OptionSpec{"ransac_confidence", "", "stop sampling once a better sample is this unlikely", 0.0, 0.999999},
        options.ransac_confidence);
  visit(OptionSpec{"min_inliers", "", "fewer inliers: the frame keeps the previous motion", 3.0, 100000.0},
        options.min_inliers);
  visit(OptionSpec{"huber_px", "px", "Huber loss scale of the motion refinement", 0.01, 100.0}, options.huber_px);
  visit(OptionSpec{"outlier_px", "px", "the motion refinement's weight of a point falls smoothly to 0 at this error",
                   0.01, 1000.0},
        options.outlier_px);
  visit(OptionSpec{"refinement_iterations", "", "Ceres iterations of the motion refinement", 0.0, 1000.0},
        options.refinement_iterations);
  visit(OptionSpec{"window_frames", "",
                   "poses of the last N frames refined jointly at every frame, the oldest held fixed (0 or 1: off)",
                   0.0, 50.0},
        options.window_frames);
  visit(OptionSpec{"window_iterations", "", "Ceres iterations of the sliding-window refinement", 1.0, 1000.0},
        options.window_iterations);
  visit(OptionSpec{"seed", "", "RANSAC's random seed (runs are repeatable)", 0.0, 2147483647.0}, options.seed);
}

template <typename Options, typename Visitor>
IfOptionsOf<Options, OdometryFrontEndOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"fast_threshold", "grey levels", "FAST corner threshold", 1.0, 255.0}, options.fast_threshold);
  visit(OptionSpec{"cell_size_px", "px", "side of a bucketing grid cell", 8.0, 10000.0}, options.cell_size_px);
  visit(OptionSpec{"features_per_cell", "", "most features per grid cell", 1.0, 1000.0}, options.features_per_cell);
  visit(OptionSpec{"min_distance_px", "px", "new corners at least this far from tracked features", 0.0, 1000.0},
        options.min_distance_px);
  visit(OptionSpec{"patch_size_px", "px", "side of the stereo matching patch (odd)", 3.0, 51.0}, options.patch_size_px);
  visit(OptionSpec{"max_disparity_px", "px", "largest disparity searched", 2.0, 2000.0}, options.max_disparity_px);
  visit(OptionSpec{"max_vertical_offset_px", "px", "rows searched above and below a feature's in the right image",
                   1.0, 100.0},
        options.max_vertical_offset_px);
  visit(OptionSpec{"min_match_score", "", "least zero-mean normalised cross-correlation of a stereo match", -1.0, 1.0},
        options.min_match_score);
  visit(OptionSpec{"max_left_right_px", "px", "most disagreement of the stereo match back, right to left", 0.0, 100.0},
        options.max_left_right_px);
  visit(OptionSpec{"klt_window_px", "px", "side of the KLT window", 5.0, 101.0}, options.klt_window_px);
  visit(OptionSpec{"klt_levels", "", "KLT pyramid levels above the image", 0.0, 8.0}, options.klt_levels);
  visit(OptionSpec{"max_forward_backward_px", "px", "forward-backward KLT disagreement that ends a track", 0.0, 100.0},
        options.max_forward_backward_px);
}

}  // namespace oneshot_calib::core
