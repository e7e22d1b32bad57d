#pragma once
/// The guard in front of cv::FileStorage for untrusted YAML and JSON. OpenCV's parsers
/// recurse once per nesting level (a deeply nested file overflows the stack) and its YAML
/// parser loops for ever on some malformed texts: every reader checks the text's size,
/// characters and nesting first, and YAML is parsed by the project's own parser
/// (yaml_subset_parser.h) and handed to OpenCV as JSON.
#include <cstddef>
#include <string>

#include <opencv2/core.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

enum class StructuredFormat { kYaml, kJson };

/// Bounds on a YAML or JSON text; generous for every file the project reads or writes.
struct StructuredTextLimits {
  std::size_t max_bytes = 64u << 20;  ///< file size [bytes]
  int max_depth = 64;                 ///< nesting of collections (JSON: [ ] and { })
};

/// Throws IoError "`source`: ..." when `text` is larger than `limits` or holds a control
/// character other than tab, newline and carriage return, or (JSON) is nested deeper than
/// `limits` in brackets outside strings. (YAML's nesting is checked by its parser.)
void checkStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                         const StructuredTextLimits& limits = StructuredTextLimits());

/// Opens `text` for reading after checkStructuredText; YAML through yamlToJson (the
/// subset it documents). Throws IoError naming `source` (and the line, for YAML).
cv::FileStorage openStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                                   const StructuredTextLimits& limits = StructuredTextLimits());

/// Reads the file `path` (its size checked before it is read) and opens it as above.
cv::FileStorage openStructuredFile(const std::string& path, StructuredFormat format,
                                   const StructuredTextLimits& limits = StructuredTextLimits());

/// Returns read(), which walks the nodes of an opened text: OpenCV asserts when a node
/// is of another kind than asked (a key looked up in a list), which becomes IoError
/// "`source`: unexpected structure (...)".
template <typename Read>
auto readNodes(const std::string& source, Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const cv::Exception& e) {
    throw IoError(source + ": unexpected structure (" + e.err + ")");
  }
}

}  // namespace oneshot_calib::core
