#include "oneshot_calib/refinement/odometry_command.h"

#include <algorithm>
#include <cctype>
#include <functional>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Calls visit(name) for each placeholder of text and literal(piece) for the text between.
void scan(const std::string& text, const std::function<void(const std::string&)>& literal,
          const std::function<void(const std::string&)>& visit) {
  size_t at = 0;
  while (at < text.size()) {
    const size_t open = text.find('{', at);
    if (open == std::string::npos) break;
    size_t end = open + 1;
    while (end < text.size() && (std::islower(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
    if (end < text.size() && text[end] == '}' && end > open + 1) {
      literal(text.substr(at, open - at));
      visit(text.substr(open + 1, end - open - 1));
      at = end + 1;
    } else {
      literal(text.substr(at, open + 1 - at));
      at = open + 1;
    }
  }
  literal(text.substr(std::min(at, text.size())));
}

}  // namespace

const std::vector<std::string>& OdometryCommand::placeholders() {
  static const std::vector<std::string> names = {"calib_txt", "calib_dir", "left_dir",
                                                 "right_dir", "sequence",  "poses_out"};
  return names;
}

OdometryCommand::OdometryCommand(std::string text) : text_(std::move(text)) {
  if (text_.find_first_not_of(" \t") == std::string::npos)
    throw InvalidInputError("the odometry command template is empty");
  bool poses_out = false;
  scan(text_, [](const std::string&) {},
       [&](const std::string& name) {
         const auto& known = placeholders();
         if (std::find(known.begin(), known.end(), name) == known.end())
           throw InvalidInputError("the odometry command template has an unknown placeholder {" + name +
                                   "} (known: {calib_txt} {calib_dir} {left_dir} {right_dir} {sequence} {poses_out})");
         poses_out = poses_out || name == "poses_out";
       });
  if (!poses_out)
    throw InvalidInputError("the odometry command template lacks the placeholder {poses_out} (the file the command "
                            "must write the poses to): '" + text_ + "'");
}

std::string OdometryCommand::expand(const std::map<std::string, std::string>& values) const {
  std::string line;
  scan(text_, [&](const std::string& piece) { line += piece; },
       [&](const std::string& name) {
         const auto found = values.find(name);
         if (found == values.end()) throw InvalidInputError("no value for the placeholder {" + name + "}");
         line += shellQuoted(found->second);
       });
  return line;
}

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace oneshot_calib::core
