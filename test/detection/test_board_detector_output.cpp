// The detector's whole output pinned: every board (size, order) and every corner with
// its covariance, on the real KITTI frame and three rendered KITTI-like scenes, to the
// values stored in test/data. Speed work must not move a corner by more than 1e-9 px.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "support/detector_fixtures.h"
#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/simulation/scene_layout.h"

namespace oneshot_calib::core::test {
namespace {

const char* const kPinnedFile = "test/data/board_detector_output.txt";

/// The images whose output is pinned, by name; the real frame only where ../shared/data is.
std::map<std::string, cv::Mat> pinnedImages() {
  std::map<std::string, cv::Mat> images;
  for (const std::uint64_t seed : {1, 2, 3}) {
    LayoutOptions layout;
    layout.seed = seed;
    images["kitti_like_seed" + std::to_string(seed)] =
        renderView(makeKittiLikeScene(layout), CameraId::kLeft, kittiRender(seed));
  }
  const cv::Mat real = cv::imread(std::string(ONESHOT_SHARED_DATA_DIR) + "/kitti_garage_left.png", cv::IMREAD_GRAYSCALE);
  if (!real.empty()) images["kitti_garage_left"] = real;
  return images;
}

/// Writes "image NAME BOARDS", then per board "board ROWS COLS" and its corners as
/// "corner u v sxx sxy syy", every number exact (17 digits).
void writePinned(const std::map<std::string, std::vector<Board>>& outputs) {
  std::ofstream out(kPinnedFile);
  out << "# Boards and corners of the detector (test_board_detector_output.cpp). Written by that\n"
         "# test when ONESHOT_CALIB_WRITE_PINNED=1 is set: only when the output is meant to change.\n";
  char line[256];
  for (const auto& [name, boards] : outputs) {
    out << "image " << name << " " << boards.size() << "\n";
    for (const Board& b : boards) {
      out << "board " << b.rows << " " << b.cols << "\n";
      for (size_t k = 0; k < b.corners_px.size(); ++k) {
        const cv::Point2d& p = b.corners_px[k];
        const cv::Vec3d& c = b.covariances_px2[k];
        std::snprintf(line, sizeof(line), "corner %.17g %.17g %.17g %.17g %.17g\n", p.x, p.y, c[0], c[1], c[2]);
        out << line;
      }
    }
  }
}

std::map<std::string, std::vector<Board>> readPinned() {
  std::ifstream in(kPinnedFile);
  std::map<std::string, std::vector<Board>> outputs;
  std::vector<Board>* boards = nullptr;
  std::string line, tag;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    fields >> tag;
    if (tag == "image") {
      std::string name;
      fields >> name;
      boards = &outputs[name];
    } else if (tag == "board" && boards != nullptr) {
      boards->emplace_back();
      fields >> boards->back().rows >> boards->back().cols;
    } else if (tag == "corner" && boards != nullptr && !boards->empty()) {
      cv::Point2d p;
      cv::Vec3d c;
      fields >> p.x >> p.y >> c[0] >> c[1] >> c[2];
      boards->back().corners_px.push_back(p);
      boards->back().covariances_px2.push_back(c);
    }
  }
  return outputs;
}

void expectSameBoards(const std::string& what, const std::vector<Board>& actual, const std::vector<Board>& pinned) {
  ASSERT_EQ(actual.size(), pinned.size()) << what << ": number of boards";
  for (size_t i = 0; i < pinned.size(); ++i) {
    const Board& a = actual[i];
    const Board& p = pinned[i];
    const std::string board = what + " board " + std::to_string(i);
    ASSERT_EQ(a.rows, p.rows) << board;
    ASSERT_EQ(a.cols, p.cols) << board;
    ASSERT_EQ(a.corners_px.size(), p.corners_px.size()) << board;
    for (size_t k = 0; k < p.corners_px.size(); ++k) {
      const std::string corner = board + " corner " + std::to_string(k);
      EXPECT_NEAR(a.corners_px[k].x, p.corners_px[k].x, 1e-9) << corner;
      EXPECT_NEAR(a.corners_px[k].y, p.corners_px[k].y, 1e-9) << corner;
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(a.covariances_px2[k][j], p.covariances_px2[k][j], 1e-9 * std::fabs(p.covariances_px2[k][j]))
            << corner << " covariance " << j;
    }
  }
}

std::map<std::string, std::vector<Board>> detectAll(const std::map<std::string, cv::Mat>& images, int threads) {
  DetectorOptions options;
  options.detector_threads = threads;
  const BoardDetector detector(options);
  std::map<std::string, std::vector<Board>> outputs;
  for (const auto& [name, image] : images) outputs[name] = detector.detect(image);
  return outputs;
}

TEST(BoardDetectorOutput, BoardsAndCornersArePinnedForAnyThreadCount) {
  const std::map<std::string, cv::Mat> images = pinnedImages();
  if (std::getenv("ONESHOT_CALIB_WRITE_PINNED") != nullptr) writePinned(detectAll(images, 1));
  const std::map<std::string, std::vector<Board>> pinned = readPinned();
  ASSERT_EQ(pinned.count("kitti_like_seed1"), 1u) << kPinnedFile << " missing or incomplete";
  if (images.count("kitti_garage_left") == 0)
    std::printf("[ skipped  ] kitti_garage_left: ../shared/data/kitti_garage_left.png is absent\n");
  for (const int threads : {1, 2, 3}) {
    for (const auto& [name, boards] : detectAll(images, threads)) {
      ASSERT_EQ(pinned.count(name), 1u) << name << " not pinned";
      std::printf("[ measured ] %s, %d thread(s): %zu boards\n", name.c_str(), threads, boards.size());
      expectSameBoards(name + " (" + std::to_string(threads) + " threads)", boards, pinned.at(name));
    }
  }
}

// A detector keeps its buffers between calls: reused on images of other sizes, and
// called from two threads at once (one of them then uses buffers of its own), it must
// give what a fresh one gives.
TEST(BoardDetectorOutput, AReusedDetectorCalledFromTwoThreadsGivesThePinnedOutput) {
  const std::map<std::string, cv::Mat> images = pinnedImages();
  const std::map<std::string, std::vector<Board>> pinned = readPinned();
  ASSERT_EQ(pinned.count("kitti_like_seed1"), 1u) << kPinnedFile << " missing or incomplete";
  const BoardDetector detector;
  const cv::Mat small = images.at("kitti_like_seed1")(cv::Rect(0, 0, 640, 300)).clone();
  std::vector<std::map<std::string, std::vector<Board>>> outputs(2);
  const auto run = [&](std::map<std::string, std::vector<Board>>* out) {
    for (int round = 0; round < 2; ++round) {
      for (const auto& [name, image] : images) {
        detector.detect(small);
        (*out)[name] = detector.detect(image);
      }
    }
  };
  std::thread other(run, &outputs[1]);
  run(&outputs[0]);
  other.join();
  for (const auto& output : outputs)
    for (const auto& [name, boards] : output) expectSameBoards(name + " (reused)", boards, pinned.at(name));
}

}  // namespace
}  // namespace oneshot_calib::core::test
