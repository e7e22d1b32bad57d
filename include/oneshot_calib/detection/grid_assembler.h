#pragma once
/// Stage 5 of the detector: boards rebuilt from the corner graph.
#include <vector>

#include "oneshot_calib/detection/corner_graph.h"

namespace oneshot_calib::core {

/// A full rectangle of linked corners; row-major corner indices, row 0 at the top.
struct CornerGrid {
  int rows = 0;
  int cols = 0;
  std::vector<int> corners;
};

/// Walks each connected component of the corner graph, giving every corner an
/// integer (row, col) from its right/down links. A component whose links
/// contradict each other (two corners on one cell, a corner on two cells, a parity
/// that does not alternate) is rejected; an incomplete one is reduced to its largest
/// full rectangle. A grid with one column (row) gap far wider than the gaps beside
/// it is split there (two boards edge to edge whose edges linked). Grids smaller
/// than min_rows x min_cols are dropped.
std::vector<CornerGrid> assembleGrids(const std::vector<CornerCandidate>& corners, int min_rows, int min_cols);

}  // namespace oneshot_calib::core
