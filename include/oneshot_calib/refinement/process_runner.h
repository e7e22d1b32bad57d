#pragma once
/// Running an external program without a shell (posix_spawnp, the program looked up on
/// PATH) and collecting its output: the Slurm client programs of SlurmExecutor.
#include <string>
#include <vector>

namespace oneshot_calib::core {

struct ProcessOutput {
  int exit_code = -1;  ///< -1 when it ended by a signal
  std::string out;
  std::string err;
};

/// Runs argv[0] with the arguments argv[1..], the environment of this process, stdin
/// from /dev/null; waits for it. Throws ExecutionError naming the program when it cannot
/// be started (not found, not executable), InvalidInputError for an empty argv.
ProcessOutput runProcess(const std::vector<std::string>& argv);

/// "sbatch --parsable ... 'a b'": argv as one line for messages.
std::string commandText(const std::vector<std::string>& argv);

}  // namespace oneshot_calib::core
