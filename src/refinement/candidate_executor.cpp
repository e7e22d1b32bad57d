#include "oneshot_calib/refinement/candidate_executor.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

CandidateResult evaluateAndStore(const CandidateEvaluator& evaluate, const Candidate& candidate,
                                 const CandidateCache& cache) {
  const auto start = std::chrono::steady_clock::now();
  CandidateResult result;
  try {
    result = evaluate(candidate);
  } catch (const IoError&) {
    throw;  // the inputs are unreadable: no result of this candidate, the run stops
  } catch (const Error& e) {
    result = CandidateResult();
    result.error = e.what();
  }
  result.candidate = candidate;
  result.evaluation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cache.store(result);
  return result;
}

ProgressMeter::ProgressMeter(int total, int cached)
    : total_(total), cached_(cached), start_(std::chrono::steady_clock::now()) {}

ExecutorProgress ProgressMeter::progress(int done) const {
  ExecutorProgress p;
  p.done = done;
  p.total = total_;
  p.cached = cached_;
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int evaluated = done - cached_;
  if (evaluated > 0 && p.elapsed_s > 0.0) {
    p.rate_per_s = evaluated / p.elapsed_s;
    p.eta_s = (total_ - done) / p.rate_per_s;
  }
  return p;
}

std::vector<Candidate> pendingCandidates(const CandidateStage& stage, const CandidateCache& cache) {
  std::vector<Candidate> pending;
  for (const Candidate& candidate : stage.candidates)
    if (!cache.find(candidate)) pending.push_back(candidate);
  return pending;
}

std::vector<CandidateResult> cachedResults(const CandidateStage& stage, const CandidateCache& cache) {
  std::vector<CandidateResult> results;
  for (const Candidate& candidate : stage.candidates) {
    std::optional<CandidateResult> result = cache.find(candidate);
    if (!result) throw ExecutionError("stage " + stage.name + ": candidate " + candidate.text() + " has no result");
    results.push_back(*result);
  }
  return results;
}

}  // namespace oneshot_calib::core
