#include "oneshot_calib/detection/grid_assembler.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <queue>
#include <utility>

namespace oneshot_calib::core {
namespace {

/// Undirected adjacency with the grid step each link stands for.
struct Link {
  int to;
  int drow, dcol;
};

std::vector<std::vector<Link>> buildAdjacency(const std::vector<CornerCandidate>& corners) {
  std::vector<std::vector<Link>> adj(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) {
    const int r = corners[i].right_neighbour, d = corners[i].down_neighbour;
    const int self = static_cast<int>(i);
    if (r >= 0) {
      adj[i].push_back({r, 0, 1});
      adj[r].push_back({self, 0, -1});
    }
    if (d >= 0) {
      adj[i].push_back({d, 1, 0});
      adj[d].push_back({self, -1, 0});
    }
  }
  return adj;
}

/// Largest all-occupied rectangle of an occupancy matrix (histogram method).
/// Returns (top, left, rows, cols).
std::array<int, 4> largestFullRectangle(const std::vector<std::vector<int>>& cells) {
  const int rows = static_cast<int>(cells.size()), cols = static_cast<int>(cells[0].size());
  std::vector<int> height(cols, 0);
  std::array<int, 4> best{0, 0, 0, 0};
  long best_area = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) height[c] = cells[r][c] >= 0 ? height[c] + 1 : 0;
    for (int c = 0; c < cols; ++c) {
      int h = INT_MAX;
      for (int c2 = c; c2 < cols && height[c2] > 0; ++c2) {
        h = std::min(h, height[c2]);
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
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) sub.corners.push_back(g.corners[r * g.cols + c]);
  return sub;
}

/// Median over the grid's rows (columns) of the distance between columns (rows)
/// k and k + 1 [px].
double medianGap(const CornerGrid& g, const std::vector<CornerCandidate>& corners, bool along_rows, int k) {
  std::vector<double> d;
  const int lines = along_rows ? g.rows : g.cols;
  for (int l = 0; l < lines; ++l) {
    const int a = along_rows ? g.corners[l * g.cols + k] : g.corners[k * g.cols + l];
    const int b = along_rows ? g.corners[l * g.cols + k + 1] : g.corners[(k + 1) * g.cols + l];
    const cv::Point2d diff = corners[a].position_px - corners[b].position_px;
    d.push_back(std::hypot(diff.x, diff.y));
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

/// Neighbouring squares of one board differ little in size, even in perspective: a
/// gap between two columns (rows) far wider than the gaps beside it is a seam between
/// two boards whose edges happened to link (boards edge to edge). The grid is split
/// there, recursively; parts of at least min_rows x min_cols are kept.
void splitAtUnevenSpacing(const CornerGrid& g, const std::vector<CornerCandidate>& corners, int min_rows,
                          int min_cols, std::vector<CornerGrid>* out) {
  constexpr double kMaxGapRatio = 1.6;
  for (const bool along_rows : {true, false}) {
    const int n = (along_rows ? g.cols : g.rows) - 1;  // number of gaps
    if (n < 2) continue;
    std::vector<double> gaps(n);
    for (int k = 0; k < n; ++k) gaps[k] = medianGap(g, corners, along_rows, k);
    int worst = -1;
    double worst_ratio = kMaxGapRatio;
    for (int k = 0; k < n; ++k) {
      double neighbours = 0.0;
      if (k > 0) neighbours = std::max(neighbours, gaps[k - 1]);
      if (k + 1 < n) neighbours = std::max(neighbours, gaps[k + 1]);
      if (gaps[k] > worst_ratio * neighbours) {
        worst_ratio = gaps[k] / neighbours;
        worst = k;
      }
    }
    if (worst < 0) continue;
    const CornerGrid first = along_rows ? subGrid(g, 0, g.rows, 0, worst + 1) : subGrid(g, 0, worst + 1, 0, g.cols);
    const CornerGrid second =
        along_rows ? subGrid(g, 0, g.rows, worst + 1, g.cols) : subGrid(g, worst + 1, g.rows, 0, g.cols);
    for (const CornerGrid* part : {&first, &second})
      if (part->rows >= min_rows && part->cols >= min_cols) splitAtUnevenSpacing(*part, corners, min_rows, min_cols, out);
    return;
  }
  out->push_back(g);
}

}  // namespace

std::vector<CornerGrid> assembleGrids(const std::vector<CornerCandidate>& corners, int min_rows, int min_cols) {
  const std::vector<std::vector<Link>> adj = buildAdjacency(corners);
  std::vector<bool> visited(corners.size(), false);
  std::vector<CornerGrid> grids;
  for (size_t seed = 0; seed < corners.size(); ++seed) {
    if (visited[seed] || adj[seed].empty()) continue;
    std::map<int, std::pair<int, int>> cell_of;  // corner -> (row, col)
    std::map<std::pair<int, int>, int> corner_at;
    bool consistent = true;
    std::queue<int> queue;
    queue.push(static_cast<int>(seed));
    visited[seed] = true;
    cell_of[static_cast<int>(seed)] = {0, 0};
    corner_at[{0, 0}] = static_cast<int>(seed);
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      const auto [row, col] = cell_of[i];
      for (const Link& l : adj[i]) {
        const std::pair<int, int> cell{row + l.drow, col + l.dcol};
        const auto known = cell_of.find(l.to);
        if (known != cell_of.end()) {
          consistent = consistent && known->second == cell;
          continue;
        }
        const auto occupied = corner_at.find(cell);
        if (occupied != corner_at.end() && occupied->second != l.to) consistent = false;
        cell_of[l.to] = cell;
        corner_at[cell] = l.to;
        if (!visited[l.to]) {
          visited[l.to] = true;
          queue.push(l.to);
        }
      }
    }
    if (!consistent) continue;
    int r0 = INT_MAX, c0 = INT_MAX, r1 = INT_MIN, c1 = INT_MIN;
    for (const auto& [corner, cell] : cell_of) {
      r0 = std::min(r0, cell.first);
      r1 = std::max(r1, cell.first);
      c0 = std::min(c0, cell.second);
      c1 = std::max(c1, cell.second);
    }
    if (r1 - r0 + 1 < min_rows || c1 - c0 + 1 < min_cols) continue;
    std::vector<std::vector<int>> cells(r1 - r0 + 1, std::vector<int>(c1 - c0 + 1, -1));
    const bool parity0 = corners[seed].positive;
    for (const auto& [corner, cell] : cell_of) {
      const bool expected = parity0 != (((cell.first + cell.second) & 1) != 0);
      consistent = consistent && corners[corner].positive == expected;
      cells[cell.first - r0][cell.second - c0] = corner;
    }
    if (!consistent) continue;
    const auto [top, left, rows, cols] = largestFullRectangle(cells);
    if (rows < min_rows || cols < min_cols) continue;
    CornerGrid grid;
    grid.rows = rows;
    grid.cols = cols;
    for (int r = top; r < top + rows; ++r)
      for (int c = left; c < left + cols; ++c) grid.corners.push_back(cells[r][c]);
    splitAtUnevenSpacing(grid, corners, min_rows, min_cols, &grids);
  }
  return grids;
}

}  // namespace oneshot_calib::core
