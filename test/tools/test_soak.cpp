/// The soak's 60-second version: scripts/soak.sh 60 (both detectors, the calibrator and
/// the rectifier as nodes on a looped 10 Hz rendered bag, with its own master) and what
/// can be asserted on a loaded machine from its soak.csv: every node alive at the end,
/// resident memory after the warm-up growing by less than 10 MB, an output for most
/// frames, and solves answered. The figures themselves (CPU, latency, page faults) are
/// the benchmark's (docs/benchmarks.md, "Soak").
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tool_run.h"

namespace {

constexpr int kSoakS = 60;
constexpr double kMaxRssGrowthMb = 10.0;
/// "Most frames": a node answers at least this share of the frames that came in.
constexpr double kMinAnsweredShare = 2.0 / 3.0;
/// Frames counted (45 s after the 15 s warm-up at 10 Hz: 440) must reach this share:
/// the player keeps up with its 10 Hz even on a loaded machine.
constexpr double kMinInputShare = 0.5;
constexpr int kCountedS = kSoakS - kSoakS / 4 - 1;  ///< the monitor's counted window [s]

/// soak.csv as node -> column -> value.
std::map<std::string, std::map<std::string, std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, std::string>> rows;
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream fields(text);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    return cells;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (size_t k = 0; k < cells.size() && k < header.size(); ++k) rows[cells[0]][header[k]] = cells[k];
  }
  return rows;
}

class Soak : public oneshot_calib::testing_support::ToolTest {};

TEST_F(Soak, SixtySecondsEveryNodeAliveMemoryFlatMostFramesAnswered) {
  const std::string command = "SOAK_DEVEL='" + std::string(ONESHOT_DEVEL_DIR) +
                              "' SOAK_CALIBRATE_PERIOD_S=15 SOAK_SEEDS='1 2' '" + std::string(ONESHOT_SOURCE_DIR) +
                              "/scripts/soak.sh' " + std::to_string(kSoakS) + " '" + dir_.string() + "' >'" + path("out.txt") +
                              "' 2>&1";
  const int status = std::system(command.c_str());
  const std::string output = oneshot_calib::testing_support::slurp(path("out.txt"));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << output << oneshot_calib::testing_support::slurp(path("launch.log"));
  auto rows = readCsv(path("soak.csv"));
  for (const char* node : {"left_board_detector", "right_board_detector", "stereo_rectifier", "stereo_calibrator"}) {
    ASSERT_EQ(rows.count(node), 1u) << node << "\n" << output;
    auto& row = rows[node];
    EXPECT_EQ(row["alive"], "yes") << node;
    EXPECT_LT(std::stod(row["rss_end_mb"]) - std::stod(row["rss_start_mb"]), kMaxRssGrowthMb) << node << "\n" << output;
    const double frames_in = std::stod(row["frames_in"]);
    EXPECT_GE(frames_in, kMinInputShare * 10.0 * kCountedS) << node << "\n" << output;
    if (std::string(node) == "stereo_calibrator") {
      EXPECT_GE(std::stod(row["frames_out"]), 1.0) << "no ~calibrate call answered\n" << output;
    } else {
      EXPECT_GE(std::stod(row["frames_out"]), kMinAnsweredShare * frames_in) << node << "\n" << output;
    }
  }
}

}  // namespace
