#include "oneshot_calib/refinement/local_executor.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

LocalExecutor::LocalExecutor(CandidateEvaluator evaluate, int jobs) : evaluate_(std::move(evaluate)), jobs_(jobs) {
  if (jobs_ < 1) throw InvalidInputError("a local executor needs at least 1 job, not " + std::to_string(jobs_));
}

std::vector<CandidateResult> LocalExecutor::run(const CandidateStage& stage, const CandidateCache& cache,
                                                const ProgressCallback& progress) {
  const std::vector<Candidate> pending = pendingCandidates(stage, cache);
  const int total = static_cast<int>(stage.candidates.size());
  const ProgressMeter meter(total, total - static_cast<int>(pending.size()));
  std::atomic<size_t> next{0};
  std::mutex mutex;
  int done = total - static_cast<int>(pending.size());
  std::exception_ptr failure;
  if (progress) progress(meter.progress(done));
  const auto work = [&] {
    for (size_t i = next++; i < pending.size(); i = next++) {
      try {
        evaluateAndStore(evaluate_, pending[i], cache);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = pending.size();
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(meter.progress(done));
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min<int>(jobs_, static_cast<int>(pending.size())); ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  return cachedResults(stage, cache);
}

}  // namespace oneshot_calib::core
