// GridSearch on an analytic objective: each strategy finds the grid minimum, coarser
// levels' results are reused, an interrupted search resumes from the cache without
// recomputing, a batch without a valid candidate is an error that keeps what was done.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/grid_search.h"
#include "oneshot_calib/refinement/local_executor.h"
#include "support/temp_dir.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

const std::array<double, 4> kCentre = {720.0, 600.0, 180.0, 0.54};
/// The objective's minimum: fx +3, cx -5, cy +2 px, baseline +2 mm from the centre.
const std::array<double, 4> kMinimum = {723.0, 595.0, 182.0, 0.542};

/// A separable bowl: r_err by fx, cx, cy; t_err by the baseline (as the stages use them).
CandidateResult bowl(const Candidate& candidate) {
  CandidateResult result;
  result.candidate = candidate;
  double r = 0.1;
  for (int d = 0; d < 3; ++d) r += std::pow(candidate.values[d].second - kMinimum[d], 2) * (1.0 + d);
  const double t = 0.5 + std::pow((candidate.values[3].second - kMinimum[3]) * 1e3, 2);
  result.values = {{"t_err_pct", t}, {"r_err_deg_per_100m", r}};
  return result;
}

/// A runner that evaluates directly and counts the evaluations of each candidate.
struct CountingRunner {
  std::map<std::string, int> evaluations;
  std::vector<CandidateResult> operator()(const std::string&, const std::vector<Candidate>& candidates) {
    std::vector<CandidateResult> results;
    for (const Candidate& c : candidates) {
      ++evaluations[c.text()];
      results.push_back(bowl(c));
    }
    return results;
  }
};

void expectAtMinimum(const GridSearchOutcome& outcome) {
  for (int d = 0; d < 4; ++d) EXPECT_NEAR(outcome.best.candidate.values[d].second, kMinimum[d], 1e-9) << d;
  for (int d = 0; d < 4; ++d) EXPECT_DOUBLE_EQ(outcome.start.candidate.values[d].second, kCentre[d]) << d;
}

GridSearchOptions options(SearchStrategy strategy) {
  GridSearchOptions o;
  o.search = strategy;
  o.range_px = 6;
  o.baseline_range_mm = 4;
  return o;
}

}  // namespace

TEST(GridSearch, FullSearchEvaluatesTheWholeProductGridAndFindsItsMinimum) {
  CountingRunner runner;
  const GridSearchOutcome outcome = GridSearch(options(SearchStrategy::full)).run(kCentre, std::ref(runner));
  expectAtMinimum(outcome);
  // 13^3 intrinsics, then 9 baselines of which one is stage 1's best; the second pass
  // polishes the intrinsics at the new baseline (26 new, the best's is known) and the
  // baseline (known), changes nothing and ends the search.
  EXPECT_EQ(outcome.evaluated.size(), 13u * 13u * 13u + 8u + 26u);
  EXPECT_EQ(outcome.batches,
            (std::vector<std::string>{"intrinsics_full", "baseline_full", "intrinsics_pass2", "baseline_pass2"}));
  GridSearchOptions single = options(SearchStrategy::full);
  single.stage_passes = 1;
  EXPECT_EQ(GridSearch(single).run(kCentre, std::ref(runner)).batches.size(), 2u);
}

TEST(GridSearch, CoarseToFineFindsTheMinimumAndReusesCoarserResults) {
  CountingRunner runner;
  const GridSearchOutcome outcome = GridSearch(options(SearchStrategy::coarse_to_fine)).run(kCentre, std::ref(runner));
  expectAtMinimum(outcome);
  EXPECT_EQ(outcome.batches.size(), 8u);  // 3 levels of each stage, one polishing pass
  EXPECT_LT(outcome.evaluated.size(), 13u * 13u);
  // Each level contains the best of the level before: the same candidate, bit for bit.
  int asked_twice = 0;
  for (const auto& [text, count] : runner.evaluations) asked_twice += count > 1;
  EXPECT_GT(asked_twice, 0);
  EXPECT_EQ(runner.evaluations.size(), outcome.evaluated.size());
}

TEST(GridSearch, CoordinateSearchFindsTheMinimumOfASeparableObjective) {
  CountingRunner runner;
  const GridSearchOutcome outcome = GridSearch(options(SearchStrategy::coordinate)).run(kCentre, std::ref(runner));
  expectAtMinimum(outcome);
  EXPECT_EQ(outcome.batches.front(), "intrinsics_round1_fx0");
}

TEST(GridSearch, BaselineFirstRunsTheBaselineStageFirst) {
  GridSearchOptions o = options(SearchStrategy::coarse_to_fine);
  o.baseline_first = true;
  CountingRunner runner;
  const GridSearchOutcome outcome = GridSearch(o).run(kCentre, std::ref(runner));
  expectAtMinimum(outcome);
  EXPECT_EQ(outcome.batches.front().rfind("baseline_", 0), 0u);
}

