#include "oneshot_calib/calibration/board_catalogue.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

bool sameGrid(const BoardCatalogueEntry& e, int rows, int cols) {
  return (e.rows == rows && e.cols == cols) || (e.rows == cols && e.cols == rows);
}

bool inside(const BoardCatalogueEntry& e, int rows, int cols) {
  return (rows <= e.rows && cols <= e.cols) || (rows <= e.cols && cols <= e.rows);
}

std::string entryName(size_t index, const BoardCatalogueEntry& entry) {
  return "entry " + std::to_string(index) + " " + entryText(entry);
}

}  // namespace

std::string entryText(const BoardCatalogueEntry& entry) {
  char text[96];
  std::snprintf(text, sizeof(text), "{rows: %d, cols: %d, square_m: %.9g}", entry.rows, entry.cols, entry.square_m);
  return text;
}

BoardCatalogue::BoardCatalogue(std::vector<BoardCatalogueEntry> entries) : entries_(std::move(entries)) {
  for (size_t i = 0; i < entries_.size(); ++i) {
    const BoardCatalogueEntry& e = entries_[i];
    if (e.rows < 2 || e.cols < 2)
      throw InvalidInputError(entryName(i, e) + ": rows and cols must be at least 2 (inner corners)");
    if (!std::isfinite(e.square_m) || e.square_m <= 0.0)
      throw InvalidInputError(entryName(i, e) + ": square_m must be finite and positive");
    for (size_t j = 0; j < i; ++j)
      if (sameGrid(entries_[j], e.rows, e.cols))
        throw InvalidInputError(entryName(i, e) + " has the grid of " + entryName(j, entries_[j]) +
                                " (a grid matches in either orientation): give each grid once");
  }
}

BoardAssignment BoardCatalogue::assign(int rows, int cols) const {
  BoardAssignment assignment;
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (sameGrid(entries_[i], rows, cols)) {
      assignment.kind = BoardAssignment::Kind::kEntry;
      assignment.square_m = entries_[i].square_m;
      assignment.containing = {static_cast<int>(i)};
      return assignment;
    }
    if (inside(entries_[i], rows, cols)) assignment.containing.push_back(static_cast<int>(i));
  }
  if (assignment.containing.empty()) return assignment;
  const double square_m = entries_[assignment.containing.front()].square_m;
  for (int i : assignment.containing)
    if (entries_[i].square_m != square_m) return assignment;
  assignment.kind = BoardAssignment::Kind::kSubGrid;
  assignment.square_m = square_m;
  return assignment;
}

double mostCommonSquare(const std::vector<double>& squares_m) {
  std::map<double, int> counts;
  for (double s : squares_m) ++counts[s];
  double best = 0.0;
  int best_count = 0;
  for (const auto& [square, count] : counts)
    if (count > best_count) {
      best = square;
      best_count = count;
    }
  return best;
}

}  // namespace oneshot_calib::core
