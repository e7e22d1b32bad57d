#include "oneshot_calib/detection/grid_assembler.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <utility>

namespace oneshot_calib::core {
namespace {

/// The undirected corner graph as each corner's links (right, down and their
/// reverses), each corner's in the order the corners list them.
void buildAdjacency(const std::vector<CornerCandidate>& corners, GridAssemblerBuffers* b) {
  const size_t n = corners.size();
  b->link_start.assign(n + 1, 0);
  for (const CornerCandidate& c : corners) {
    for (const int other : {c.right_neighbour, c.down_neighbour}) {
      if (other < 0) continue;
      ++b->link_start[&c - corners.data() + 1];
      ++b->link_start[other + 1];
    }
  }
  for (size_t i = 0; i < n; ++i) b->link_start[i + 1] += b->link_start[i];
  b->links.resize(static_cast<size_t>(b->link_start[n]));
  b->link_end.assign(b->link_start.begin(), b->link_start.end() - 1);
  const auto add = [b](int from, const GridLink& link) { b->links[b->link_end[from]++] = link; };
  for (size_t i = 0; i < n; ++i) {
    const int r = corners[i].right_neighbour, d = corners[i].down_neighbour;
    const int self = static_cast<int>(i);
    if (r >= 0) {
      add(self, {r, 0, 1});
      add(r, {self, 0, -1});
    }
    if (d >= 0) {
      add(self, {d, 1, 0});
      add(d, {self, -1, 0});
    }
  }
}

/// Largest all-occupied rectangle of a rows x cols occupancy matrix (histogram method).
/// Returns (top, left, rows, cols).
std::array<int, 4> largestFullRectangle(const std::vector<int>& cells, int rows, int cols, std::vector<int>* height) {
  height->assign(static_cast<size_t>(cols), 0);
  std::array<int, 4> best{0, 0, 0, 0};
  long best_area = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) (*height)[c] = cells[r * cols + c] >= 0 ? (*height)[c] + 1 : 0;
    for (int c = 0; c < cols; ++c) {
      int h = INT_MAX;
      for (int c2 = c; c2 < cols && (*height)[c2] > 0; ++c2) {
        h = std::min(h, (*height)[c2]);
        const long area = static_cast<long>(h) * (c2 - c + 1);
        if (area > best_area) {
          best_area = area;
          best = {r - h + 1, c, h, c2 - c + 1};
        }
      }
    }
  }
  return best;
}

/// Sub-grid of rows [r0, r1) and columns [c0, c1).
CornerGrid subGrid(const CornerGrid& g, int r0, int r1, int c0, int c1) {
  CornerGrid sub;
  sub.rows = r1 - r0;
  sub.cols = c1 - c0;
  sub.corners.reserve(static_cast<size_t>(sub.rows * sub.cols));
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) sub.corners.push_back(g.corners[r * g.cols + c]);
  return sub;
}

/// Median over the grid's rows (columns) of the distance between columns (rows)
/// k and k + 1 [px].
double medianGap(const CornerGrid& g, const std::vector<CornerCandidate>& corners, bool along_rows, int k,
                 std::vector<double>* d) {
  d->clear();
  const int lines = along_rows ? g.rows : g.cols;
  for (int l = 0; l < lines; ++l) {
    const int a = along_rows ? g.corners[l * g.cols + k] : g.corners[k * g.cols + l];
    const int b = along_rows ? g.corners[l * g.cols + k + 1] : g.corners[(k + 1) * g.cols + l];
    const cv::Point2d diff = corners[a].position_px - corners[b].position_px;
    d->push_back(std::hypot(diff.x, diff.y));
  }
  std::nth_element(d->begin(), d->begin() + d->size() / 2, d->end());
  return (*d)[d->size() / 2];
}

/// Neighbouring squares of one board differ little in size, even in perspective: a
/// gap between two columns (rows) far wider than the gaps beside it is a seam between
/// two boards whose edges happened to link (boards edge to edge). The grid is split
/// there, recursively; parts of at least min_rows x min_cols are kept.
void splitAtUnevenSpacing(CornerGrid&& g, const std::vector<CornerCandidate>& corners, int min_rows, int min_cols,
                          GridAssemblerBuffers* b, std::vector<CornerGrid>* out) {
  constexpr double kMaxGapRatio = 1.6;
  for (const bool along_rows : {true, false}) {
    const int n = (along_rows ? g.cols : g.rows) - 1;  // number of gaps
    if (n < 2) continue;
    b->gaps.resize(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) b->gaps[k] = medianGap(g, corners, along_rows, k, &b->distances);
    int worst = -1;
    double worst_ratio = kMaxGapRatio;
    for (int k = 0; k < n; ++k) {
      double neighbours = 0.0;
      if (k > 0) neighbours = std::max(neighbours, b->gaps[k - 1]);
      if (k + 1 < n) neighbours = std::max(neighbours, b->gaps[k + 1]);
      if (b->gaps[k] > worst_ratio * neighbours) {
        worst_ratio = b->gaps[k] / neighbours;
        worst = k;
      }
    }
    if (worst < 0) continue;
    CornerGrid first = along_rows ? subGrid(g, 0, g.rows, 0, worst + 1) : subGrid(g, 0, worst + 1, 0, g.cols);
    CornerGrid second =
        along_rows ? subGrid(g, 0, g.rows, worst + 1, g.cols) : subGrid(g, worst + 1, g.rows, 0, g.cols);
    for (CornerGrid* part : {&first, &second})
      if (part->rows >= min_rows && part->cols >= min_cols)
        splitAtUnevenSpacing(std::move(*part), corners, min_rows, min_cols, b, out);
    return;
  }
  out->push_back(std::move(g));
}

