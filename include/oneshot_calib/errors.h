#pragma once
/// Typed errors of the core library. The ROS layer and the tools catch them and
/// turn them into log messages or exit codes; the core never logs.
#include <stdexcept>
#include <string>

namespace oneshot_calib::core {

/// Base of every error the core throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller passed something unusable (empty image, wrong type, bad option).
class InvalidInputError : public Error {
 public:
  using Error::Error;
};

/// A file could not be read, parsed or written; the message names the file.
class IoError : public Error {
 public:
  using Error::Error;
};

/// A calibration cannot be computed from the given data (degenerate input).
class CalibrationError : public Error {
 public:
  using Error::Error;
};

/// An external program (sbatch, squeue, a worker) could not be run or failed, or
/// candidates of a refinement stage were left unevaluated; the message names the
/// program or the failed tasks and their logs.
class ExecutionError : public Error {
 public:
  using Error::Error;
};

}  // namespace oneshot_calib::core