TEST(GridSearch, CandidatesWithinTheTieToleranceOfTheLeastAreChosenByTheOtherObjective) {
  // r_err least at fx +2 (0.1000) but barely (fx +1: 0.1005, +0.5 %), t_err lower at fx +1.
  const StageRunner runner = [](const std::string&, const std::vector<Candidate>& candidates) {
    std::vector<CandidateResult> results;
    for (const Candidate& c : candidates) {
      const double dfx = c.values[0].second - kCentre[0];
      CandidateResult r;
      r.candidate = c;
      const double r_err = dfx == 2.0 ? 0.1 : dfx == 1.0 ? 0.1005 : 0.2 + 0.01 * std::fabs(dfx);
      r.values = {{"t_err_pct", dfx == 1.0 ? 0.3 : 0.5}, {"r_err_deg_per_100m", r_err}};
      results.push_back(r);
    }
    return results;
  };
  GridSearchOptions o = options(SearchStrategy::full);
  o.range_px = 3;
  o.baseline_range_mm = 0;
  o.tie_tolerance = 0.0;
  EXPECT_DOUBLE_EQ(GridSearch(o).run(kCentre, runner).best.candidate.values[0].second, kCentre[0] + 2.0);
  o.tie_tolerance = 0.004;  // 0.1005 is not within 0.4 % of 0.1
  EXPECT_DOUBLE_EQ(GridSearch(o).run(kCentre, runner).best.candidate.values[0].second, kCentre[0] + 2.0);
  o.tie_tolerance = 0.01;
  EXPECT_DOUBLE_EQ(GridSearch(o).run(kCentre, runner).best.candidate.values[0].second, kCentre[0] + 1.0);
}

TEST(GridSearch, BadOptionsAreRejected) {
  GridSearchOptions o;
  o.step_px = 0.0;
  EXPECT_THROW(GridSearch{o}, InvalidInputError);
  o = GridSearchOptions();
  o.baseline_range_mm = -1.0;
  EXPECT_THROW(GridSearch{o}, InvalidInputError);
  o = GridSearchOptions();
  o.stage_passes = 0;
  EXPECT_THROW(GridSearch{o}, InvalidInputError);
  o = GridSearchOptions();
  o.tie_tolerance = -0.01;
  EXPECT_THROW(GridSearch{o}, InvalidInputError);
}

TEST(GridSearch, ABatchWithoutAValidCandidateIsAnErrorNamingIt) {
  const StageRunner failing = [](const std::string&, const std::vector<Candidate>& candidates) {
    std::vector<CandidateResult> results;
    for (const Candidate& c : candidates) {
      CandidateResult r;
      r.candidate = c;
      r.error = "degenerate calibration at " + c.text();
      results.push_back(r);
    }
    return results;
  };
  try {
    GridSearch(options(SearchStrategy::full)).run(kCentre, failing);
    FAIL() << "no error";
  } catch (const ExecutionError& e) {
    EXPECT_NE(std::string(e.what()).find("intrinsics_full"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("degenerate calibration"), std::string::npos) << e.what();
  }
}

class GridSearchCache : public test::TempDirTest {};

TEST_F(GridSearchCache, AnInterruptedSearchResumesWithoutRecomputingAnyCandidate) {
  const CandidateCache cache(dir_.string(), "inputs1");
  const auto runner = [&](LocalExecutor& executor) {
    return [&](const std::string& name, const std::vector<Candidate>& candidates) {
      CandidateStage stage;
      stage.name = name;
      stage.worker = "test";
      stage.candidates = candidates;
      return executor.run(stage, cache, nullptr);
    };
  };
  // First run: interrupted (not a core error: the run stops) after 40 evaluations.
  std::atomic<int> calls{0};
  LocalExecutor interrupted(
      [&](const Candidate& c) {
        if (++calls > 40) throw std::runtime_error("interrupted");
        return bowl(c);
      },
      2);
  EXPECT_THROW(GridSearch(options(SearchStrategy::coarse_to_fine)).run(kCentre, runner(interrupted)),
               std::runtime_error);
  const int stored = cache.evaluationCount();
  EXPECT_GE(stored, 39);
  EXPECT_LE(stored, 40);
  // Second run: every stored candidate comes from the cache.
  std::atomic<int> resumed_calls{0};
  LocalExecutor resumed(
      [&](const Candidate& c) {
        ++resumed_calls;
        return bowl(c);
      },
      2);
  const GridSearchOutcome outcome = GridSearch(options(SearchStrategy::coarse_to_fine)).run(kCentre, runner(resumed));
  expectAtMinimum(outcome);
  EXPECT_EQ(stored + resumed_calls.load(), static_cast<int>(outcome.evaluated.size()));
  EXPECT_EQ(cache.evaluationCount(), static_cast<int>(outcome.evaluated.size()));
  // A third run computes nothing.
  resumed_calls = 0;
  GridSearch(options(SearchStrategy::coarse_to_fine)).run(kCentre, runner(resumed));
  EXPECT_EQ(resumed_calls.load(), 0);
}
