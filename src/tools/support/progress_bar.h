#pragma once
/// A progress bar on stderr for the tools' loops over frames: "[=====>    ] 120/1000
/// frames, 34.5 fps, ETA 0:25", redrawn in place at most every 0.2 s and at the end.
#include <chrono>

namespace oneshot_calib::tools {

class ProgressBar {
 public:
  explicit ProgressBar(int total_frames);
  /// `done` frames are finished; draws when 0.2 s passed since the last drawing, or at the end.
  void update(int done);

 private:
  void draw(int done, double elapsed_s) const;

  int total_;
  std::chrono::steady_clock::time_point start_;
  double last_draw_s_ = -1.0;
};

}  // namespace oneshot_calib::tools
