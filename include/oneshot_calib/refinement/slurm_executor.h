#pragma once
/// Evaluates a stage's candidates on a Slurm cluster (candidate_executor.h): writes the
/// stage's unevaluated candidates to a stage file in the cache folder (which every node
/// must see: a shared file system), submits ONE job array (`sbatch --array`, a chunk of
/// candidates per task) whose tasks run the worker command
/// `WORKER... --cache DIR --stage FILE --task $SLURM_ARRAY_TASK_ID`, polls squeue until
/// the array is gone and collects the results from the cache. Only sbatch's script is a
/// shell script; sbatch and squeue run without a shell (process_runner.h).
///
/// Files, in CACHE/slurm/: NAME.stage, NAME.sbatch, NAME.job (the job id, so that a
/// driver restarted while its array still runs waits for that array instead of
/// submitting another), logs/NAME_JOBID_TASK.log.
#include <string>
#include <vector>

#include "oneshot_calib/refinement/candidate_executor.h"

namespace oneshot_calib::core {

/// Options of the job array; units in the names.
struct SlurmOptions {
  /// Partition (sbatch --partition); "" is the cluster's default.
  std::string partition;
  /// Time limit of each task, sbatch --time's format ("30:00", "1-00:00:00").
  std::string time_limit = "01:00:00";
  /// Memory of each task (sbatch --mem) [MB].
  int memory_mb = 2000;
  /// Candidates one array task evaluates.
  int candidates_per_task = 4;
  /// Further sbatch arguments, separated by spaces (e.g. "--account=lab --qos=short").
  std::string sbatch_args;
  /// Time between two looks at squeue and the cache [s].
  double poll_interval_s = 2.0;
};

class SlurmExecutor : public CandidateExecutor {
 public:
  /// worker_command: the program and its first arguments (e.g. the absolute path of
  /// refine_worker); the executor appends --cache, --stage and --task.
  SlurmExecutor(SlurmOptions options, std::vector<std::string> worker_command);
  /// Throws ExecutionError when sbatch fails or tasks ended without results (naming the
  /// tasks and their logs); what they did compute stays in the cache, and a new run
  /// submits only the rest.
  std::vector<CandidateResult> run(const CandidateStage& stage, const CandidateCache& cache,
                                   const ProgressCallback& progress) override;

  /// The log file of one task.
  static std::string logPath(const CandidateCache& cache, const std::string& stage, const std::string& job_id,
                             int task);

 private:
  /// Polls until job `job_id` has left the queue, reporting progress over `stage`.
  void waitFor(const std::string& job_id, const CandidateStage& stage, const CandidateCache& cache,
               const ProgressMeter& meter, const ProgressCallback& progress) const;
  /// Submits the array; returns the job id.
  std::string submit(const CandidateStage& pending, const CandidateCache& cache) const;

  SlurmOptions options_;
  std::vector<std::string> worker_command_;
};

/// Whether job `job_id` (an array: any of its tasks) is still queued or running.
bool slurmJobQueued(const std::string& job_id);

}  // namespace oneshot_calib::core
