// refine_worker: one task of a refinement stage (docs/refinement.md), as a Slurm array
// task runs it: evaluates the task's candidates that the shared cache does not hold
// and stores their results there. No ROS master needed.
#include <cstdio>

#include "oneshot_calib/refinement/candidate_stage.h"
#include "oneshot_calib/refinement/stage_worker.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("refine_worker --cache DIR --stage FILE --task N",
                         "Evaluates the candidates of task N of a refinement stage (written by the SlurmExecutor)\n"
                         "that the cache does not hold, and stores their results in the cache.");
  usage.option("cache", "DIR", "the shared cache folder (required)")
      .option("stage", "FILE", "the stage file (required)")
      .option("task", "N", "the task, 0-based ($SLURM_ARRAY_TASK_ID) (required)");
  return usage;
}

int run(const tools::CommandLine& args) {
  const core::CandidateStage stage = core::readCandidateStage(args.value("stage"));
  const int task = args.integer("task", -1, 0);
  if (!args.has("task")) throw tools::UsageError("--task is required");
  const core::CandidateCache cache(args.value("cache"), stage.inputs_hash);
  const size_t candidates = stage.taskCandidates(task).size();
  const int evaluated = core::runStageTask(stage, task, cache);
  std::printf("stage %s task %d: evaluated %d of %zu candidates (the others were cached)\n", stage.name.c_str(), task,
              evaluated, candidates);
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
