#include "oneshot_calib/io/detection_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/io/board_validation.h"
#include "oneshot_calib/io/calibration_validation.h"
#include "oneshot_calib/io/structured_text.h"

namespace oneshot_calib::core {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

/// A number with `format`, or null if it is not finite (JSON has no NaN or Inf).
std::string number(double value, const char* format) {
  if (!std::isfinite(value)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

void appendBoard(std::ostringstream& out, const Board& board) {
  checkBoardCounts(board);
  out << "{\"id\": " << board.id << ", \"rows\": " << board.rows << ", \"cols\": " << board.cols
      << ",\n   \"corners\": [";
  for (size_t i = 0; i < board.corners_px.size(); ++i) {
    const cv::Point2d& p = board.corners_px[i];
    out << (i ? ", " : "") << '[' << number(p.x, "%.6f") << ", " << number(p.y, "%.6f") << ']';
  }
  out << "],\n   \"covariances\": [";
  for (size_t i = 0; i < board.covariances_px2.size(); ++i) {
    const cv::Vec3d& c = board.covariances_px2[i];
    out << (i ? ", " : "") << '[' << number(c[0], "%.6g") << ", " << number(c[1], "%.6g") << ", "
        << number(c[2], "%.6g") << ']';
  }
  out << "]}";
}

cv::FileNode required(const cv::FileNode& node, const char* what) {
  if (node.isNone()) throw InvalidInputError(std::string("detections JSON: missing \"") + what + "\"");
  return node;
}

/// A whole number in int's range.
int integer(const cv::FileNode& node, const char* what) {
  if (!required(node, what).isInt()) throw InvalidInputError(std::string("detections JSON: \"") + what + "\" must be an integer");
  return static_cast<int>(node);
}

/// The finite numbers of a [a, b, ...] array of exactly `count` entries.
std::vector<double> numbers(const cv::FileNode& node, size_t count, const std::string& what) {
  if (!node.isSeq() || node.size() != count) {
    throw InvalidInputError("detections JSON: " + what + " must be an array of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (const cv::FileNode& v : node) {
    if (!v.isReal() && !v.isInt()) throw InvalidInputError("detections JSON: " + what + " holds a non-number");
    values.push_back(static_cast<double>(v));
    if (!std::isfinite(values.back())) throw InvalidInputError("detections JSON: " + what + " is not finite");
  }
  return values;
}

Board parseBoard(const cv::FileNode& node, size_t index) {
  const std::string where = "board " + std::to_string(index);
  Board board;
  board.id = integer(node["id"], "id");
  board.rows = integer(node["rows"], "rows");
  board.cols = integer(node["cols"], "cols");
  const cv::FileNode corners = required(node["corners"], "corners");
  const cv::FileNode covariances = required(node["covariances"], "covariances");
  if (!corners.isSeq() || !covariances.isSeq()) {
    throw InvalidInputError("detections JSON: " + where + ": corners and covariances must be arrays");
  }
  for (const cv::FileNode& c : corners) {
    const std::vector<double> uv = numbers(c, 2, where + " corner");
    board.corners_px.emplace_back(uv[0], uv[1]);
  }
  for (const cv::FileNode& c : covariances) {
    const std::vector<double> s = numbers(c, 3, where + " covariance");
    board.covariances_px2.emplace_back(s[0], s[1], s[2]);
  }
  try {
    checkBoard(board);
  } catch (const InvalidInputError& e) {
    throw InvalidInputError("detections JSON: " + where + " (" + e.what() + ")");
  }
  return board;
}

/// Throws InvalidInputError for a bad field, IoError for bad text or an image size.
ImageDetections parseDetections(const std::string& json) {
  const cv::FileStorage fs = openStructuredText(json, StructuredFormat::kJson, "detections JSON");
  ImageDetections detections;
  const cv::FileNode image = required(fs["image"], "image");
  if (!image.isString()) throw InvalidInputError("detections JSON: \"image\" must be a string");
  detections.image = static_cast<std::string>(image);
  // An escape such as \f gives a control character toJson could only write as \u00XX,
  // which cv::FileStorage does not read: such a name is rejected here.
  const auto control = [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; };
  if (std::any_of(detections.image.begin(), detections.image.end(), control)) {
    throw InvalidInputError("detections JSON: \"image\" holds a control character");
  }
  detections.width_px = integer(fs["width"], "width");
  detections.height_px = integer(fs["height"], "height");
  checkImageSize(detections.width_px, detections.height_px, "detections JSON: width and height");
  detections.detect_ms = static_cast<double>(required(fs["detect_ms"], "detect_ms"));
  const cv::FileNode boards = required(fs["boards"], "boards");
  if (!boards.isSeq()) throw InvalidInputError("detections JSON: \"boards\" must be an array");
  for (const cv::FileNode& b : boards) detections.boards.push_back(parseBoard(b, detections.boards.size()));
  return detections;
}

}  // namespace

std::string toJson(const ImageDetections& detections) {
  std::ostringstream out;
  out << "{\"image\": " << quoted(detections.image) << ", \"width\": " << detections.width_px
      << ", \"height\": " << detections.height_px << ", \"detect_ms\": " << number(detections.detect_ms, "%.3f")
      << ",\n \"boards\": [";
  for (size_t i = 0; i < detections.boards.size(); ++i) {
    out << (i ? ",\n  " : "\n  ");
    appendBoard(out, detections.boards[i]);
  }
  out << "]}\n";
  return out.str();
}

ImageDetections detectionsFromJson(const std::string& json) {
  try {
    return readNodes("detections JSON", [&] { return parseDetections(json); });
  } catch (const IoError& e) {
    throw InvalidInputError(e.what());
  }
}

void writeDetectionsJson(const std::string& path, const ImageDetections& detections) {
  const std::string json = toJson(detections);
  writeTextFile(path, [&](std::FILE* file) { std::fputs(json.c_str(), file); });
}

ImageDetections readDetectionsJson(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw IoError("cannot open detections file '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  try {
    return detectionsFromJson(text.str());
  } catch (const InvalidInputError& e) {
    throw IoError("'" + path + "': " + e.what());
  }
}

}  // namespace oneshot_calib::core
