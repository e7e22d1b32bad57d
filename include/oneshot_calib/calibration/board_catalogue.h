#pragma once
/// The boards of a scene with their square sizes, for scenes of several square sizes
/// (docs/calibration.md, "Board catalogue"). Each entry is a grid of inner corners,
/// rows x cols as in docs/conventions.md; a detected grid matches an entry in either
/// orientation (rows and cols swapped), as a board can be turned by a quarter.
#include <string>
#include <vector>

namespace oneshot_calib::core {

struct BoardCatalogueEntry {
  int rows = 0;  ///< inner corners
  int cols = 0;
  double square_m = 0.0;  ///< square side [m]
};

/// "{rows: 7, cols: 11, square_m: 0.0995}".
std::string entryText(const BoardCatalogueEntry& entry);

/// The square a catalogue gives a detected grid.
struct BoardAssignment {
  enum class Kind {
    kEntry,    ///< the grid is an entry's (either orientation)
    kSubGrid,  ///< no entry's, but inside entries that all have one square
    kNone,     ///< inside no entry, or inside entries of different squares
  };
  Kind kind = Kind::kNone;
  double square_m = 0.0;        ///< 0 for kNone
  std::vector<int> containing;  ///< the entries (indices) the grid lies inside
};

class BoardCatalogue {
 public:
  /// An empty catalogue: one square for every board (CalibrationOptions::square_m).
  BoardCatalogue() = default;
  /// Throws InvalidInputError naming the entry (index and content) when an entry has
  /// rows or cols < 2 or a square that is not finite and positive, or when two
  /// entries have the same grid (in either orientation).
  explicit BoardCatalogue(std::vector<BoardCatalogueEntry> entries);

  bool empty() const { return entries_.empty(); }
  const std::vector<BoardCatalogueEntry>& entries() const { return entries_; }

  /// The entry of a rows x cols grid; else, when the grid fits inside entries that
  /// all have the same square (a partial view: fewer rows or cols), that square;
  /// else none. A grid that fits inside entries of different squares gets none: its
  /// square is ambiguous.
  BoardAssignment assign(int rows, int cols) const;

 private:
  std::vector<BoardCatalogueEntry> entries_;
};

/// The square most boards have, given the square of each board: the smallest of the
/// most frequent ones (KITTI's corner_dist in a scene of several squares).
double mostCommonSquare(const std::vector<double>& squares_m);

}  // namespace oneshot_calib::core
