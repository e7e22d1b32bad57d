#include "command_line.h"

#include <cstdio>
#include <exception>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::tools {

CommandLine::CommandLine(int argc, char** argv, const std::set<std::string>& with_value,
                         const std::set<std::string>& flags) {
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + argument + "'");
    const std::string name = argument.substr(2);
    if (values_.count(name) > 0) throw UsageError("option " + argument + " given twice");
    if (flags.count(name) > 0) {
      values_[name] = "";
    } else if (with_value.count(name) > 0) {
      if (i + 1 >= argc) throw UsageError("option " + argument + " needs a value");
      values_[name] = argv[++i];
    } else {
      throw UsageError("unknown option " + argument);
    }
  }
}

const std::string& CommandLine::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("option --" + name + " is required");
  return it->second;
}

std::string CommandLine::valueOr(const std::string& name, const std::string& fallback) const {
  return has(name) ? value(name) : fallback;
}

double CommandLine::number(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string& text = value(name);
  size_t used = 0;
  double result = 0.0;
  try {
    result = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw UsageError("option --" + name + ": '" + text + "' is not a number");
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

cv::Size CommandLine::imageSize(const std::string& name, const cv::Size& fallback) const {
  if (!has(name)) return fallback;
  const std::string& text = value(name);
  int width = 0, height = 0;
  char trailing = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &trailing) != 2 || width <= 0 || height <= 0) {
    throw UsageError("option --" + name + " must be WIDTHxHEIGHT, not '" + text + "'");
  }
  return {width, height};
}

int runTool(const std::string& usage, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\nusage: %s\n", e.what(), usage.c_str());
    return 2;
  } catch (const core::IoError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const core::InvalidInputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const core::CalibrationError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace oneshot_calib::tools
