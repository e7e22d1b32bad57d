// fake_odometry: the external odometry program of the --odometry-command tests (built for
// tests only). Reads the candidate's calib.txt and the rectified image folders an
// --odometry-command template hands it, and writes the ground truth with a drift that
// grows with the distance of P0's fx from TARGET_FX (zero there: the search's known best):
//   fake_odometry CALIB_TXT LEFT_DIR RIGHT_DIR GROUND_TRUTH POSES_OUT TARGET_FX
//                 [--count FILE] [--fail-below-fx F] [--hang-below-fx F]
// --count appends a line per run to FILE; below F, --fail-below-fx exits with 3 (no
// poses), --hang-below-fx sleeps 10 minutes. Exit 2 for bad inputs (a message on stderr).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/odometry/pose_file.h"

namespace fs = std::filesystem;
using namespace oneshot_calib;

namespace {

size_t pngCount(const std::string& dir) {
  size_t count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) count += entry.path().extension() == ".png";
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: fake_odometry CALIB_TXT LEFT_DIR RIGHT_DIR GROUND_TRUTH POSES_OUT TARGET_FX ...\n");
    return 2;
  }
  try {
    const double fx = core::readKittiOdometryCalibration(argv[1]).P_rect_00(0, 0);
    const double target_fx = std::atof(argv[6]);
    for (int i = 7; i + 1 < argc; i += 2) {
      const std::string flag = argv[i];
      if (flag == "--count") std::ofstream(argv[i + 1], std::ios::app) << fx << "\n";
      if (flag == "--fail-below-fx" && fx < std::atof(argv[i + 1])) {
        std::fprintf(stderr, "fake_odometry: failing at fx %.6f\n", fx);
        return 3;
      }
      if (flag == "--hang-below-fx" && fx < std::atof(argv[i + 1])) std::this_thread::sleep_for(std::chrono::minutes(10));
    }
    const core::PoseSequence truth = core::readPoseFile(argv[4]);
    if (pngCount(argv[2]) != truth.size() || pngCount(argv[3]) != truth.size()) {
      std::fprintf(stderr, "fake_odometry: %zu and %zu images for %zu poses\n", pngCount(argv[2]), pngCount(argv[3]),
                   truth.size());
      return 2;
    }
    // Each frame's motion turned about y by yaw and stretched by scale.
    const double distance = std::abs(fx - target_fx);
    const double yaw_rad = 2e-4 * distance, scale = 1.0 + 1e-3 * distance;
    Eigen::Matrix4d turn = Eigen::Matrix4d::Identity();
    turn.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    core::PoseSequence poses = {truth.front()};
    for (size_t k = 1; k < truth.size(); ++k) {
      Eigen::Matrix4d motion = truth[k - 1].inverse() * truth[k];
      motion.topRightCorner<3, 1>() *= scale;
      poses.push_back(poses.back() * turn * motion);
    }
    core::writePoseFile(argv[5], poses);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake_odometry: %s\n", e.what());
    return 2;
  }
  return 0;
}
