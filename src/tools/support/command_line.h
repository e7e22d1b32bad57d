#pragma once
/// Command-line handling shared by the tools: "--name value" options, flags, and
/// the tools' exit codes (0 success, 2 bad usage / unreadable or unwritable files
/// / unusable input, 3 calibration impossible, 1 anything else).
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace oneshot_calib::tools {

/// Wrong or missing arguments; the tool prints the message and its usage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  /// Options in `with_value` take one value ("--out DIR"); those in `flags` none.
  /// Throws UsageError for unknown options, missing values and repeated options.
  CommandLine(int argc, char** argv, const std::set<std::string>& with_value, const std::set<std::string>& flags = {});

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// The option's value; throws UsageError if it was not given.
  const std::string& value(const std::string& name) const;
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  /// The option's value as a number; throws UsageError if it is not one.
  double number(const std::string& name, double fallback) const;
  /// The option's value as one of `choices` (required if `fallback` is empty);
  /// throws UsageError otherwise.
  std::string choice(const std::string& name, const std::set<std::string>& choices, const std::string& fallback) const;
  /// The option's value "WIDTHxHEIGHT" as a size; throws UsageError if it is not one.
  cv::Size imageSize(const std::string& name, const cv::Size& fallback) const;

 private:
  std::map<std::string, std::string> values_;
};

/// Runs a tool's body, turning errors into one line on stderr and an exit code.
int runTool(const std::string& usage, const std::function<int()>& body);

}  // namespace oneshot_calib::tools
