#pragma once
/// The template of `--odometry-command` (docs/refinement.md): a shell command line with
/// placeholders {calib_txt}, {calib_dir}, {left_dir}, {right_dir}, {sequence} and
/// {poses_out}, each replaced by its value shell-quoted. A placeholder is `{` + lower
/// case letters and `_` + `}`; other braces (awk's '{print $1}') are kept as they are.
#include <map>
#include <string>
#include <vector>

namespace oneshot_calib::core {

class OdometryCommand {
 public:
  /// Throws InvalidInputError for an empty template, one without {poses_out} or with an
  /// unknown placeholder (naming it).
  explicit OdometryCommand(std::string text);

  const std::string& text() const { return text_; }
  /// The command line with every placeholder replaced by values.at(name), shell-quoted.
  /// Throws InvalidInputError when values lacks a placeholder the template uses.
  std::string expand(const std::map<std::string, std::string>& values) const;

  /// The placeholders' names, without braces.
  static const std::vector<std::string>& placeholders();

 private:
  std::string text_;
};

/// `text` as one word of /bin/sh: in single quotes, each ' written '\''.
std::string shellQuoted(const std::string& text);

}  // namespace oneshot_calib::core
