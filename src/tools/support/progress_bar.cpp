#include "progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace oneshot_calib::tools {
namespace {

void draw(const std::string& text, bool done) {
  std::fprintf(stderr, "\r%s%s", text.c_str(), done ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace

std::string progressText(int done, int total, const std::string& unit, double rate_per_s, double eta_s,
                         const std::string& note) {
  constexpr int kWidth = 20;
  const int filled = total > 0 ? kWidth * std::min(done, total) / total : kWidth;
  std::string text = "[" + std::string(filled, '=') + (filled < kWidth ? ">" : "") +
                     std::string(std::max(0, kWidth - filled - 1), ' ') + "]";
  char numbers[160];
  std::snprintf(numbers, sizeof(numbers), " %4d/%d %s", done, total, unit.c_str());
  text += numbers + note;
  if (rate_per_s > 0.0) {
    const int eta = static_cast<int>(std::ceil(eta_s));
    std::snprintf(numbers, sizeof(numbers), unit == "frames" ? ", %.2f fps, ETA %d:%02d" : ", %.2f/s, ETA %d:%02d",
                  rate_per_s, eta / 60, eta % 60);
    text += numbers;
  }
  return text;
}

void printProgress(const core::ExecutorProgress& progress) {
  const std::string note = progress.cached > 0 ? " (" + std::to_string(progress.cached) + " cached)" : "";
  draw(progressText(progress.done, progress.total, "candidates", progress.rate_per_s, progress.eta_s, note),
       progress.done >= progress.total);
}

ProgressBar::ProgressBar(int total, std::string unit)
    : total_(total), unit_(std::move(unit)), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done) {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (done < total_ && elapsed_s - last_draw_s_ < 0.2) return;
  last_draw_s_ = elapsed_s;
  const double rate = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  draw(progressText(done, total_, unit_, rate, rate > 0.0 ? (total_ - done) / rate : 0.0), done >= total_);
}

}  // namespace oneshot_calib::tools