/// Walks the component of `seed`, giving each corner a cell relative to the seed's
/// (0, 0); false if two links disagree on a corner's cell.
bool placeComponent(int seed, GridAssemblerBuffers* b) {
  bool consistent = true;
  b->component.clear();
  b->component.push_back(seed);
  b->visited[seed] = b->placed[seed] = 1;
  b->row[seed] = b->col[seed] = 0;
  for (size_t next = 0; next < b->component.size(); ++next) {
    const int i = b->component[next];
    for (int k = b->link_start[i]; k < b->link_start[i + 1]; ++k) {
      const GridLink& l = b->links[k];
      const int row = b->row[i] + l.drow, col = b->col[i] + l.dcol;
      if (b->placed[l.to]) {
        consistent = consistent && b->row[l.to] == row && b->col[l.to] == col;
        continue;
      }
      b->placed[l.to] = b->visited[l.to] = 1;
      b->row[l.to] = row;
      b->col[l.to] = col;
      b->component.push_back(l.to);
    }
  }
  return consistent;
}

}  // namespace

std::vector<CornerGrid> assembleGrids(const std::vector<CornerCandidate>& corners, int min_rows, int min_cols) {
  GridAssemblerBuffers buffers;
  std::vector<CornerGrid> grids;
  assembleGrids(corners, min_rows, min_cols, &buffers, &grids);
  return grids;
}

void assembleGrids(const std::vector<CornerCandidate>& corners, int min_rows, int min_cols,
                   GridAssemblerBuffers* b, std::vector<CornerGrid>* grids) {
  grids->clear();
  buildAdjacency(corners, b);
  const size_t n = corners.size();
  b->visited.assign(n, 0);
  b->placed.assign(n, 0);
  b->row.resize(n);
  b->col.resize(n);
  for (size_t s = 0; s < n; ++s) {
    const int seed = static_cast<int>(s);
    if (b->visited[s] || b->link_start[s] == b->link_start[s + 1]) continue;
    const bool links_agree = placeComponent(seed, b);
    int r0 = INT_MAX, c0 = INT_MAX, r1 = INT_MIN, c1 = INT_MIN;
    for (const int i : b->component) {
      b->placed[i] = 0;  // for the next component
      r0 = std::min(r0, b->row[i]);
      r1 = std::max(r1, b->row[i]);
      c0 = std::min(c0, b->col[i]);
      c1 = std::max(c1, b->col[i]);
    }
    if (!links_agree || r1 - r0 + 1 < min_rows || c1 - c0 + 1 < min_cols) continue;
    // One corner per cell, the parity alternating from the seed's.
    const int rows = r1 - r0 + 1, cols = c1 - c0 + 1;
    b->cells.assign(static_cast<size_t>(rows) * static_cast<size_t>(cols), -1);
    const bool parity0 = corners[s].positive;
    bool consistent = true;
    for (const int i : b->component) {
      int& cell = b->cells[static_cast<size_t>(b->row[i] - r0) * cols + (b->col[i] - c0)];
      const bool expected = parity0 != (((b->row[i] + b->col[i]) & 1) != 0);
      consistent = consistent && cell < 0 && corners[i].positive == expected;
      cell = i;
    }
    if (!consistent) continue;
    const auto [top, left, grid_rows, grid_cols] = largestFullRectangle(b->cells, rows, cols, &b->height);
    if (grid_rows < min_rows || grid_cols < min_cols) continue;
    CornerGrid grid;
    grid.rows = grid_rows;
    grid.cols = grid_cols;
    grid.corners.reserve(static_cast<size_t>(grid_rows * grid_cols));
    for (int r = top; r < top + grid_rows; ++r)
      for (int c = left; c < left + grid_cols; ++c) grid.corners.push_back(b->cells[static_cast<size_t>(r) * cols + c]);
    splitAtUnevenSpacing(std::move(grid), corners, min_rows, min_cols, b, grids);
  }
}

}  // namespace oneshot_calib::core
