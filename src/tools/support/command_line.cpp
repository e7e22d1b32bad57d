#include "command_line.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::tools {
namespace {

constexpr const char* kConfigOption = "config";

/// Thrown by CommandLine for -h / --help, caught by runTool.
struct HelpRequested {};

std::string padded(const std::string& text, size_t width) {
  return text.size() >= width ? text + "  " : text + std::string(width - text.size(), ' ');
}

}  // namespace

ToolUsage::ToolUsage(std::string synopsis, std::string description)
    : name_(synopsis.substr(0, synopsis.find(' '))), synopsis_(std::move(synopsis)),
      description_(std::move(description)) {}

ToolUsage& ToolUsage::option(const std::string& name, const std::string& value_name, const std::string& help,
                             const std::string& default_text) {
  entries_.push_back({name, value_name, help, default_text});
  return *this;
}

ToolUsage& ToolUsage::repeatable(const std::string& name, const std::string& value_name, const std::string& help) {
  repeatable_.insert(name);
  return option(name, value_name, help + " (repeatable)");
}

ToolUsage& ToolUsage::flag(const std::string& name, const std::string& help) {
  entries_.push_back({name, "", help, ""});
  return *this;
}

ToolUsage& ToolUsage::positionals(int min_count, int max_count) {
  min_positionals_ = min_count;
  max_positionals_ = max_count;
  return *this;
}

ToolUsage& ToolUsage::alias(const std::string& alias, const std::string& target, const std::string& value_name,
                            const std::string& flag_value) {
  aliases_[alias] = {target, value_name, flag_value};
  return *this;
}

void ToolUsage::addOptionGroup(const std::string& title, const std::vector<core::OptionDoc>& docs) {
  if (schema_names_.empty()) {
    option(kConfigOption, "FILE.yaml", "options of the groups below from a YAML file (name: value); flags win");
  }
  for (const core::OptionDoc& doc : docs) schema_names_.insert(doc.name);
  groups_.emplace_back(title, docs);
}

bool ToolUsage::takesValue(const std::string& name) const {
  if (schema_names_.count(name) > 0) return true;
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.name == name && !e.value_name.empty(); });
}

std::string ToolUsage::help() const {
  constexpr size_t kColumn = 30;
  std::string text = "usage: " + synopsis_ + "\n" + description_ + "\n";
  if (!entries_.empty()) text += "\noptions:\n";
  for (const Entry& e : entries_) {
    if (e.help.empty()) continue;
    text += "  " + padded("--" + e.name + (e.value_name.empty() ? "" : " " + e.value_name), kColumn) + e.help;
    text += e.default_text.empty() ? "\n" : " (default " + e.default_text + ")\n";
  }
  for (const auto& [alias, a] : aliases_) {
    const std::string meaning = a.flag_value.empty() ? "--" + a.target + " " + a.value_name
                                                     : "--" + a.target + " " + a.flag_value;
    text += "  " + padded("--" + alias + (a.flag_value.empty() ? " " + a.value_name : ""), kColumn) +
            "shorthand for " + meaning + "\n";
  }
  for (const auto& [title, docs] : groups_) {
    text += "\n" + title + " (--NAME VALUE, or NAME: VALUE in --config):\n";
    for (const core::OptionDoc& doc : docs) {
      text += "  " + padded("--" + doc.name, kColumn) + doc.description + " [" +
              (doc.unit.empty() ? "-" : doc.unit) + "] (default " +
              (doc.default_text.empty() ? "\"\"" : doc.default_text) + (doc.range.empty() ? "" : ", " + doc.range) +
              ")\n";
    }
  }
  text += "\nexit codes: 0 success, 1 bad arguments, 2 unreadable input or unwritable output, "
          "3 the computation failed, 4 out of memory\n";
  return text;
}

