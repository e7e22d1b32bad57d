#pragma once
/// The tools' one front end: options "--name VALUE", flags "--name", positional
/// arguments, the fields of option structs (option_schema.h) as "--field VALUE" and as
/// keys of "--config FILE.yaml" (flags win over the file), aliases, --help / -h, and
/// the exit codes of every tool (README, "Tools"):
///   0 success, 1 bad arguments, 2 unreadable input or unwritable output (standard
///   output included: it is flushed and checked once at the end, "cannot write to
///   standard output"), 3 the computation failed (calibration impossible, degenerate
///   input, target missed), 4 out of memory (std::bad_alloc).
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::tools {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitBadArguments = 1,
  kExitUnreadable = 2,
  kExitFailed = 3,
  kExitOutOfMemory = 4
};

/// Wrong or missing arguments; the tool prints the message and its usage, exit code 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a tool accepts, and its --help text.
class ToolUsage {
 public:
  /// synopsis: "calibrate --left L.png ... --out DIR [options]" (its first word is the
  /// tool's name); description: what the tool does, a few lines.
  ToolUsage(std::string synopsis, std::string description);

  /// "--name VALUE"; default_text shown in the help ("" for none).
  ToolUsage& option(const std::string& name, const std::string& value_name, const std::string& help,
                    const std::string& default_text = "");
  /// "--name VALUE" that may be given several times (CommandLine::values).
  ToolUsage& repeatable(const std::string& name, const std::string& value_name, const std::string& help);
  /// "--name" without a value.
  ToolUsage& flag(const std::string& name, const std::string& help);
  /// Between min_count and max_count positional arguments (default none).
  ToolUsage& positionals(int min_count, int max_count);
  /// Every field of Options as "--field VALUE" and as a key of --config (added with the
  /// first struct); the help lists each with unit, default and range.
  template <typename Options>
  ToolUsage& options(const std::string& title, const Options& defaults = Options()) {
    addOptionGroup(title, core::optionDocs(defaults));
    return *this;
  }
  /// "--alias VALUE" is "--target VALUE"; with a value, "--alias" is a flag meaning
  /// "--target VALUE".
  ToolUsage& alias(const std::string& alias, const std::string& target, const std::string& value_name,
                   const std::string& flag_value = "");

  const std::string& name() const { return name_; }
  const std::string& synopsis() const { return synopsis_; }
  /// Synopsis, description, every option with its default, unit and range, exit codes.
  std::string help() const;

 private:
  friend class CommandLine;
  struct Entry {
    std::string name;
    std::string value_name;  ///< empty for a flag
    std::string help;
    std::string default_text;
  };
  struct Alias {
    std::string target;
    std::string value_name;
    std::string flag_value;  ///< non-empty: a flag meaning --target flag_value
  };
  void addOptionGroup(const std::string& title, const std::vector<core::OptionDoc>& docs);
  bool takesValue(const std::string& name) const;

  std::string name_;
  std::string synopsis_;
  std::string description_;
  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::vector<core::OptionDoc>>> groups_;
  std::set<std::string> schema_names_;
  std::set<std::string> repeatable_;
  std::map<std::string, Alias> aliases_;
  int min_positionals_ = 0;
  int max_positionals_ = 0;
};

/// A parsed command line.
class CommandLine {
 public:
  /// Throws UsageError for unknown options, missing values, repeated options, an
  /// alias given with its target, a wrong number of positional arguments and unknown
  /// keys in --config; core::IoError if the --config file cannot be read. -h and
  /// --help are handled by runTool.
  CommandLine(int argc, char** argv, const ToolUsage& usage);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// Whether the option was given on the command line or in --config.
  bool gives(const std::string& name) const { return has(name) || config_.count(name) > 0; }
  /// The option's value (a repeatable option's last); throws UsageError if it was not given.
  const std::string& value(const std::string& name) const;
  /// Every value of a repeatable option in command-line order; empty if not given.
  std::vector<std::string> values(const std::string& name) const;
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  /// The option's value as a number; throws UsageError if it is not one.
  double number(const std::string& name, double fallback) const;
  /// The option's value as an integer of at least min_value; throws UsageError otherwise.
  int integer(const std::string& name, int fallback, int min_value) const;
  /// The option's value as one of `choices` (required if `fallback` is empty);
  /// throws UsageError otherwise.
  std::string choice(const std::string& name, const std::set<std::string>& choices, const std::string& fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

  /// Sets the fields of `options` given as flags or in --config (flags win), or in
  /// `derived` (name -> text a tool made of its shorthands; wins over both); returns
  /// how many were given. Throws UsageError naming the option for a bad value.
  template <typename Options>
  int apply(Options* options, const std::map<std::string, std::string>& derived = {}) const {
    std::map<std::string, std::string> values = schemaValues();
    for (const auto& [name, text] : derived) values[name] = text;
    try {
      return core::setOptions(*options, values);
    } catch (const core::InvalidInputError& e) {
      throw UsageError(e.what());
    }
  }

 private:
  /// The schema fields' texts: --config's entries overridden by the flags.
  std::map<std::string, std::string> schemaValues() const;

  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> repeated_;
  std::map<std::string, std::string> config_;
  std::vector<std::string> positionals_;
};

/// Parses the command line and runs the tool's body: --help or -h print the usage to
/// stdout (exit 0); errors (every exception) become one line on stderr and the exit code
/// of the table; a failed write to stdout turns success into exit code 2.
int runTool(int argc, char** argv, const ToolUsage& usage, const std::function<int(const CommandLine&)>& body);

}  // namespace oneshot_calib::tools
