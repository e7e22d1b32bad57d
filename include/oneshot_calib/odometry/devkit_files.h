#pragma once
/// The KITTI odometry devkit's output files, in its exact formats ("%f" numbers):
/// errors/NN.txt (one line per segment: first_frame r_err t_err length speed),
/// plot_error/NN_{tl,rl,ts,rs}.txt (bin and mean error) and stats.txt (mean t_err and
/// mean r_err [rad/m]).
#include <string>
#include <vector>

#include "oneshot_calib/odometry/odometry_metric.h"

namespace oneshot_calib::core {

/// Throws IoError naming the file when it cannot be written.
void writeSegmentErrors(const std::string& path, const std::vector<SegmentError>& errors);
/// Writes DIR/PREFIX_tl.txt, _rl, _ts and _rs from the bins of `errors`.
void writeBinnedErrors(const std::string& dir, const std::string& prefix, const std::vector<SegmentError>& errors);
void writeStats(const std::string& path, const MeanError& mean);

}  // namespace oneshot_calib::core
