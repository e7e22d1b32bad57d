#pragma once
/// A YAML parser of our own for untrusted files, in front of cv::FileStorage: OpenCV 4.6's
/// YAML parser loops for ever on some malformed texts (docs/robustness.md), its JSON parser
/// does not. The YAML is parsed here and handed on as JSON, so every reader keeps reading
/// cv::FileNode.
///
/// The subset is what the project's files use: camera_calibration_parsers' camera_info
/// files, OpenCV's own YAML output, our reports, option and board catalogue files:
/// - block mappings and block sequences, indented by spaces ("key:" followed by a
///   sequence at the same indentation too);
/// - flow sequences and mappings ([a, b], {k: v}), also across lines;
/// - plain, 'single-quoted' and "double-quoted" scalars (escapes \" \\ \n \t \/);
/// - comments; %-directives and one "---" before the document, "..." after it;
/// - the tag !!opencv-matrix (OpenCV's matrices), as cv::FileStorage's JSON "type_id".
/// Rejected with the line: anchors and aliases, block scalars (| >), other tags, plain
/// scalars over several lines, empty values, duplicate keys, a document that is not a
/// mapping, several documents, tabs in indentation, nesting deeper than the limit.
///
/// Scalars keep cv::FileStorage's YAML typing: an integer is an int (a real beyond the
/// 32-bit range), a decimal number or .inf / .nan a real, anything else a string.
#include <string>

namespace oneshot_calib::core {

/// The JSON text of the YAML mapping `text`. Throws IoError "`source`:LINE: ..." for
/// anything outside the subset above or nested deeper than `max_depth` levels.
std::string yamlToJson(const std::string& text, const std::string& source, int max_depth);

}  // namespace oneshot_calib::core
