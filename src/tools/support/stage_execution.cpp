#include "stage_execution.h"

#include <unistd.h>

#include <filesystem>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/local_executor.h"
#include "oneshot_calib/refinement/slurm_options_schema.h"

namespace fs = std::filesystem;

namespace oneshot_calib::tools {

void stageInputs(const std::string& cache, const std::function<std::string(const std::string&)>& write,
                 core::CandidateStage* stage) {
  const fs::path inputs = fs::path(cache) / "inputs";
  const fs::path temporary = inputs / ("tmp." + std::to_string(getpid()));
  std::error_code error;
  fs::remove_all(temporary, error);
  const std::string hash = write(temporary.string());
  const fs::path final_dir = inputs / hash;
  if (fs::exists(final_dir)) {
    fs::remove_all(temporary, error);
  } else {
    fs::rename(temporary, final_dir, error);
    if (error && !fs::exists(final_dir)) throw core::IoError(final_dir.string() + ": cannot create");
    fs::remove_all(temporary, error);
  }
  stage->inputs_dir = fs::absolute(final_dir).string();
  stage->inputs_hash = hash;
}

std::unique_ptr<core::CandidateExecutor> makeExecutor(const CommandLine& args, const std::string& executor,
                                                      const core::CandidateEvaluator& evaluate) {
  if (executor == "local") return std::make_unique<core::LocalExecutor>(evaluate, args.integer("jobs", 1, 1));
  core::SlurmOptions slurm;
  args.apply(&slurm);
  // The refine_worker binary beside this one.
  const std::string worker = (fs::canonical("/proc/self/exe").parent_path() / "refine_worker").string();
  return std::make_unique<core::SlurmExecutor>(slurm, std::vector<std::string>{worker});
}

}  // namespace oneshot_calib::tools
