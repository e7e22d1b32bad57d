/// evaluate_odometry on small pose files: a table for a good result, and a result with
/// a bad line or another pose count than its ground truth an error naming the file.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tool_run.h"

namespace {

using oneshot_calib::testing_support::ToolRun;

class EvaluateOdometryCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  /// A straight drive of `frames` poses, 1 m a frame along z; `scale` stretches it.
  void writeDrive(const std::string& name, int frames, double scale) const {
    std::ofstream out(path(name));
    for (int k = 0; k < frames; ++k) out << "1 0 0 0 0 1 0 0 0 0 1 " << scale * k << "\n";
  }
  ToolRun evaluate(const std::string& result) const {
    return run("evaluate_odometry", "--gt " + path("gt.txt") + " --result " + path(result));
  }
};

TEST_F(EvaluateOdometryCli, PrintsTheErrorOfAGoodResult) {
  writeDrive("gt.txt", 150, 1.0);
  writeDrive("result.txt", 150, 1.01);
  const ToolRun r = evaluate("result.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Five 100 m segments (start every 10 frames); each ends at 101 m of truth, 1.01 m off:
  // the devkit divides by the nominal length.
  EXPECT_NE(r.out.find("|        5 |    1.0100 |           0.0000 |"), std::string::npos) << r.out;
}

TEST_F(EvaluateOdometryCli, ABadLineOrAnotherPoseCountIsAnErrorNamingTheFile) {
  writeDrive("gt.txt", 150, 1.0);
  writeDrive("result.txt", 150, 1.0);
  {
    std::ofstream bad(path("bad.txt"));
    bad << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n";
  }
  ToolRun r = evaluate("bad.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path("bad.txt") + ":2: expected 12 numbers, found 11"), std::string::npos) << r.err;

  writeDrive("short.txt", 149, 1.0);
  r = evaluate("short.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path("short.txt") + ": 149"), std::string::npos) << r.err;
}

}  // namespace