CommandLine::CommandLine(int argc, char** argv, const ToolUsage& usage) {
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "-h" || argument == "--help") throw HelpRequested();
    if (argument.size() < 2 || argument[0] != '-') {
      positionals_.push_back(argument);
      continue;
    }
    if (argument.rfind("--", 0) != 0) throw UsageError("unknown option " + argument);
    std::string name = argument.substr(2);
    std::string value;
    const auto alias = usage.aliases_.find(name);
    if (alias != usage.aliases_.end()) {
      if (values_.count(alias->second.target) > 0) {
        throw UsageError("option " + argument + " and --" + alias->second.target + " both given");
      }
      name = alias->second.target;
      if (!alias->second.flag_value.empty()) {
        values_[name] = alias->second.flag_value;
        continue;
      }
    } else if (!usage.takesValue(name) &&
               std::none_of(usage.entries_.begin(), usage.entries_.end(),
                            [&](const ToolUsage::Entry& e) { return e.name == name; })) {
      throw UsageError("unknown option " + argument);
    }
    if (values_.count(name) > 0 && usage.repeatable_.count(name) == 0)
      throw UsageError("option " + argument + " given twice");
    if (usage.takesValue(name)) {
      if (i + 1 >= argc) throw UsageError("option " + argument + " needs a value");
      value = argv[++i];
    }
    values_[name] = value;
    if (usage.repeatable_.count(name) > 0) repeated_[name].push_back(value);
  }
  const int positionals = static_cast<int>(positionals_.size());
  if (positionals < usage.min_positionals_ || positionals > usage.max_positionals_) {
    if (usage.max_positionals_ == 0) throw UsageError("unexpected argument '" + positionals_.front() + "'");
    throw UsageError("expected " + std::to_string(usage.min_positionals_) +
                     (usage.max_positionals_ > usage.min_positionals_
                          ? " to " + std::to_string(usage.max_positionals_)
                          : std::string()) +
                     " arguments, got " + std::to_string(positionals));
  }
  if (has(kConfigOption)) {
    config_ = core::readOptionFile(value(kConfigOption));
    for (const auto& entry : config_) {
      if (usage.schema_names_.count(entry.first) == 0) {
        throw UsageError(value(kConfigOption) + ": '" + entry.first + "' is no option of " + usage.name());
      }
    }
  }
}

const std::string& CommandLine::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("option --" + name + " is required");
  return it->second;
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
  const auto it = repeated_.find(name);
  return it == repeated_.end() ? std::vector<std::string>() : it->second;
}

std::string CommandLine::valueOr(const std::string& name, const std::string& fallback) const {
  return has(name) ? value(name) : fallback;
}

double CommandLine::number(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  double result = 0.0;
  if (!core::parseOptionText(value(name), &result)) {
    throw UsageError("option --" + name + ": '" + value(name) + "' is not a number");
  }
  return result;
}

int CommandLine::integer(const std::string& name, int fallback, int min_value) const {
  if (!has(name)) return fallback;
  int result = 0;
  if (!core::parseOptionText(value(name), &result) || result < min_value) {
    throw UsageError("option --" + name + " needs an integer >= " + std::to_string(min_value) + ", not '" +
                     value(name) + "'");
  }
  return result;
}

std::string CommandLine::choice(const std::string& name, const std::set<std::string>& choices,
                                const std::string& fallback) const {
  const std::string result = fallback.empty() ? value(name) : valueOr(name, fallback);
  if (choices.count(result) == 0) {
    std::string allowed;
    for (const std::string& c : choices) allowed += (allowed.empty() ? "" : "|") + c;
    throw UsageError("option --" + name + " must be " + allowed + ", not '" + result + "'");
  }
  return result;
}

std::map<std::string, std::string> CommandLine::schemaValues() const {
  std::map<std::string, std::string> values = config_;
  for (const auto& [name, text] : values_) values[name] = text;
  return values;
}

namespace {

int runBody(const char* name, int argc, char** argv, const ToolUsage& usage,
            const std::function<int(const CommandLine&)>& body) {
  try {
    return body(CommandLine(argc, argv, usage));
  } catch (const HelpRequested&) {
    std::fputs(usage.help().c_str(), stdout);
    return kExitSuccess;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: error: %s\nusage: %s (--help lists every option)\n", name, e.what(),
                 usage.synopsis().c_str());
    return kExitBadArguments;
  } catch (const core::IoError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return kExitUnreadable;
  } catch (const core::InvalidInputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return kExitUnreadable;
  } catch (const core::CalibrationError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return kExitFailed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory\n", name);
    return kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return kExitFailed;
  } catch (...) {
    std::fprintf(stderr, "%s: error: unknown exception\n", name);
    return kExitFailed;
  }
}

}  // namespace

int runTool(int argc, char** argv, const ToolUsage& usage, const std::function<int(const CommandLine&)>& body) {
  const char* const name = usage.name().c_str();
  const int code = runBody(name, argc, argv, usage, body);
  // Results go to stdout, buffered: a full disk or a closed pipe shows only here.
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    std::fprintf(stderr, "%s: error: cannot write to standard output (%s)\n", name, std::strerror(errno));
    return code == kExitSuccess ? kExitUnreadable : code;
  }
  return code;
}

}  // namespace oneshot_calib::tools
