#pragma once
/// The data of a heat map of the grid search's objective over two of its parameters
/// (refine_calibration's heatmap_fx_cx.png and heatmap_cx_cy.png): every cell of the
/// finest grid within the extent of the evaluated candidates, filled with the evaluated
/// candidate of that cell nearest the best in the other two parameters (every level of
/// the coarse-to-fine search shows; a coarse level's candidates hold the other values at
/// an earlier best), empty where no candidate was evaluated (docs/refinement.md).
#include <array>
#include <vector>

#include "oneshot_calib/refinement/grid_search.h"

namespace oneshot_calib::core {

struct GridSliceCell {
  std::array<long, 2> steps = {0, 0};  ///< offsets of the two parameters from the centre [finest steps]
  bool evaluated = false;              ///< some candidate of this cell was evaluated
  double value = 0.0;                  ///< its objective; NaN when not evaluated or when it failed
  /// The other two parameters of that candidate are exactly the best's (the slice
  /// proper); false: the nearest evaluated, `other_distance` steps away (L1).
  bool exact = false;
  long other_distance = 0;
};

struct GridSlice {
  std::array<int, 2> parameters = {0, 1};  ///< indices into gridParameterNames()
  std::array<double, 2> centre = {0, 0};   ///< the parameters' values at the centre (the start)
  std::array<double, 2> steps = {0, 0};    ///< finest steps (gridSteps)
  std::array<long, 2> min_steps = {0, 0}, max_steps = {0, 0};  ///< extent of the evaluated candidates
  std::array<long, 2> best_steps = {0, 0};                     ///< the best candidate's cell
  /// Every cell of the extent, row-major: the second parameter from min to max, the
  /// first from min to max within each row.
  std::vector<GridSliceCell> cells;

  const GridSliceCell& cell(long first_steps, long second_steps) const;
};

/// The slice of `outcome` over parameters x and y (indices into gridParameterNames(),
/// distinct) through outcome.best, on the grid of `steps` (gridSteps) centred on
/// outcome.start. Among a cell's candidates the nearest to the best in the other two
/// parameters wins, ties to the lower objective. Throws InvalidInputError for bad
/// indices or an outcome without evaluated candidates.
GridSlice gridSlice(const GridSearchOutcome& outcome, const std::array<double, 4>& steps, int x, int y,
                    SearchObjective objective);

}  // namespace oneshot_calib::core
