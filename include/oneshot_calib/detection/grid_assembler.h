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

/// One directed link of the corner graph and the grid step it stands for.
struct GridLink {
  int to;
  int drow, dcol;
};

/// What assembleGrids works in, kept between calls by a detector (board_detector.cpp):
/// a call on no more corners than before, whose components are no larger than
/// before, allocates only its output grids.
struct GridAssemblerBuffers {
  std::vector<int> link_start;  ///< corner i's links: links[link_start[i], link_start[i + 1])
  std::vector<GridLink> links;
  std::vector<int> link_end;    ///< filling position per corner while the links are built
  std::vector<char> visited;    ///< the corner was reached from some seed
  std::vector<char> placed;     ///< the corner has a cell in the current component
  std::vector<int> row, col;    ///< the corner's cell in the current component
  std::vector<int> component;   ///< the current component's corners, in the walk's order
  std::vector<int> cells;       ///< the component's cells, row-major: corner or -1
  std::vector<int> height;      ///< per column, for the largest full rectangle
  std::vector<double> gaps, distances;  ///< per gap; per line of one gap
};

/// Walks each connected component of the corner graph, giving every corner an
/// integer (row, col) from its right/down links. A component whose links
/// contradict each other (two corners on one cell, a corner on two cells, a parity
/// that does not alternate) is rejected; an incomplete one is reduced to its largest
/// full rectangle. A grid with one column (row) gap far wider than the gaps beside
/// it is split there (two boards edge to edge whose edges linked). Grids smaller
/// than min_rows x min_cols are dropped.
std::vector<CornerGrid> assembleGrids(const std::vector<CornerCandidate>& corners, int min_rows, int min_cols);
/// The same into *grids (replacing its contents), in the given buffers.
void assembleGrids(const std::vector<CornerCandidate>& corners, int min_rows, int min_cols,
                   GridAssemblerBuffers* buffers, std::vector<CornerGrid>* grids);

}  // namespace oneshot_calib::core
