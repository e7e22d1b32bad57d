// gridSlice: which cells of the heat maps are filled (every level of the coarse-to-fine
// search, at the finest step), with which candidate, and which are left empty.
#include <gtest/gtest.h>

#include <cmath>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/grid_slice.h"

using namespace oneshot_calib::core;

namespace {

const std::array<double, 4> kCentre = {720.0, 600.0, 180.0, 0.54};
const std::array<double, 4> kSteps = {1.0, 1.0, 1.0, 0.001};

/// A result at offsets k (in steps) from the centre with r_err `r` (t_err 1 - r).
CandidateResult at(const std::array<long, 4>& k, double r) {
  std::array<double, 4> values;
  for (int d = 0; d < 4; ++d) values[d] = kCentre[d] + k[d] * kSteps[d];
  CandidateResult result;
  result.candidate = gridCandidate(values);
  result.values = {{"t_err_pct", 1.0 - r}, {"r_err_deg_per_100m", r}};
  return result;
}

/// A bowl with its minimum at fx +3, cx -5, cy +2 (r_err), baseline +2 steps (t_err).
CandidateResult bowl(const Candidate& c) {
  std::array<long, 4> k;
  for (int d = 0; d < 4; ++d) k[d] = std::lround((c.values[d].second - kCentre[d]) / kSteps[d]);
  const std::array<long, 4> minimum = {3, -5, 2, 2};
  double r = 0.1;
  for (int d = 0; d < 3; ++d) r += std::pow(k[d] - minimum[d], 2);
  CandidateResult result = at(k, r);
  result.values[0].second = 0.5 + std::pow(k[3] - minimum[3], 2);  // t_err: the baseline stage's
  return result;
}

}  // namespace

TEST(GridSlice, EveryCellOfTheExtentIsPresentAndOnlyEvaluatedOnesAreFilled) {
  GridSearchOutcome outcome;
  outcome.start = at({0, 0, 0, 0}, 0.5);
  outcome.best = at({1, -1, 0, 2}, 0.1);
  outcome.evaluated = {outcome.start, at({-4, 4, 0, 0}, 0.9), at({4, -4, 0, 0}, 0.7), outcome.best};
  const GridSlice slice = gridSlice(outcome, kSteps, 0, 1, SearchObjective::r_err);
  EXPECT_EQ(slice.min_steps, (std::array<long, 2>{-4, -4}));
  EXPECT_EQ(slice.max_steps, (std::array<long, 2>{4, 4}));
  EXPECT_EQ(slice.best_steps, (std::array<long, 2>{1, -1}));
  EXPECT_EQ(slice.centre, (std::array<double, 2>{720.0, 600.0}));
  ASSERT_EQ(slice.cells.size(), 81u);
  int filled = 0;
  for (const GridSliceCell& c : slice.cells) filled += c.evaluated;
  EXPECT_EQ(filled, 4);
  EXPECT_FALSE(slice.cell(2, 2).evaluated);
  EXPECT_TRUE(std::isnan(slice.cell(2, 2).value));
  EXPECT_DOUBLE_EQ(slice.cell(4, -4).value, 0.7);
  // The best is in the slice proper; the others hold another baseline (2 steps away).
  EXPECT_TRUE(slice.cell(1, -1).exact);
  EXPECT_FALSE(slice.cell(-4, 4).exact);
  EXPECT_EQ(slice.cell(-4, 4).other_distance, 2);
  // Row-major: the second parameter's rows, the first parameter along each row.
  EXPECT_EQ(slice.cells[1].steps, (std::array<long, 2>{-3, -4}));
  EXPECT_EQ(slice.cells[9].steps, (std::array<long, 2>{-4, -3}));
  EXPECT_THROW(slice.cell(5, 0), InvalidInputError);
}

