#include "oneshot_calib/io/structured_text.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// Nesting of flow brackets, quoted strings and comments skipped.
class FlowDepth {
 public:
  explicit FlowDepth(StructuredFormat format) : yaml_(format == StructuredFormat::kYaml) {}

  /// Feeds one character; returns the current bracket depth.
  int feed(char ch) {
    if (comment_) {
      if (ch == '\n') comment_ = false;
      return depth_;
    }
    if (quote_ != 0) {
      if (escaped_) {
        escaped_ = false;
      } else if (ch == '\\' && quote_ == '"') {
        escaped_ = true;
      } else if (ch == quote_ || (ch == '\n' && quote_ == '\'')) {
        quote_ = 0;
      }
      return depth_;
    }
    if (ch == '"' || (yaml_ && ch == '\'' && after_space_)) quote_ = ch;
    if (yaml_ && ch == '#' && after_space_) comment_ = true;
    if (ch == '[' || ch == '{') ++depth_;
    if ((ch == ']' || ch == '}') && depth_ > 0) --depth_;
    after_space_ = ch == ' ' || ch == '\t' || ch == '\n' || ch == '[' || ch == '{' || ch == ',' || ch == ':';
    return depth_;
  }

 private:
  bool yaml_;
  int depth_ = 0;
  char quote_ = 0;
  bool escaped_ = false;
  bool comment_ = false;
  bool after_space_ = true;
};

/// YAML block nesting at the start of a line: the open indentation levels below the top
/// one, plus one per "- " that begins an entry on that line; -1 for a line indented less
/// than the first. `indents` is the stack of open levels.
int blockDepth(const std::string& text, size_t line_start, std::vector<size_t>* indents) {
  size_t i = line_start;
  while (i < text.size() && text[i] == ' ') ++i;
  if (i >= text.size() || text[i] == '\n' || text[i] == '#') return std::max(0, static_cast<int>(indents->size()) - 1);
  const size_t indent = i - line_start;
  // Less indented than the document's first line: invalid YAML, and a case that can
  // keep OpenCV's parser busy without end (" w:9\ncaM-\no").
  if (!indents->empty() && indent < indents->front()) return -1;
  while (!indents->empty() && indents->back() > indent) indents->pop_back();
  if (indents->empty() || indents->back() < indent) indents->push_back(indent);
  int dashes = 0;
  while (i + 1 < text.size() && text[i] == '-' && (text[i + 1] == ' ' || text[i + 1] == '\t')) {
    ++dashes;
    i += 2;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  }
  return static_cast<int>(indents->size()) - 1 + dashes;
}

}  // namespace

void checkStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                         const StructuredTextLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw IoError(source + ": " + std::to_string(text.size()) + " bytes, more than the limit of " +
                  std::to_string(limits.max_bytes));
  }
  FlowDepth flow(format);
  std::vector<size_t> indents;
  int block = 0;
  const auto where = [&](size_t i) {
    return source + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(i), '\n'));
  };
  for (size_t i = 0; i < text.size(); ++i) {
    // Neither YAML nor JSON allows raw control characters (OpenCV's YAML parser can
    // loop for ever on some, its JSON parser takes them into strings it cannot write back).
    const unsigned char ch = static_cast<unsigned char>(text[i]);
    if ((ch < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || ch == 0x7f) {
      throw IoError(where(i) + ": control character " + std::to_string(ch));
    }
    if (format == StructuredFormat::kYaml && (i == 0 || text[i - 1] == '\n')) {
      block = blockDepth(text, i, &indents);
      if (block < 0) throw IoError(where(i) + ": indented less than the first line");
      // A directive belongs before the document; one further down, indented or not
      // ("----a\n%\n\r", "---a{: 3\n  %Y0-,\n "), is another endless loop of OpenCV's parser.
      const size_t first = text.find_first_not_of(" \t", i);
      if (i > 0 && first < text.size() && text[first] == '%') {
        throw IoError(where(i) + ": directive after the first line");
      }
    }
    if (block + flow.feed(text[i]) > limits.max_depth) {
      throw IoError(where(i) + ": nested deeper than " + std::to_string(limits.max_depth) + " levels");
    }
  }
}

cv::FileStorage openStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                                   const StructuredTextLimits& limits) {
  checkStructuredText(text, format, source, limits);
  const bool yaml = format == StructuredFormat::kYaml;
  const std::string contents = yaml && text.rfind("%YAML", 0) != 0 ? "%YAML:1.0\n" + text : text;
  cv::FileStorage storage;
  try {
    storage.open(contents, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                               (yaml ? cv::FileStorage::FORMAT_YAML : cv::FileStorage::FORMAT_JSON));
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
