#pragma once
/// Running an external program without a shell (posix_spawnp, the program looked up on
/// PATH) and collecting its output: the Slurm client programs of SlurmExecutor, and
/// `/bin/sh -c TEMPLATE` of CommandOdometry (with a time limit).
#include <string>
#include <vector>

namespace oneshot_calib::core {

struct ProcessOutput {
  int exit_code = -1;  ///< -1 when it ended by a signal
  int signal = 0;      ///< the signal that ended it, 0 when it exited
  bool timed_out = false;  ///< killed (SIGKILL, its whole process group) at the time limit
  std::string out;
  std::string err;
};

/// Runs argv[0] with the arguments argv[1..], the environment of this process, stdin
/// from /dev/null; waits for it. Throws ExecutionError naming the program when it cannot
/// be started (not found, not executable), InvalidInputError for an empty argv.
/// With timeout_s > 0 the program runs in a process group of its own, killed with
/// SIGKILL (with everything it started) when it has not ended after timeout_s.
ProcessOutput runProcess(const std::vector<std::string>& argv, double timeout_s = 0.0);

/// "sbatch --parsable ... 'a b'": argv as one line for messages.
std::string commandText(const std::vector<std::string>& argv);

}  // namespace oneshot_calib::core