TEST(GridSlice, ACellShowsItsCandidateNearestTheBestInTheOtherParametersThenTheLowerObjective) {
  GridSearchOutcome outcome;
  outcome.start = at({0, 0, 0, 0}, 0.5);
  outcome.best = at({0, 0, -1, 3}, 0.1);
  outcome.evaluated = {outcome.start,        at({2, 0, -1, 0}, 0.8), at({2, 0, -1, 3}, 0.6),
                       at({2, 0, 0, 3}, 0.2), at({-2, 0, 1, 3}, 0.4), at({-2, 0, -3, 3}, 0.3),
                       outcome.best};
  const GridSlice slice = gridSlice(outcome, kSteps, 0, 1, SearchObjective::r_err);
  EXPECT_DOUBLE_EQ(slice.cell(2, 0).value, 0.6);  // exactly the best's cy and baseline
  EXPECT_TRUE(slice.cell(2, 0).exact);
  EXPECT_DOUBLE_EQ(slice.cell(-2, 0).value, 0.3);  // cy +2 steps off either way: the lower
  EXPECT_EQ(slice.cell(-2, 0).other_distance, 2);
  EXPECT_DOUBLE_EQ(slice.cell(0, 0).value, 0.1);  // the best, not the start at cy 0, baseline 0
  // The same outcome over (cx, cy): the start (fx 0, baseline 3 steps off) loses its
  // cell to fx +2 at the best's baseline (2 steps off).
  const GridSlice cx_cy = gridSlice(outcome, kSteps, 1, 2, SearchObjective::t_err);
  EXPECT_DOUBLE_EQ(cx_cy.cell(0, 0).value, 1.0 - 0.2);
  EXPECT_EQ(cx_cy.cell(0, 0).other_distance, 2);
  EXPECT_DOUBLE_EQ(cx_cy.cell(0, -1).value, 1.0 - 0.1);
}

TEST(GridSlice, TheCoarseToFineSlicesShowEveryLevel) {
  GridSearchOptions options;
  options.range_px = 8;
  options.baseline_range_mm = 4;
  const GridSearchOutcome outcome = GridSearch(options).run(kCentre, [](const std::string&, const std::vector<Candidate>& cs) {
    std::vector<CandidateResult> results;
    for (const Candidate& c : cs) results.push_back(bowl(c));
    return results;
  });
  const GridSlice slice = gridSlice(outcome, gridSteps(options), 0, 1, SearchObjective::r_err);
  EXPECT_EQ(slice.best_steps, (std::array<long, 2>{3, -5}));
  EXPECT_EQ(slice.min_steps, (std::array<long, 2>{-8, -8}));
  EXPECT_EQ(slice.max_steps, (std::array<long, 2>{8, 8}));
  // The first level's 5 x 5 grid of step 4, far from the best, is filled ...
  for (const long fx : {-8L, -4L, 0L, 4L, 8L})
    for (const long cx : {-8L, -4L, 0L, 4L, 8L}) EXPECT_TRUE(slice.cell(fx, cx).evaluated) << fx << " " << cx;
  // ... and so are the finer levels around the best; the best holds the bowl's minimum.
  EXPECT_TRUE(slice.cell(3, -5).exact);
  EXPECT_DOUBLE_EQ(slice.cell(3, -5).value, 0.1);
  EXPECT_TRUE(slice.cell(2, -6).evaluated);
  // Cells no level reached stay empty.
  EXPECT_FALSE(slice.cell(-7, 7).evaluated);
  EXPECT_FALSE(slice.cell(-1, 1).evaluated);
}

TEST(GridSlice, BadParametersAndAnEmptyOutcomeAreRejected) {
  GridSearchOutcome outcome;
  EXPECT_THROW(gridSlice(outcome, kSteps, 0, 1, SearchObjective::r_err), InvalidInputError);
  outcome.start = outcome.best = at({0, 0, 0, 0}, 0.5);
  outcome.evaluated = {outcome.start};
  EXPECT_THROW(gridSlice(outcome, kSteps, 1, 1, SearchObjective::r_err), InvalidInputError);
  EXPECT_THROW(gridSlice(outcome, kSteps, 0, 4, SearchObjective::r_err), InvalidInputError);
}
