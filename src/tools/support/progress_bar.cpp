#include "progress_bar.h"

#include <cmath>
#include <cstdio>

namespace oneshot_calib::tools {

std::string progressText(const core::ExecutorProgress& progress) {
  constexpr int kWidth = 20;
  const int filled = progress.total > 0 ? kWidth * progress.done / progress.total : kWidth;
  std::string text = "[" + std::string(filled, '#') + std::string(kWidth - filled, '-') + "]";
  char numbers[160];
  std::snprintf(numbers, sizeof(numbers), " %4d/%d candidates", progress.done, progress.total);
  text += numbers;
  if (progress.cached > 0) text += " (" + std::to_string(progress.cached) + " cached)";
  if (progress.rate_per_s > 0.0) {
    std::snprintf(numbers, sizeof(numbers), "  %.2f/s  ETA %.0f s", progress.rate_per_s, std::ceil(progress.eta_s));
    text += numbers;
  }
  return text;
}

void printProgress(const core::ExecutorProgress& progress) {
  std::fprintf(stderr, "\r%s%s", progressText(progress).c_str(), progress.done >= progress.total ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace oneshot_calib::tools
