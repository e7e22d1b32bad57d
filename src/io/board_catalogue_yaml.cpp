#include "oneshot_calib/io/board_catalogue_yaml.h"

#include <cmath>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/structured_text.h"

namespace oneshot_calib::core {
namespace {

/// A scalar node as written: an integer, a number or a string.
std::string scalarText(const cv::FileNode& node) {
  if (node.isInt()) return std::to_string(static_cast<int>(node));
  if (node.isReal()) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.9g", static_cast<double>(node));
    return text;
  }
  if (node.isString()) return static_cast<std::string>(node);
  return node.isMap() ? "{...}" : node.isSeq() ? "[...]" : "~";
}

/// "{rows: 7, cols: 11, square_m: 0.0995}" as the entry was written.
std::string nodeText(const cv::FileNode& entry) {
  if (!entry.isMap()) return scalarText(entry);
  std::string text = "{";
  for (const std::string& key : entry.keys()) text += (text.size() > 1 ? ", " : "") + key + ": " + scalarText(entry[key]);
  return text + "}";
}

BoardCatalogueEntry readEntry(const cv::FileNode& node, const std::string& where) {
  if (!node.isMap()) throw IoError(where + ": an entry must be a map {rows, cols, square_m}");
  for (const std::string& key : node.keys())
    if (key != "rows" && key != "cols" && key != "square_m")
      throw IoError(where + ": unknown key '" + key + "' (expected rows, cols, square_m)");
  const auto integer = [&](const char* key) {
    const cv::FileNode value = node[key];
    if (!value.isInt()) throw IoError(where + ": " + key + " must be an integer (inner corners)");
    return static_cast<int>(value);
  };
  BoardCatalogueEntry entry;
  entry.rows = integer("rows");
  entry.cols = integer("cols");
  const cv::FileNode square = node["square_m"];
  if (!square.isReal() && !square.isInt()) throw IoError(where + ": square_m must be a number [m]");
  entry.square_m = static_cast<double>(square);
  return entry;
}

BoardCatalogue readCatalogue(const cv::FileStorage& storage, const std::string& path) {
  const cv::FileNode root = storage.root();
  if (!root.isMap()) throw IoError(path + ": expected a map with the key boards");
  for (const std::string& key : root.keys())
    if (key != "boards") throw IoError(path + ": unknown key '" + key + "' (expected boards)");
  const cv::FileNode boards = root["boards"];
  if (!boards.isSeq() || boards.size() == 0)
    throw IoError(path + ": boards must be a non-empty list of {rows, cols, square_m}");
  std::vector<BoardCatalogueEntry> entries;
  for (size_t i = 0; i < boards.size(); ++i) {
    const cv::FileNode node = boards[static_cast<int>(i)];
    entries.push_back(readEntry(node, path + ": entry " + std::to_string(i) + " " + nodeText(node)));
  }
  try {
    return BoardCatalogue(std::move(entries));
  } catch (const InvalidInputError& e) {
    throw IoError(path + ": " + e.what());
  }
}

}  // namespace

BoardCatalogue readBoardCatalogue(const std::string& path) {
  const cv::FileStorage storage = openStructuredFile(path, StructuredFormat::kYaml);
  return readNodes(path, [&] { return readCatalogue(storage, path); });
}

}  // namespace oneshot_calib::core
