#pragma once
/// The tools' progress bar on stderr, redrawn in place, a newline when all are done:
/// "[=========>          ]  120/1000 frames, 34.50 fps, ETA 0:25" for loops over frames
/// (stereo_odometry, synth_drive) and "... 10/20 candidates (4 cached), 2.50/s, ETA 0:04"
/// for the refinement's executors.
#include <chrono>
#include <string>

#include "oneshot_calib/refinement/candidate_executor.h"

namespace oneshot_calib::tools {

/// The bar for `done` of `total` `unit` ("frames": the rate in fps), `note` after the
/// count; rate [1/s] and the remaining time [s] left out while the rate is unknown (0).
std::string progressText(int done, int total, const std::string& unit, double rate_per_s, double eta_s,
                         const std::string& note = "");

/// Draws the bar of the refinement's executors (its ProgressCallback).
void printProgress(const core::ExecutorProgress& progress);

/// A bar over `total` items timed from its construction, drawn at most every 0.2 s and
/// at the end.
class ProgressBar {
 public:
  explicit ProgressBar(int total, std::string unit = "frames");
  /// `done` items are finished.
  void update(int done);

 private:
  int total_;
  std::string unit_;
  std::chrono::steady_clock::time_point start_;
  double last_draw_s_ = -1.0;
};

}  // namespace oneshot_calib::tools
