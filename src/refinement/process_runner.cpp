#include "oneshot_calib/refinement/process_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>

#include "oneshot_calib/errors.h"

extern char** environ;

namespace oneshot_calib::core {
namespace {

/// Reads both pipes until both are closed; with timeout_s > 0 kills the process group
/// `pid` once timeout_s have passed (the pipes close when its processes are gone).
void drain(int out_fd, int err_fd, pid_t pid, double timeout_s, ProcessOutput* output) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  std::string* targets[2] = {&output->out, &output->err};
  int open = 2;
  char buffer[4096];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (open > 0) {
    int wait_ms = -1;
    if (timeout_s > 0.0 && !output->timed_out) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        kill(-pid, SIGKILL);
        output->timed_out = true;
      } else {
        wait_ms = static_cast<int>(std::min<long long>(left.count() + 1, 1000));
      }
    }
    const int ready = poll(fds, 2, wait_ms);
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (ready == 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        targets[i]->append(buffer, static_cast<size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
}

}  // namespace

std::string commandText(const std::vector<std::string>& argv) {
  std::string text;
  for (const std::string& arg : argv) {
    const bool quote = arg.empty() || arg.find_first_of(" \t'\"$") != std::string::npos;
    text += (text.empty() ? "" : " ") + (quote ? "'" + arg + "'" : arg);
  }
  return text;
}

ProcessOutput runProcess(const std::vector<std::string>& argv, double timeout_s) {
  if (argv.empty()) throw InvalidInputError("runProcess needs a program");
  int out_pipe[2], err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0) throw ExecutionError(argv[0] + ": cannot create a pipe");
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    throw ExecutionError(argv[0] + ": cannot create a pipe");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  if (timeout_s > 0.0) {
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (spawned != 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    throw ExecutionError(argv[0] + ": cannot run (" + std::strerror(spawned) + ")");
  }
  ProcessOutput output;
  drain(out_pipe[0], err_pipe[0], pid, timeout_s, &output);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  output.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  // posix_spawnp reports a missing program as exit code 127 on glibc.
  if (output.exit_code == 127 && output.out.empty() && output.err.empty())
    throw ExecutionError(argv[0] + ": cannot run (not found on PATH)");
  return output;
}

}  // namespace oneshot_calib::core
