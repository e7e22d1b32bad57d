#pragma once
/// The schemas of the odometry's option structs (option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/odometry/odometry_back_end.h"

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
  visit(OptionSpec{"refinement_iterations", "", "Ceres iterations of the motion refinement", 0.0, 1000.0},
        options.refinement_iterations);
  visit(OptionSpec{"seed", "", "RANSAC's random seed (runs are repeatable)", 0.0, 2147483647.0}, options.seed);
}

}  // namespace oneshot_calib::core
