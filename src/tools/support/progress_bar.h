#pragma once
/// A progress bar on stderr for the refinement's executors: candidates done of all
/// (cached ones counted), rate and ETA, redrawn in place; a newline when all are done.
#include "oneshot_calib/refinement/candidate_executor.h"

namespace oneshot_calib::tools {

/// "[##########----------]  10/20 candidates (4 cached)  2.5/s  ETA 4 s"
std::string progressText(const core::ExecutorProgress& progress);
/// Draws progressText on stderr (carriage return before, newline when done).
void printProgress(const core::ExecutorProgress& progress);

}  // namespace oneshot_calib::tools
