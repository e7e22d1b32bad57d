#include "oneshot_calib/detection/process_malloc_policy.h"

#include <malloc.h>

namespace oneshot_calib::core {

bool applyProcessMallocPolicy() {
  bool accepted = mallopt(M_MMAP_THRESHOLD, kMallocMmapThresholdBytes) == 1;
  accepted = mallopt(M_TRIM_THRESHOLD, kMallocTrimThresholdBytes) == 1 && accepted;
  return mallopt(M_ARENA_MAX, kMallocArenas) == 1 && accepted;
}

}  // namespace oneshot_calib::core
