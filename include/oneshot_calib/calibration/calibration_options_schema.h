#pragma once
/// The schema of CalibrationOptions (option_schema.h): every field a user sets, once.
/// Not in it: `matching` (BoardMatcherOptions, code only) and `fixed.right_pose` (set
/// by the refinement in code).
#include <string>

#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::core {

/// FixedParameters as text: "NAME=VALUE,..." with NAME an intrinsic of the left
/// (fx0 fy0 cx0 cy0 k10 k20 p10 p20 k30) or the right camera (the same ending in 1)
/// or baseline_m [m]; "" fixes nothing. The right pose is not written.
std::string optionText(const FixedParameters& fixed);
bool parseOptionText(const std::string& text, FixedParameters* fixed);
std::string optionTextKind(const FixedParameters&);
/// "fx0", "fy0", ..., "k31": the names of the intrinsics in the text, left then right.
std::vector<std::string> fixableIntrinsicNames();

template <typename Options, typename Visitor>
IfOptionsOf<Options, CalibrationOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"square_m", "m", "checkerboard square size (KITTI's corner_dist)", 0.001, 10.0}, options.square_m);
  visit(OptionSpec{"initial_focal_px", "px", "initial focal length of both cameras; 0 estimates it", 0.0, 1e6},
        options.initial_focal_px);
  visit(OptionSpec{"fixed", "",
                   "parameters held at given values: NAME=VALUE,... with NAME fx0 fy0 cx0 cy0 k10 k20 p10 p20 k30, "
                   "the same ending in 1 (right camera), in 2 and 3 (KITTI's colour cameras 02, 03: more than two "
                   "cameras only), baseline_m [m]"},
        options.fixed);
  visit(OptionSpec{"robust_loss", "robust loss on each corner's whitened residual",
                   {{"none", static_cast<int>(RobustLoss::none)},
                    {"huber", static_cast<int>(RobustLoss::huber)},
                    {"cauchy", static_cast<int>(RobustLoss::cauchy)}}},
        options.robust_loss);
  visit(OptionSpec{"robust_loss_scale", "sigma", "scale of the robust loss", 0.01, 100.0}, options.robust_loss_scale);
  visit(OptionSpec{"use_corner_covariances", "",
                   "weight each corner by its detector covariance; false: 1 px^2 each"},
        options.use_corner_covariances);
  visit(OptionSpec{"static_scene_threshold_px", "px",
                   "frames whose corners all move less than this are averaged per board; 0: never", 0.0, 1000.0},
        options.static_scene_threshold_px);
  visit(OptionSpec{"max_iterations", "", "Levenberg-Marquardt iterations at most", 1.0, 100000.0},
        options.max_iterations);
  visit(OptionSpec{"num_threads", "", "threads Ceres may use", 1.0, 1024.0}, options.num_threads);
  visit(OptionSpec{"min_board_tilt_deg", "deg",
                   "every board tilted less than this from fronto-parallel: focal length unobservable", 0.0, 90.0},
        options.min_board_tilt_deg);
  visit(OptionSpec{"coplanar_angle_deg", "deg", "all boards of a camera coplanar: normals within this ...", 0.0,
                   90.0},
        options.coplanar_angle_deg);
  visit(OptionSpec{"coplanar_offset_ratio", "", "... and plane offsets within this fraction of the mean distance",
                   0.0, 1.0},
        options.coplanar_offset_ratio);
  visit(OptionSpec{"max_relative_sigma", "", "weakly constrained: sigma / |value| above this", 0.0, 1e6},
        options.max_relative_sigma);
  visit(OptionSpec{"max_correlation", "", "weakly constrained: correlation with another parameter above this", 0.0,
                   1.0},
        options.max_correlation);
  visit(OptionSpec{"max_sigma_focal_px", "px", "weakly constrained: sigma of fx, fy above this", 0.0, 1e6},
        options.max_sigma_focal_px);
  visit(OptionSpec{"max_sigma_principal_px", "px", "weakly constrained: sigma of cx, cy above this", 0.0, 1e6},
        options.max_sigma_principal_px);
  visit(OptionSpec{"max_sigma_translation_m", "m", "weakly constrained: sigma of tx, ty, tz above this", 0.0, 1e3},
        options.max_sigma_translation_m);
  visit(OptionSpec{"outlier_rms_ratio", "", "outlier board: RMS above this multiple of its camera's median ...", 1.0,
                   1e6},
        options.outlier_rms_ratio);
  visit(OptionSpec{"outlier_min_rms_px", "px", "... and above this", 0.0, 1e6}, options.outlier_min_rms_px);
  visit(OptionSpec{"leave_one_board_out", "", "re-solve once without each board and report the shifts"},
        options.leave_one_board_out);
  visit(OptionSpec{"board_sigmas", "",
                   "board-level sigmas (jackknife over the leave-one-board-out re-solves) next to the formal ones"},
        options.board_sigmas);
}

}  // namespace oneshot_calib::core
