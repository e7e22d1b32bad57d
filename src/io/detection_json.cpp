#include "oneshot_calib/io/detection_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "oneshot_calib/errors.h"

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

void checkCounts(const Board& board) {
  const size_t n = static_cast<size_t>(std::max(board.rows, 0)) * static_cast<size_t>(std::max(board.cols, 0));
  if (board.corners_px.size() != n || board.covariances_px2.size() != n) {
    throw InvalidInputError("board " + std::to_string(board.id) + ": " + std::to_string(board.rows) + "x" +
                            std::to_string(board.cols) + " needs " + std::to_string(n) + " corners and covariances, has " +
                            std::to_string(board.corners_px.size()) + " and " +
                            std::to_string(board.covariances_px2.size()));
  }
}

void appendBoard(std::ostringstream& out, const Board& board) {
  checkCounts(board);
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

/// The numbers of a [a, b, ...] array of exactly `count` entries.
std::vector<double> numbers(const cv::FileNode& node, size_t count, const std::string& what) {
  if (!node.isSeq() || node.size() != count) {
    throw InvalidInputError("detections JSON: " + what + " must be an array of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (const cv::FileNode& v : node) {
    if (!v.isReal() && !v.isInt()) throw InvalidInputError("detections JSON: " + what + " holds a non-number");
    values.push_back(static_cast<double>(v));
  }
  return values;
}

Board parseBoard(const cv::FileNode& node, size_t index) {
  const std::string where = "board " + std::to_string(index);
  Board board;
  board.id = static_cast<int>(required(node["id"], "id"));
  board.rows = static_cast<int>(required(node["rows"], "rows"));
  board.cols = static_cast<int>(required(node["cols"], "cols"));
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
  checkCounts(board);
  return board;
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
  cv::FileStorage fs;
  try {
    fs.open(json, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
  } catch (const cv::Exception& e) {
    throw InvalidInputError("detections JSON: cannot parse: " + e.msg);
  }
  if (!fs.isOpened()) throw InvalidInputError("detections JSON: cannot parse");
  ImageDetections detections;
  const cv::FileNode image = required(fs["image"], "image");
  if (!image.isString()) throw InvalidInputError("detections JSON: \"image\" must be a string");
  detections.image = static_cast<std::string>(image);
  detections.width_px = static_cast<int>(required(fs["width"], "width"));
  detections.height_px = static_cast<int>(required(fs["height"], "height"));
  detections.detect_ms = static_cast<double>(required(fs["detect_ms"], "detect_ms"));
  const cv::FileNode boards = required(fs["boards"], "boards");
  if (!boards.isSeq()) throw InvalidInputError("detections JSON: \"boards\" must be an array");
  for (const cv::FileNode& b : boards) detections.boards.push_back(parseBoard(b, detections.boards.size()));
  return detections;
}

void writeDetectionsJson(const std::string& path, const ImageDetections& detections) {
  const std::string json = toJson(detections);
  std::ofstream file(path);
  file << json;
  file.close();
  if (!file) throw IoError("cannot write detections to '" + path + "'");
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
