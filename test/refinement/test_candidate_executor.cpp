// Candidates, the cache, stages, the local executor and process execution.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/candidate_cache.h"
#include "oneshot_calib/refinement/local_executor.h"
#include "oneshot_calib/refinement/process_runner.h"
#include "support/temp_dir.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

class CandidateExecutorTest : public test::TempDirTest {};

CandidateStage stageOf(int count) {
  CandidateStage stage;
  stage.name = "test";
  stage.worker = "counting";
  stage.inputs_hash = "0123456789abcdef";
  for (int i = 0; i < count; ++i) stage.candidates.push_back({{{"fx0", 980.0 + 0.1 * i}, {"baseline_m", 0.54}}});
  return stage;
}

/// An evaluator that counts its calls; fails (CalibrationError) for fx0 = 980.3.
CandidateEvaluator countingEvaluator(std::atomic<int>* calls) {
  return [calls](const Candidate& c) {
    ++*calls;
    if (std::abs(c.values[0].second - 980.3) < 1e-9) throw CalibrationError("degenerate here");
    CandidateResult r;
    r.values = {{"square", c.values[0].second * c.values[0].second}, {"third", 1.0 / 3.0}};
    return r;
  };
}

}  // namespace

TEST(Candidate, TextRoundTripsExactly) {
  const Candidate c{{{"fx0", 983.1234567890123}, {"baseline_m", 0.1 + 0.2}}};
  EXPECT_EQ(parseCandidate(c.text()).text(), c.text());
  EXPECT_EQ(parseCandidate(c.text()).values[1].second, 0.1 + 0.2);
  EXPECT_THROW(parseCandidate(""), InvalidInputError);
  EXPECT_THROW(parseCandidate("fx0"), InvalidInputError);
  EXPECT_THROW(parseCandidate("fx0=abc"), InvalidInputError);
  CandidateResult r;
  r.candidate = c;
  r.values = {{"rms_total_px", 1.0 / 7.0}};
  r.error = "two\nlines";
  std::string hash;
  const CandidateResult back = parseResultText(resultText(r, "abc"), &hash);
  EXPECT_EQ(hash, "abc");
  EXPECT_EQ(back.value("rms_total_px"), 1.0 / 7.0);
  EXPECT_EQ(back.error, "two lines");
  EXPECT_THROW(back.value("nothing"), InvalidInputError);
}

TEST_F(CandidateExecutorTest, CacheStoresFindsAndSeparatesInputs) {
  const CandidateCache cache(dir_.string(), "aaaa");
  const CandidateCache other(dir_.string(), "bbbb");
  const Candidate c{{{"cx0", 690.5}}};
  EXPECT_FALSE(cache.find(c));
  CandidateResult r;
  r.candidate = c;
  r.values = {{"v", 2.5}};
  cache.store(r);
  ASSERT_TRUE(cache.find(c));
  EXPECT_EQ(cache.find(c)->value("v"), 2.5);
  EXPECT_FALSE(other.find(c));
  EXPECT_EQ(cache.evaluationCount(), 1);
  EXPECT_EQ(other.evaluationCount(), 0);
  EXPECT_EQ(contentHash("abc"), contentHash("abc"));
  EXPECT_NE(contentHash("abc"), contentHash("abd"));
}

TEST_F(CandidateExecutorTest, StagesSplitIntoTasksAndRoundTrip) {
  CandidateStage stage = stageOf(7);
  stage.candidates_per_task = 3;
  EXPECT_EQ(stage.taskCount(), 3);
  EXPECT_EQ(stage.taskCandidates(2).size(), 1u);
  EXPECT_EQ(stage.taskOf(6), 2);
  EXPECT_THROW(stage.taskCandidates(3), InvalidInputError);
  const std::string path = (dir_ / "s.stage").string();
  writeCandidateStage(path, stage);
  const CandidateStage back = readCandidateStage(path);
  EXPECT_EQ(back.name, stage.name);
  EXPECT_EQ(back.candidates_per_task, 3);
  ASSERT_EQ(back.candidates.size(), 7u);
  EXPECT_EQ(back.candidates[4].text(), stage.candidates[4].text());
  EXPECT_THROW(readCandidateStage((dir_ / "missing").string()), IoError);
}

TEST_F(CandidateExecutorTest, LocalExecutorEvaluatesEachCandidateOnceAndResumes) {
  const CandidateStage stage = stageOf(12);
  const CandidateCache cache(dir_.string(), stage.inputs_hash);
  std::atomic<int> calls{0};
  // A first run over part of the stage, as if interrupted.
  CandidateStage part = stage;
  part.candidates.resize(5);
  LocalExecutor(countingEvaluator(&calls), 2).run(part, cache, nullptr);
  EXPECT_EQ(calls, 5);
  std::vector<ExecutorProgress> reports;
  const std::vector<CandidateResult> results =
      LocalExecutor(countingEvaluator(&calls), 3).run(stage, cache, [&](const ExecutorProgress& p) {
        reports.push_back(p);
      });
  EXPECT_EQ(calls, 12);
  EXPECT_EQ(cache.evaluationCount(), 12);
  ASSERT_EQ(results.size(), 12u);
  for (size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].candidate.text(), stage.candidates[i].text());
    if (i == 3) {
      EXPECT_EQ(results[i].error, "degenerate here");
    } else {
      EXPECT_DOUBLE_EQ(results[i].value("square"), std::pow(980.0 + 0.1 * i, 2));
    }
  }
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front().cached, 5);
  EXPECT_EQ(reports.back().done, 12);
  EXPECT_EQ(reports.back().total, 12);
  // Everything cached: nothing is evaluated again.
  LocalExecutor(countingEvaluator(&calls), 2).run(stage, cache, nullptr);
  EXPECT_EQ(calls, 12);
}

TEST_F(CandidateExecutorTest, AnUnreadableInputStopsTheRun) {
  const CandidateStage stage = stageOf(4);
  const CandidateCache cache(dir_.string(), stage.inputs_hash);
  const CandidateEvaluator broken = [](const Candidate&) -> CandidateResult { throw IoError("inputs: gone"); };
  EXPECT_THROW(LocalExecutor(broken, 2).run(stage, cache, nullptr), IoError);
  EXPECT_EQ(cache.evaluationCount(), 0);
  EXPECT_THROW(LocalExecutor(broken, 0), InvalidInputError);
}

TEST(ProcessRunner, RunsWithoutAShellAndCollectsOutput) {
  const ProcessOutput echo = runProcess({"echo", "a b", "$HOME"});
  EXPECT_EQ(echo.exit_code, 0);
  EXPECT_EQ(echo.out, "a b $HOME\n");
  const ProcessOutput failing = runProcess({"sh", "-c", "echo oops >&2; exit 4"});
  EXPECT_EQ(failing.exit_code, 4);
  EXPECT_EQ(failing.err, "oops\n");
  EXPECT_THROW(runProcess({"oneshot_calib_no_such_program"}), ExecutionError);
  EXPECT_THROW(runProcess({}), InvalidInputError);
  EXPECT_EQ(commandText({"sbatch", "--wrap", "a b"}), "sbatch --wrap 'a b'");
}
