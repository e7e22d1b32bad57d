#include "oneshot_calib/io/structured_text.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/yaml_subset_parser.h"

namespace oneshot_calib::core {
namespace {

/// Nesting of JSON's brackets, quoted strings skipped.
class FlowDepth {
 public:
  /// Feeds one character; returns the current bracket depth.
  int feed(char ch) {
    if (in_string_) {
      if (escaped_) {
        escaped_ = false;
      } else if (ch == '\\') {
        escaped_ = true;
      } else if (ch == '"') {
        in_string_ = false;
      }
      return depth_;
    }
    if (ch == '"') in_string_ = true;
    if (ch == '[' || ch == '{') ++depth_;
    if ((ch == ']' || ch == '}') && depth_ > 0) --depth_;
    return depth_;
  }

 private:
  int depth_ = 0;
  bool in_string_ = false;
  bool escaped_ = false;
};

}  // namespace

void checkStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                         const StructuredTextLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw IoError(source + ": " + std::to_string(text.size()) + " bytes, more than the limit of " +
                  std::to_string(limits.max_bytes));
  }
  FlowDepth flow;
  const auto where = [&](size_t i) {
    return source + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(i), '\n'));
  };
  for (size_t i = 0; i < text.size(); ++i) {
    // Neither YAML nor JSON allows raw control characters (OpenCV's JSON parser takes
    // them into strings it cannot write back).
    const unsigned char ch = static_cast<unsigned char>(text[i]);
    if ((ch < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || ch == 0x7f) {
      throw IoError(where(i) + ": control character " + std::to_string(ch));
    }
    // YAML's nesting is counted by its parser (yaml_subset_parser.h).
    if (format == StructuredFormat::kJson && flow.feed(text[i]) > limits.max_depth) {
      throw IoError(where(i) + ": nested deeper than " + std::to_string(limits.max_depth) + " levels");
    }
  }
}

cv::FileStorage openStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                                   const StructuredTextLimits& limits) {
  checkStructuredText(text, format, source, limits);
  const bool yaml = format == StructuredFormat::kYaml;
  // YAML is parsed by our own parser and read by OpenCV as the JSON it gives: OpenCV's
  // YAML parser has endless loops on malformed input (docs/robustness.md).
  const std::string json = yaml ? yamlToJson(text, source, limits.max_depth) : text;
  cv::FileStorage storage;
  try {
    storage.open(json, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
  } catch (const cv::Exception& e) {
    throw IoError(source + ": not a " + (yaml ? "YAML" : "JSON") + " file (" + e.err + ")");
  } catch (const std::exception& e) {  // the parser lets std::length_error through, for one
    throw IoError(source + ": not a " + std::string(yaml ? "YAML" : "JSON") + " file (" + e.what() + ")");
  }
  if (!storage.isOpened()) throw IoError(source + ": not a " + std::string(yaml ? "YAML" : "JSON") + " file");
  return storage;
}

cv::FileStorage openStructuredFile(const std::string& path, StructuredFormat format,
                                   const StructuredTextLimits& limits) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw IoError(path + ": cannot open");
  const std::streamoff size = in.tellg();
  if (size < 0) throw IoError(path + ": cannot read");
  if (static_cast<unsigned long long>(size) > limits.max_bytes) {
    throw IoError(path + ": " + std::to_string(size) + " bytes, more than the limit of " +
                  std::to_string(limits.max_bytes));
  }
  in.seekg(0);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read error");
  return openStructuredText(text.str(), format, path, limits);
}

}  // namespace oneshot_calib::core
