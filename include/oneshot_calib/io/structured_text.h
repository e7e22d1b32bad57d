#pragma once
/// The guard in front of cv::FileStorage for untrusted YAML and JSON: OpenCV's parser
/// recurses once per nesting level and overflows the stack on a deeply nested file, so
/// every reader of YAML or JSON checks the text's size and nesting depth first.
#include <cstddef>
#include <string>

#include <opencv2/core.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

enum class StructuredFormat { kYaml, kJson };

/// Bounds on a YAML or JSON text; generous for every file the project reads or writes.
struct StructuredTextLimits {
  std::size_t max_bytes = 64u << 20;  ///< file size [bytes]
  int max_depth = 64;                 ///< nesting of [ ] { } and of YAML block indentation
};

/// Throws IoError "`source`: ..." when `text` is larger or nested deeper than `limits`
/// or holds a control character other than tab, newline and carriage return, or (YAML)
/// a line indented less than the first.
/// Depth counts flow brackets outside quoted strings and comments, plus, for YAML, the
/// open block indentation levels and "- " sequence entries that start a line.
void checkStructuredText(const std::string& text, StructuredFormat format, const std::string& source,
                         const StructuredTextLimits& limits = StructuredTextLimits());

/// Opens `text` for reading after checkStructuredText (a YAML text without a %YAML
/// directive gets one, as cv::FileStorage needs it). Throws IoError naming `source`.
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
