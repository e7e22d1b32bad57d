#pragma once
/// How the refinement evaluates the candidates of a stage (docs/refinement.md): an
/// executor evaluates every candidate of the stage that the cache does not hold yet,
/// stores each result in the cache, and returns all results read back from the cache,
/// so that every executor (threads here, a Slurm job array on a cluster) gives the same
/// numbers. Implementations: LocalExecutor (local_executor.h), SlurmExecutor
/// (slurm_executor.h).
#include <chrono>
#include <functional>
#include <vector>

#include "oneshot_calib/refinement/candidate.h"
#include "oneshot_calib/refinement/candidate_cache.h"
#include "oneshot_calib/refinement/candidate_stage.h"

namespace oneshot_calib::core {

/// Where a run stands, for a progress bar.
struct ExecutorProgress {
  int done = 0;    ///< candidates with a result, cached ones included
  int total = 0;   ///< candidates of the stage
  int cached = 0;  ///< of done, those found in the cache at the start
  double elapsed_s = 0.0;
  double rate_per_s = 0.0;  ///< candidates evaluated per second in this run
  double eta_s = 0.0;       ///< remaining / rate; 0 when unknown
};
using ProgressCallback = std::function<void(const ExecutorProgress&)>;

/// Computes a candidate's result (numbers, or throws a core Error).
using CandidateEvaluator = std::function<CandidateResult(const Candidate&)>;

/// Runs the evaluator on one candidate, timing it; a core Error becomes result.error (a
/// failed candidate is a result too and is cached). Then stores it in the cache.
CandidateResult evaluateAndStore(const CandidateEvaluator& evaluate, const Candidate& candidate,
                                 const CandidateCache& cache);

/// Counts and times a run: progress() gives the ExecutorProgress of `done` results.
class ProgressMeter {
 public:
  ProgressMeter(int total, int cached);
  ExecutorProgress progress(int done) const;

 private:
  int total_, cached_;
  std::chrono::steady_clock::time_point start_;
};

class CandidateExecutor {
 public:
  virtual ~CandidateExecutor() = default;
  /// The results of the stage's candidates, in their order. Throws ExecutionError when
  /// candidates stayed unevaluated (naming them, or the failed tasks and their logs),
  /// IoError for cache files that cannot be written or read.
  virtual std::vector<CandidateResult> run(const CandidateStage& stage, const CandidateCache& cache,
                                           const ProgressCallback& progress) = 0;
};

/// The candidates of the stage the cache does not hold.
std::vector<Candidate> pendingCandidates(const CandidateStage& stage, const CandidateCache& cache);
/// Every candidate's result from the cache; throws ExecutionError naming the first that
/// has none.
std::vector<CandidateResult> cachedResults(const CandidateStage& stage, const CandidateCache& cache);

}  // namespace oneshot_calib::core
