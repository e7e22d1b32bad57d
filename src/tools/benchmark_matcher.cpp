/// Benchmark of the board matcher on walls of same-size boards (each with same-size
/// neighbours within the disparity range, synthetic_stereo_scene.h).
///
/// benchmark_matcher [--seed N] [--repeats N]
/// Prints per wall the boards in each image, the pairs found, the wrong pairs and
/// the best wall time of --repeats runs.
#include <chrono>
#include <cstdio>
#include <string>

#include "oneshot_calib/calibration/board_matcher.h"
#include "oneshot_calib/simulation/synthetic_stereo_scene.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_matcher [--seed N] [--repeats N]",
                         "The board matcher on walls of 150 to 2,000 same-size boards (docs/benchmarks.md).");
  usage.option("seed", "N", "seed of the walls' depths and tilts", "1")
      .option("repeats", "N", "runs per wall; the best time is printed", "3");
  return usage;
}

int run(const tools::CommandLine& command_line) {
  synthetic::SyntheticSceneOptions options;
  options.seed = static_cast<unsigned>(command_line.integer("seed", 1, 0));
  const int repeats = command_line.integer("repeats", 3, 1);
  const int walls[][2] = {{15, 10}, {22, 15}, {33, 20}, {40, 25}, {50, 40}};
  std::printf("board walls, 7x5 boards, seed %u, best of %d runs\n", options.seed, repeats);
  std::printf("%-8s %6s %6s %6s %6s %10s\n", "wall", "left", "right", "pairs", "wrong", "time[s]");
  for (const auto& wall : walls) {
    const synthetic::SyntheticScene scene = synthetic::makeBoardWallScene(wall[0], wall[1], options);
    core::BoardMatching matching;
    double best_s = 0.0;
    for (int k = 0; k < repeats; ++k) {
      const auto start = std::chrono::steady_clock::now();
      matching = core::BoardMatcher().match(scene.frame.left, scene.frame.right);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      best_s = k == 0 ? s : std::min(best_s, s);
    }
    int wrong = 0;
    for (const core::BoardPair& pair : matching.pairs) {
      bool right_partner = false;
      for (size_t b = 0; b < scene.boards.size(); ++b)
        right_partner |= scene.left_of_board[b] == pair.left && scene.right_of_board[b] == pair.right;
      wrong += !right_partner;
    }
    const std::string name = std::to_string(wall[0]) + "x" + std::to_string(wall[1]);
    std::printf("%-8s %6zu %6zu %6zu %6d %10.4f\n", name.c_str(), scene.frame.left.size(), scene.frame.right.size(),
                matching.pairs.size(), wrong, best_s);
  }
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
