#include "oneshot_calib/io/yaml_subset_parser.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr size_t kNone = std::string::npos;

/// One line of content: its number (from 1), indentation [spaces] and text without the
/// indentation, the comment and trailing blanks.
struct YamlLine {
  int number = 0;
  int indent = 0;
  std::string text;
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }

/// A quote opens a quoted scalar only where a token begins.
bool tokenStart(const std::string& s, size_t i) {
  if (i == 0) return true;
  const char p = s[i - 1];
  return isBlank(p) || p == '[' || p == '{' || p == ',' || p == ':';
}

/// The position after the quoted scalar that starts at s[i], kNone if it is not closed.
size_t skipQuoted(const std::string& s, size_t i) {
  const char quote = s[i];
  for (size_t k = i + 1; k < s.size(); ++k) {
    if (quote == '"' && s[k] == '\\') {
      ++k;
    } else if (s[k] == quote) {
      if (quote == '\'' && k + 1 < s.size() && s[k + 1] == '\'') {
        ++k;
      } else {
        return k + 1;
      }
    }
  }
  return kNone;
}

/// Bracket balance of a flow text, quoted scalars skipped.
int openBrackets(const std::string& s) {
  int open = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if ((s[i] == '"' || s[i] == '\'') && tokenStart(s, i)) {
      const size_t after = skipQuoted(s, i);
      if (after == kNone) return open;
      i = after - 1;
    } else if (s[i] == '[' || s[i] == '{') {
      ++open;
    } else if (s[i] == ']' || s[i] == '}') {
      --open;
    }
  }
  return open;
}

/// The ':' that ends a block mapping key: the first outside quotes and brackets that a
/// blank or the end of the line follows; kNone if there is none.
size_t keyColon(const std::string& text) {
  if (text.empty() || text[0] == '[' || text[0] == '{') return kNone;
  int brackets = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((c == '"' || c == '\'') && tokenStart(text, i)) {
      const size_t after = skipQuoted(text, i);
      if (after == kNone) return kNone;
      i = after - 1;
    } else if (c == '[' || c == '{') {
      ++brackets;
    } else if (c == ']' || c == '}') {
      --brackets;
    } else if (c == ':' && brackets == 0 && (i + 1 == text.size() || isBlank(text[i + 1]))) {
      return i;
    }
  }
  return kNone;
}

bool isSequenceEntry(const std::string& text) { return text[0] == '-' && (text.size() == 1 || isBlank(text[1])); }

std::string trimmed(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t");
  if (begin == kNone) return "";
  return s.substr(begin, s.find_last_not_of(" \t") + 1 - begin);
}

bool isInteger(const std::string& s) {
  const size_t digits = s[0] == '-' || s[0] == '+' ? 1 : 0;
  return s.size() > digits && s.find_first_not_of("0123456789", digits) == kNone;
}

/// sign? (digits ('.' digits*)? | '.' digits) exponent?, with a point or an exponent.
bool isDecimal(const std::string& s) {
  size_t i = s[0] == '-' || s[0] == '+' ? 1 : 0;
  const size_t start = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  const size_t integer_digits = i - start;
  bool point = false;
  size_t fraction_digits = 0;
  if (i < s.size() && s[i] == '.') {
    point = true;
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ++fraction_digits;
  }
  if (integer_digits + fraction_digits == 0) return false;
  bool exponent = false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    size_t k = i + 1;
    if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
    const size_t exponent_start = k;
    while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
    if (k == exponent_start) return false;
    exponent = true;
    i = k;
  }
  return i == s.size() && (point || exponent);
}

