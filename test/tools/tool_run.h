#pragma once
/// Test helper: runs a command-line tool's binary (from ONESHOT_TOOL_DIR, the devel
/// space; no master, no rosrun) in a temporary folder and collects its exit code,
/// stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.h"
#include "support/text_file.h"

namespace oneshot_calib::testing_support {

using oneshot_calib::test::slurp;

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
};

/// TempDirTest's fresh temporary folder, and run().
class ToolTest : public oneshot_calib::test::TempDirTest {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// `TOOL ARGS`, stdout and stderr captured in the folder; stdout to `stdout_path`
  /// instead when given (e.g. /dev/full), after the shell commands `shell_prefix`
  /// (e.g. "ulimit -v 400000; ").
  ToolRun run(const std::string& tool, const std::string& args, const std::string& stdout_path = "",
              const std::string& shell_prefix = "") const {
    const std::string out = stdout_path.empty() ? path("out.txt") : stdout_path;
    const std::string command = shell_prefix + std::string(ONESHOT_TOOL_DIR) + "/" + tool + " " + args + " >'" + out +
                                "' 2>'" + path("err.txt") + "'";
    std::filesystem::remove(path("out.txt"));
    ToolRun r;
    const int status = std::system(command.c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(path("out.txt"));
    r.err = slurp(path("err.txt"));
    return r;
  }
};

}  // namespace oneshot_calib::testing_support
