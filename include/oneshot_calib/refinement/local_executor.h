#pragma once
/// Evaluates a stage's candidates on this machine with a pool of threads
/// (candidate_executor.h). The evaluator must be safe to call from several threads at
/// once (the calibrator is: it keeps no state between calls).
#include "oneshot_calib/refinement/candidate_executor.h"

namespace oneshot_calib::core {

class LocalExecutor : public CandidateExecutor {
 public:
  /// `jobs` threads (at least 1; throws InvalidInputError otherwise).
  LocalExecutor(CandidateEvaluator evaluate, int jobs);
  /// Progress is reported after every result, from the thread that computed it (one at
  /// a time). The first IoError of a worker thread stops the run and is rethrown.
  std::vector<CandidateResult> run(const CandidateStage& stage, const CandidateCache& cache,
                                   const ProgressCallback& progress) override;

 private:
  CandidateEvaluator evaluate_;
  int jobs_;
};

}  // namespace oneshot_calib::core