/// A real as cv::FileStorage's JSON reads it back exactly (".inf" and ".nan" as in YAML).
std::string realText(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char text[40];
  const std::to_chars_result end = std::to_chars(text, text + sizeof(text), value);  // shortest exact
  std::string out(text, end.ptr);
  if (out.find_first_of(".e") == kNone) out += ".0";
  return out;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// A plain scalar typed as cv::FileStorage's YAML reader types it.
std::string plainScalar(const std::string& s) {
  if (isInteger(s)) {
    errno = 0;
    const long long value = std::strtoll(s.c_str(), nullptr, 10);
    if (errno != ERANGE && value >= INT_MIN && value <= INT_MAX) return std::to_string(value);
    return realText(std::strtod(s.c_str(), nullptr));
  }
  if (isDecimal(s)) return realText(std::strtod(s.c_str(), nullptr));
  const std::string body = s[0] == '-' || s[0] == '+' ? s.substr(1) : s;
  if (body == ".inf" || body == ".Inf" || body == ".INF") return s[0] == '-' ? "-.inf" : ".inf";
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return ".nan";
  return jsonString(s);
}

class YamlSubsetParser {
 public:
  YamlSubsetParser(const std::string& text, std::string source, int max_depth)
      : source_(std::move(source)), max_depth_(max_depth) {
    splitLines(text);
  }

  std::string json() {
    if (lines_.empty()) return "{}";
    const YamlLine& first = lines_.front();
    if (isSequenceEntry(first.text) || keyColon(first.text) == kNone) fail(first.number, "the document is not a mapping");
    std::string out = mapping(first.indent, 0);
    if (pos_ < lines_.size()) {
      const YamlLine& line = lines_[pos_];
      fail(line.number, line.indent < first.indent ? "indented less than the first line" : "unexpected indentation");
    }
    return out;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw IoError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  void checkDepth(int depth, int line) const {
    if (depth > max_depth_) fail(line, "nested deeper than " + std::to_string(max_depth_) + " levels");
  }

  void splitLines(const std::string& text) {
    bool content = false, document = false, ended = false;
    int number = 0;
    for (size_t start = 0; start <= text.size();) {
      size_t end = text.find('\n', start);
      if (end == kNone) end = text.size();
      std::string raw = text.substr(start, end - start);
      start = end + 1;
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      YamlLine line = stripped(raw, number);
      if (line.text.empty()) continue;
      if (ended) fail(number, "text after the end of the document (...)");
      if (line.text[0] == '%') {
        if (content || document || line.indent > 0) fail(number, "directive inside the document");
        continue;
      }
      if (line.text == "---" || line.text.rfind("--- ", 0) == 0) {
        if (content || document) fail(number, "a second document (---)");
        if (line.text != "---") fail(number, "text after ---");
        document = true;
        continue;
      }
      if (line.text == "...") {
        ended = true;
        continue;
      }
      content = true;
      lines_.push_back(std::move(line));
    }
  }

  YamlLine stripped(const std::string& raw, int number) const {
    YamlLine line;
    line.number = number;
    size_t i = 0;
    while (i < raw.size() && raw[i] == ' ') ++i;
    const size_t content = raw.find_first_not_of(" \t");
    if (content == kNone || raw[content] == '#') return line;
    if (content != i) fail(number, "tab in the indentation");
    line.indent = static_cast<int>(i);
    size_t end = raw.size();
    for (size_t k = i; k < raw.size(); ++k) {
      if (raw[k] == '\r') fail(number, "carriage return inside a line");
      if ((raw[k] == '"' || raw[k] == '\'') && tokenStart(raw, k)) {
        const size_t after = skipQuoted(raw, k);
        if (after == kNone) fail(number, "quoted string not closed on its line");
        k = after - 1;
      } else if (raw[k] == '#' && isBlank(raw[k - 1])) {
        end = k;
        break;
      }
    }
    line.text = trimmed(raw.substr(i, end - i));
    return line;
  }

  /// The block mapping whose keys are at `indent`.
  std::string mapping(int indent, int depth) {
    checkDepth(depth, lines_[pos_].number);
    std::string out = "{";
    std::set<std::string> keys;
    while (pos_ < lines_.size() && lines_[pos_].indent >= indent) {
      const YamlLine& line = lines_[pos_];
      if (line.indent > indent) fail(line.number, "unexpected indentation");
      if (isSequenceEntry(line.text)) break;
      const size_t colon = keyColon(line.text);
      if (colon == kNone) fail(line.number, "expected \"key: value\"");
      const std::string key = keyText(trimmed(line.text.substr(0, colon)), line.number);
      if (!keys.insert(key).second) fail(line.number, "duplicate key \"" + key + "\"");
      if (out.size() > 1) out += ',';
      out += jsonString(key) + ':';
      const int number = line.number;
      const std::string rest = trimmed(line.text.substr(colon + 1));
      ++pos_;
      out += value(rest, number, indent, depth + 1);
    }
    return out + "}";
  }

  /// The block sequence whose "- " entries are at `indent`.
  std::string sequence(int indent, int depth) {
    checkDepth(depth, lines_[pos_].number);
    std::string out = "[";
    while (pos_ < lines_.size() && lines_[pos_].indent >= indent) {
      YamlLine& line = lines_[pos_];
      if (line.indent > indent) fail(line.number, "unexpected indentation");
      if (!isSequenceEntry(line.text)) break;
      if (out.size() > 1) out += ',';
      size_t k = 1;
      while (k < line.text.size() && isBlank(line.text[k])) ++k;
      if (k < line.text.size()) {
        // The entry's content starts a node at its own column, on the same line.
        line.indent += static_cast<int>(k);
        line.text = line.text.substr(k);
        out += blockNode(indent, depth + 1);
        continue;
      }
      const int number = line.number;
      ++pos_;
      if (pos_ >= lines_.size() || lines_[pos_].indent <= indent) fail(number, "empty sequence entry");
      out += blockNode(indent, depth + 1);
    }
    return out + "]";
  }

  /// The node that starts at the current line, more indented than `owner_indent`.
  std::string blockNode(int owner_indent, int depth) {
    const YamlLine& line = lines_[pos_];
    if (isSequenceEntry(line.text)) return sequence(line.indent, depth);
    if (keyColon(line.text) != kNone) return mapping(line.indent, depth);
    const YamlLine copy = line;
    ++pos_;
    return inlineNode(copy.text, copy.number, owner_indent, depth);
  }

  /// The value of a key whose text after the ':' is `rest`.
  std::string value(std::string rest, int number, int indent, int depth) {
    std::string tag;
    if (!rest.empty() && rest[0] == '!') {
      const size_t end = rest.find_first_of(" \t");
      tag = rest.substr(0, end);
      rest = end == kNone ? "" : trimmed(rest.substr(end));
      if (tag != "!!opencv-matrix") fail(number, "unsupported tag " + tag);
    }
    std::string node;
    if (!rest.empty()) {
      if (isSequenceEntry(rest) || keyColon(rest) != kNone) fail(number, "a second node on the line of a key");
      node = inlineNode(rest, number, indent, depth);
    } else if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
      node = blockNode(indent, depth);
    } else if (pos_ < lines_.size() && lines_[pos_].indent == indent && isSequenceEntry(lines_[pos_].text)) {
      node = sequence(indent, depth);
    } else {
      fail(number, "no value");
    }
    if (tag.empty()) return node;
    if (node[0] != '{') fail(number, "!!opencv-matrix on something other than a mapping");
    return "{\"type_id\":\"opencv-matrix\"" + std::string(node == "{}" ? "" : ",") + node.substr(1);
  }

  /// A scalar or a flow collection written on one line (flow collections may continue on
  /// the following lines that are more indented than `owner_indent`).
  std::string inlineNode(const std::string& text, int number, int owner_indent, int depth) {
    if (text[0] != '[' && text[0] != '{') return scalar(text, number);
    std::string flow = text;
    while (openBrackets(flow) > 0 && pos_ < lines_.size() && lines_[pos_].indent > owner_indent) {
      flow += ' ' + lines_[pos_].text;
      ++pos_;
    }
    size_t i = 0;
    std::string out;
    flowNode(flow, &i, depth, number, &out);
    while (i < flow.size() && isBlank(flow[i])) ++i;
    if (i != flow.size()) fail(number, "text after a flow collection");
    return out;
  }

  std::string scalar(const std::string& text, int number) const {
    if (text[0] == '"' || text[0] == '\'') {
      size_t i = 0;
      const std::string value = quoted(text, &i, number);
      if (!trimmed(text.substr(i)).empty()) fail(number, "text after a quoted string");
      return jsonString(value);
    }
    checkPlainStart(text[0], number);
    return plainScalar(text);
  }

  void checkPlainStart(char c, int number) const {
    if (std::strchr("&*!|>@`%?#,[]{}", c) != nullptr) {
      fail(number, std::string("unsupported YAML (a plain value starting with '") + c + "')");
    }
  }

  std::string keyText(const std::string& key, int number) const {
    if (key.empty()) fail(number, "empty key");
    if (key[0] == '"' || key[0] == '\'') {
      size_t i = 0;
      const std::string value = quoted(key, &i, number);
      if (i != key.size()) fail(number, "text after a quoted key");
      if (value.empty()) fail(number, "empty key");
      return value;
    }
    checkPlainStart(key[0], number);
    return key;
  }

  std::string quoted(const std::string& s, size_t* i, int number) const {
    const char quote = s[(*i)++];
    std::string value;
    while (*i < s.size()) {
      const char c = s[(*i)++];
      if (quote == '\'') {
        if (c != '\'') {
          value += c;
        } else if (*i < s.size() && s[*i] == '\'') {
          value += '\'';
          ++*i;
        } else {
          return value;
        }
      } else if (c == '"') {
        return value;
      } else if (c == '\\' && *i < s.size()) {
        const char e = s[(*i)++];
        const char* escapes = "\"\\/nt";
        const char* decoded = "\"\\/\n\t";
        const char* found = std::strchr(escapes, e);
        if (found == nullptr || e == '\0') fail(number, std::string("unsupported escape \\") + e);
        value += decoded[found - escapes];
      } else {
        value += c;
      }
    }
    fail(number, "quoted string not closed");
  }

  void flowNode(const std::string& s, size_t* i, int depth, int number, std::string* out) const {
    while (*i < s.size() && isBlank(s[*i])) ++*i;
    if (*i >= s.size()) fail(number, "flow collection not closed");
    const char open = s[*i];
    if (open != '[' && open != '{') {
      *out += flowScalar(s, i, number);
      return;
    }
    checkDepth(depth, number);
    const char close = open == '[' ? ']' : '}';
    ++*i;
    *out += open;
    std::set<std::string> keys;
    for (bool first = true;; first = false) {
      while (*i < s.size() && isBlank(s[*i])) ++*i;
      if (*i >= s.size()) fail(number, "flow collection not closed");
      if (s[*i] == close) break;  // also after a trailing comma
      if (!first) {
        if (s[*i] != ',') fail(number, std::string("expected ',' or '") + close + "'");
        ++*i;
        while (*i < s.size() && isBlank(s[*i])) ++*i;
        if (*i < s.size() && s[*i] == close) break;
        *out += ',';
      }
      if (open == '{') {
        const std::string key = flowKey(s, i, number);
        if (!keys.insert(key).second) fail(number, "duplicate key \"" + key + "\"");
        *out += jsonString(key) + ':';
      }
      flowNode(s, i, depth + 1, number, out);
    }
    ++*i;
    *out += close;
  }

  /// A key of a flow mapping and its ':'.
  std::string flowKey(const std::string& s, size_t* i, int number) const {
    std::string key;
    if (s[*i] == '"' || s[*i] == '\'') {
      key = quoted(s, i, number);
    } else {
      const size_t start = *i;
      while (*i < s.size() && std::strchr(",[]{}", s[*i]) == nullptr &&
             !(s[*i] == ':' && (*i + 1 == s.size() || std::strchr(" \t,[]{}", s[*i + 1]) != nullptr))) {
        ++*i;
      }
      key = trimmed(s.substr(start, *i - start));
      if (!key.empty()) checkPlainStart(key[0], number);
    }
    if (key.empty()) fail(number, "empty key");
    while (*i < s.size() && isBlank(s[*i])) ++*i;
    if (*i >= s.size() || s[*i] != ':') fail(number, "expected ':' after the key \"" + key + "\"");
    ++*i;
    return key;
  }

  /// A scalar inside a flow collection: quoted, or plain up to the next , ] or }.
  std::string flowScalar(const std::string& s, size_t* i, int number) const {
    if (s[*i] == '"' || s[*i] == '\'') return jsonString(quoted(s, i, number));
    const size_t start = *i;
    while (*i < s.size() && std::strchr(",[]{}", s[*i]) == nullptr) ++*i;
    const std::string text = trimmed(s.substr(start, *i - start));
    if (text.empty()) fail(number, "empty value");
    checkPlainStart(text[0], number);
    if (keyColon(text) != kNone) fail(number, "unsupported YAML (a \"key: value\" pair inside a flow sequence)");
    return plainScalar(text);
  }

  std::string source_;
  int max_depth_;
  std::vector<YamlLine> lines_;
  size_t pos_ = 0;
};

}  // namespace

std::string yamlToJson(const std::string& text, const std::string& source, int max_depth) {
  return YamlSubsetParser(text, source, max_depth).json();
}

}  // namespace oneshot_calib::core
