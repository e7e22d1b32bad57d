#pragma once
/// One schema for the user-facing option structs (DetectorOptions, CalibrationOptions,
/// CalibrationOutputOptions, RectificationOptions, RectifierOptions): every field once,
/// with its name (the struct field's name, which is also the nodes' private parameter
/// ~name, the tools' flag --name and the key in a --config YAML file), unit, valid
/// range and a one-line description; the default is the struct's own. Each struct's
/// list is its forEachOption overload in <struct>_schema.h. This header is the
/// machinery on top: every front end (ROS parameters, command line, YAML file) turns
/// its values into text, which setOption parses and checks against the range.
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/image_limits.h"

namespace oneshot_calib::core {

/// A named value of an enum (or int code) option, e.g. {"huber", RobustLoss::huber}.
struct OptionChoice {
  const char* name;
  int value;
};

/// The description of one option field.
struct OptionSpec {
  /// A number, bool, text or size field; min, max its valid range (numbers, sizes).
  OptionSpec(const char* name, const char* unit, const char* description,
             double min = -std::numeric_limits<double>::infinity(),
             double max = std::numeric_limits<double>::infinity())
      : name(name), unit(unit), description(description), min(min), max(max) {}
  /// An enum (or int-code) field written as one of `choices`.
  OptionSpec(const char* name, const char* description, std::vector<OptionChoice> choices)
      : name(name), unit(""), description(description), choices(std::move(choices)) {}

  const char* name;         ///< the field's name
  const char* unit;         ///< "" when unitless
  const char* description;  ///< one line
  /// Valid range, inclusive (numbers, and both sides of a size).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  /// For enum or int-code fields: the names they are written as.
  std::vector<OptionChoice> choices;
};

/// Return type of the forEachOption overloads: void when Options is Struct (or const Struct).
template <typename Options, typename Struct>
using IfOptionsOf = std::enable_if_t<std::is_same_v<std::remove_const_t<Options>, Struct>>;

/// Text of the values of the field types, and their parsers (false: not a valid text).
/// Numbers as C++ writes them ("0.8", "40"; parsed by number_text.h, nothing before or
/// after), bools "true"/"false", sizes "WIDTHxHEIGHT".
std::string optionText(double value);
std::string optionText(int value);
std::string optionText(bool value);
std::string optionText(const std::string& value);
std::string optionText(const cv::Size& value);
bool parseOptionText(const std::string& text, double* value);
bool parseOptionText(const std::string& text, int* value);
bool parseOptionText(const std::string& text, bool* value);
bool parseOptionText(const std::string& text, std::string* value);
bool parseOptionText(const std::string& text, cv::Size* value);
/// What a valid text looks like, for error messages ("a number", "WIDTHxHEIGHT").
std::string optionTextKind(double);
std::string optionTextKind(int);
std::string optionTextKind(bool);
std::string optionTextKind(const std::string&);
std::string optionTextKind(const cv::Size&);

/// The name of `value` among spec.choices; "?" if none has it.
std::string choiceText(const OptionSpec& spec, int value);
bool parseChoice(const OptionSpec& spec, const std::string& text, int* value);
/// "[0, 10]", "[1, inf]"; the choices "none|huber|cauchy"; "true|false"; "" for text.
std::string rangeText(const OptionSpec& spec, bool is_number, bool is_bool);
/// Throws InvalidInputError if the size has more than kMaxImagePixels pixels (whatever
/// the range of each side; 2147483647x2147483647 overflows every area in int).
void checkImageArea(const OptionSpec& spec, const cv::Size& value);
/// Throws InvalidInputError "option NAME = VALUE is out of its range RANGE UNIT".
[[noreturn]] void throwOutOfRange(const OptionSpec& spec, const std::string& value_text);

template <typename T>
std::string optionValueText(const OptionSpec& spec, const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return choiceText(spec, static_cast<int>(value));
  } else if constexpr (std::is_same_v<T, int>) {
    return spec.choices.empty() ? optionText(value) : choiceText(spec, value);
  } else {
    return optionText(value);
  }
}

template <typename T>
void checkOptionRange(const OptionSpec& spec, const T& value) {
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    if (spec.choices.empty() && !(value >= spec.min && value <= spec.max)) throwOutOfRange(spec, optionText(value));
  } else if constexpr (std::is_same_v<T, cv::Size>) {
    if (!(value.width >= spec.min && value.width <= spec.max && value.height >= spec.min && value.height <= spec.max))
      throwOutOfRange(spec, optionText(value));
    checkImageArea(spec, value);
  }
}

/// Sets `field` from `text`; throws InvalidInputError naming the option if the text is
/// not a value of the field's type or the value is out of range (field unchanged then).
template <typename T>
void setOption(const OptionSpec& spec, T& field, const std::string& text) {
  T value = field;
  bool parsed = false;
  if constexpr (std::is_enum_v<T>) {
    int code = 0;
    parsed = parseChoice(spec, text, &code);
    value = static_cast<T>(code);
  } else if constexpr (std::is_same_v<T, int>) {
    parsed = spec.choices.empty() ? parseOptionText(text, &value) : parseChoice(spec, text, &value);
  } else {
    parsed = parseOptionText(text, &value);
  }
  if (!parsed) {
    std::string kind = rangeText(spec, false, false);
    if constexpr (!std::is_enum_v<T>) {
      if (spec.choices.empty()) kind = optionTextKind(value);
    }
    throw InvalidInputError("option " + std::string(spec.name) + ": '" + text + "' is not " + kind);
  }
  checkOptionRange(spec, value);
  field = value;
}

/// Sets the fields of `options` named in `values` (name -> text); returns how many.
/// Names that are no field of Options are ignored.
template <typename Options>
int setOptions(Options& options, const std::map<std::string, std::string>& values) {
  int set = 0;
  forEachOption(options, [&](const OptionSpec& spec, auto& field) {
    const auto it = values.find(spec.name);
    if (it == values.end()) return;
    setOption(spec, field, it->second);
    ++set;
  });
  return set;
}

/// Throws InvalidInputError for the first field of `options` out of its range.
template <typename Options>
void checkOptions(const Options& options) {
  forEachOption(options, [](const OptionSpec& spec, const auto& field) { checkOptionRange(spec, field); });
}

/// One row of the documentation of an option struct.
struct OptionDoc {
  std::string name;
  std::string default_text;
  std::string unit;
  std::string range;
  std::string description;
};

/// The documentation of every field of Options, the defaults those of `defaults`.
template <typename Options>
std::vector<OptionDoc> optionDocs(const Options& defaults = Options()) {
  std::vector<OptionDoc> docs;
  forEachOption(defaults, [&](const OptionSpec& spec, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    constexpr bool is_number = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
    docs.push_back({spec.name, optionValueText(spec, field), spec.unit,
                    rangeText(spec, is_number || std::is_same_v<T, cv::Size>, std::is_same_v<T, bool>),
                    spec.description});
  });
  return docs;
}

/// The markdown table of `docs` (columns option, default, unit, range, meaning), as the
/// documentation shows it (test_option_schema checks that every table is in the docs).
std::string markdownOptionTable(const std::vector<OptionDoc>& docs);

/// The entries of a flat YAML file (key: value per line, as config/detector.yaml) as
/// text; throws IoError naming the file if it cannot be read or is not such a map.
std::map<std::string, std::string> readOptionFile(const std::string& path);

}  // namespace oneshot_calib::core
