#include "progress_bar.h"

#include <cstdio>
#include <string>

namespace oneshot_calib::tools {

ProgressBar::ProgressBar(int total_frames) : total_(total_frames), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done) {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (done < total_ && elapsed_s - last_draw_s_ < 0.2) return;
  last_draw_s_ = elapsed_s;
  draw(done, elapsed_s);
}

void ProgressBar::draw(int done, double elapsed_s) const {
  constexpr int kWidth = 30;
  const int filled = total_ > 0 ? kWidth * done / total_ : kWidth;
  std::string bar(static_cast<size_t>(kWidth), ' ');
  for (int i = 0; i < filled; ++i) bar[static_cast<size_t>(i)] = '=';
  if (filled < kWidth) bar[static_cast<size_t>(filled)] = '>';
  const double rate = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  const int eta_s = rate > 0.0 ? static_cast<int>((total_ - done) / rate + 0.5) : 0;
  std::fprintf(stderr, "\r[%s] %d/%d frames, %.1f fps, ETA %d:%02d", bar.c_str(), done, total_, rate, eta_s / 60,
               eta_s % 60);
  if (done >= total_) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace oneshot_calib::tools
