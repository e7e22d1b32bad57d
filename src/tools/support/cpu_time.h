#pragma once
/// CPU time of the process, all threads: what a computation costs on a machine shared
/// with other work, where wall time is not.
#include <ctime>

namespace oneshot_calib::tools {

/// CPU time used by the process so far [ms].
inline double processCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

}  // namespace oneshot_calib::tools
