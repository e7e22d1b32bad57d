#include "oneshot_calib/io/option_schema.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "oneshot_calib/io/structured_text.h"

#include "oneshot_calib/io/number_text.h"

namespace oneshot_calib::core {

std::string optionText(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // The shortest text that reads back as the same double, without an exponent unless
  // that would be long (1e-20).
  constexpr size_t kLongestFixed = 20;
  char text[400];
  std::to_chars_result result = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed);
  if (result.ec != std::errc() || static_cast<size_t>(result.ptr - text) > kLongestFixed) {
    result = std::to_chars(text, text + sizeof text, value);
  }
  return std::string(text, result.ptr);
}

std::string optionText(int value) { return std::to_string(value); }
std::string optionText(bool value) { return value ? "true" : "false"; }
std::string optionText(const std::string& value) { return value; }
std::string optionText(const cv::Size& value) {
  return std::to_string(value.width) + "x" + std::to_string(value.height);
}

bool parseOptionText(const std::string& text, double* value) { return parseDecimal(text, value); }

bool parseOptionText(const std::string& text, int* value) {
  long long parsed = 0;
  if (!parseInteger(text, &parsed) || parsed != static_cast<int>(parsed)) return false;
  *value = static_cast<int>(parsed);
  return true;
}

bool parseOptionText(const std::string& text, bool* value) {
  if (text != "true" && text != "false") return false;
  *value = text == "true";
  return true;
}

bool parseOptionText(const std::string& text, std::string* value) {
  *value = text;
  return true;
}

bool parseOptionText(const std::string& text, cv::Size* value) {
  const size_t x = text.find('x');
  int width = 0, height = 0;
  if (x == std::string::npos || !parseOptionText(text.substr(0, x), &width) ||
      !parseOptionText(text.substr(x + 1), &height)) {
    return false;
  }
  *value = cv::Size(width, height);
  return true;
}

void checkImageArea(const OptionSpec& spec, const cv::Size& value) {
  const double pixels = static_cast<double>(value.width) * value.height;
  if (pixels > kMaxImagePixels) {
    throw InvalidInputError("option " + std::string(spec.name) + " = " + optionText(value) + " has " +
                            optionText(pixels) + " pixels, more than " + optionText(kMaxImagePixels));
  }
}

std::string optionTextKind(double) { return "a number"; }
std::string optionTextKind(int) { return "an integer"; }
std::string optionTextKind(bool) { return "true or false"; }
std::string optionTextKind(const std::string&) { return "a text"; }
std::string optionTextKind(const cv::Size&) { return "WIDTHxHEIGHT"; }

std::string choiceText(const OptionSpec& spec, int value) {
  for (const OptionChoice& choice : spec.choices)
    if (choice.value == value) return choice.name;
  return "?";
}

bool parseChoice(const OptionSpec& spec, const std::string& text, int* value) {
  for (const OptionChoice& choice : spec.choices) {
    if (text == choice.name) {
      *value = choice.value;
      return true;
    }
  }
  return false;
}

std::string rangeText(const OptionSpec& spec, bool is_number, bool is_bool) {
  if (!spec.choices.empty()) {
    std::string names;
    for (const OptionChoice& choice : spec.choices) names += (names.empty() ? "" : "|") + std::string(choice.name);
    return names;
  }
  if (is_bool) return "true|false";
  if (!is_number) return "";
  return "[" + optionText(spec.min) + ", " + optionText(spec.max) + "]";
}

void throwOutOfRange(const OptionSpec& spec, const std::string& value_text) {
  const std::string unit = *spec.unit != '\0' ? std::string(" ") + spec.unit : "";
  throw InvalidInputError("option " + std::string(spec.name) + " = " + value_text + " is out of its range " +
                          rangeText(spec, true, false) + unit);
}

namespace {

/// `text` with its '|' escaped, for a markdown table cell.
std::string tableCell(const std::string& text) {
  std::string cell;
  for (const char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

}  // namespace

std::string markdownOptionTable(const std::vector<OptionDoc>& docs) {
  std::string table = "| option | default | unit | range | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const OptionDoc& doc : docs) {
    const std::string default_text = doc.default_text.empty() ? "\"\"" : doc.default_text;
    table += "| `" + doc.name + "` | `" + default_text + "` | " + tableCell(doc.unit) + " | " + tableCell(doc.range) +
             " | " + tableCell(doc.description) + " |\n";
  }
  return table;
}

std::map<std::string, std::string> readOptionFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw IoError(path + ": no such file");
  const cv::FileStorage file = openStructuredFile(path, StructuredFormat::kYaml);
  const cv::FileNode root = file.root();
  if (!root.isMap()) throw IoError(path + ": not a map of option names to values");
  std::map<std::string, std::string> values;
  for (const cv::FileNode& node : root) {
    if (node.isInt()) {
      values[node.name()] = optionText(static_cast<int>(node));
    } else if (node.isReal()) {
      values[node.name()] = optionText(static_cast<double>(node));
    } else if (node.isString()) {
      values[node.name()] = static_cast<std::string>(node);
    } else {
      throw IoError(path + ": " + node.name() + " is not a single value");
    }
  }
  return values;
}

}  // namespace oneshot_calib::core
