#pragma once
/// What the refinement tools (sensitivity, refine_calibration) share to run stages:
/// the inputs staged in the cache where every worker reads them, the executor the
/// command line chooses (--executor local --jobs N, or slurm with the Slurm options) and
/// the worker binary beside the tool.
#include <functional>
#include <memory>
#include <string>

#include "oneshot_calib/refinement/candidate_executor.h"
#include "command_line.h"

namespace oneshot_calib::tools {

/// Writes inputs with write(DIR) (returning their hash) into CACHE/inputs/tmp.PID and
/// moves them to CACHE/inputs/HASH (an existing one is kept: same hash, same files).
/// Sets stage's inputs_dir (absolute) and inputs_hash. Throws core::IoError.
void stageInputs(const std::string& cache, const std::function<std::string(const std::string&)>& write,
                 core::CandidateStage* stage);

/// --executor local (a LocalExecutor of `evaluate` with --jobs threads) or slurm (a
/// SlurmExecutor of the refine_worker beside this binary, the Slurm options applied).
std::unique_ptr<core::CandidateExecutor> makeExecutor(const CommandLine& args, const std::string& executor,
                                                      const core::CandidateEvaluator& evaluate);

}  // namespace oneshot_calib::tools
