#include "oneshot_calib/refinement/slurm_executor.h"

#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/refinement/process_runner.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

fs::path slurmDir(const CandidateCache& cache) { return fs::path(cache.dir()) / "slurm"; }

/// 'text' for /bin/sh.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

int doneCount(const CandidateStage& stage, const CandidateCache& cache) {
  int done = 0;
  for (const Candidate& candidate : stage.candidates) done += fs::exists(cache.resultPath(candidate));
  return done;
}

}  // namespace

bool slurmJobQueued(const std::string& job_id) {
  const ProcessOutput output = runProcess({"squeue", "--noheader", "--jobs=" + job_id, "--format=%i"});
  if (output.exit_code == 0) return output.out.find_first_not_of(" \n") != std::string::npos;
  // A job the controller has forgotten is no longer queued.
  if (output.err.find("Invalid job id") != std::string::npos) return false;
  throw ExecutionError("squeue failed (exit code " + std::to_string(output.exit_code) + "): " + output.err);
}

SlurmExecutor::SlurmExecutor(SlurmOptions options, std::vector<std::string> worker_command)
    : options_(std::move(options)), worker_command_(std::move(worker_command)) {
  if (worker_command_.empty()) throw InvalidInputError("a Slurm executor needs a worker command");
  if (options_.candidates_per_task < 1) throw InvalidInputError("candidates_per_task must be at least 1");
}

std::string SlurmExecutor::logPath(const CandidateCache& cache, const std::string& stage, const std::string& job_id,
                                   int task) {
  return (slurmDir(cache) / "logs" / (stage + "_" + job_id + "_" + std::to_string(task) + ".log")).string();
}

void SlurmExecutor::waitFor(const std::string& job_id, const CandidateStage& stage, const CandidateCache& cache,
                            const ProgressMeter& meter, const ProgressCallback& progress) const {
  const auto interval = std::chrono::duration<double>(options_.poll_interval_s);
  while (slurmJobQueued(job_id)) {
    if (progress) progress(meter.progress(doneCount(stage, cache)));
    std::this_thread::sleep_for(interval);
  }
  if (progress) progress(meter.progress(doneCount(stage, cache)));
}

std::string SlurmExecutor::submit(const CandidateStage& pending, const CandidateCache& cache) const {
  const fs::path dir = slurmDir(cache);
  std::error_code error;
  fs::create_directories(dir / "logs", error);
  if (error) throw IoError((dir / "logs").string() + ": cannot create directory");
  const std::string stage_file = (dir / (pending.name + ".stage")).string();
  const std::string script = (dir / (pending.name + ".sbatch")).string();
  writeCandidateStage(stage_file, pending);
  std::string command;
  for (const std::string& arg : worker_command_) command += shellQuoted(arg) + " ";
  writeTextFile(script, "#!/bin/sh\n# Written by oneshot_calib's SlurmExecutor: one task of stage " + pending.name +
                            ".\nexec " + command + "--cache " + shellQuoted(cache.dir()) + " --stage " +
                            shellQuoted(stage_file) + " --task \"$SLURM_ARRAY_TASK_ID\"\n");
  std::vector<std::string> argv = {"sbatch", "--parsable", "--job-name=" + pending.name,
                                   "--array=0-" + std::to_string(pending.taskCount() - 1),
                                   "--output=" + (dir / "logs" / (pending.name + "_%A_%a.log")).string(),
                                   "--time=" + options_.time_limit, "--mem=" + std::to_string(options_.memory_mb)};
  if (!options_.partition.empty()) argv.push_back("--partition=" + options_.partition);
  std::istringstream extra(options_.sbatch_args);
  for (std::string arg; extra >> arg;) argv.push_back(arg);
  argv.push_back(script);
  const ProcessOutput output = runProcess(argv);
  const std::string job_id = output.out.substr(0, output.out.find_first_of(";\n"));
  if (output.exit_code != 0 || job_id.empty())
    throw ExecutionError(commandText(argv) + " failed (exit code " + std::to_string(output.exit_code) +
                         "): " + output.err);
  writeTextFile((dir / (pending.name + ".job")).string(), job_id + "\n");
  return job_id;
}

std::vector<CandidateResult> SlurmExecutor::run(const CandidateStage& stage, const CandidateCache& cache,
                                                const ProgressCallback& progress) {
  const int total = static_cast<int>(stage.candidates.size());
  const ProgressMeter meter(total, doneCount(stage, cache));
  // A driver restarted while its array still runs: wait for that array first.
  const fs::path job_file = slurmDir(cache) / (stage.name + ".job");
  if (fs::exists(job_file)) {
    std::string previous = readTextFile(job_file.string());
    previous = previous.substr(0, previous.find('\n'));
    if (!previous.empty()) waitFor(previous, stage, cache, meter, progress);
  }
  CandidateStage pending = stage;
  pending.candidates = pendingCandidates(stage, cache);
  pending.candidates_per_task = options_.candidates_per_task;
  if (pending.candidates.empty()) return cachedResults(stage, cache);

  const std::string job_id = submit(pending, cache);
  waitFor(job_id, stage, cache, meter, progress);

  std::set<int> failed_tasks;
  int missing = 0;
  for (size_t i = 0; i < pending.candidates.size(); ++i) {
    if (fs::exists(cache.resultPath(pending.candidates[i]))) continue;
    ++missing;
    failed_tasks.insert(pending.taskOf(i));
  }
  if (missing > 0) {
    std::string message = "stage " + stage.name + ", job " + job_id + ": " + std::to_string(missing) +
                          " candidates have no result; failed tasks and their logs:";
    for (const int task : failed_tasks) message += " " + logPath(cache, stage.name, job_id, task);
    throw ExecutionError(message);
  }
  return cachedResults(stage, cache);
}

}  // namespace oneshot_calib::core
