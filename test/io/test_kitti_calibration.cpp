#include "oneshot_calib/io/kitti_calibration.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/kitti_odometry_calibration.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> result;
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

void expectSameCamera(const CameraModel& a, const CameraModel& b, double tolerance) {
  EXPECT_EQ(a.width_px, b.width_px);
  EXPECT_EQ(a.height_px, b.height_px);
  const double a_values[] = {a.fx, a.fy, a.cx, a.cy, a.k1, a.k2, a.p1, a.p2, a.k3};
  const double b_values[] = {b.fx, b.fy, b.cx, b.cy, b.k1, b.k2, b.p1, b.p2, b.k3};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a_values[i], b_values[i], tolerance * std::abs(b_values[i])) << i;
}

TEST(KittiCalibration, WriteThenReadGivesTheWrittenNumbers) {
  const KittiCalibration original = test::kittiRigCalibrationFile();
  const std::string path = test::temporaryPath("calib_cam_to_cam.txt");
  writeKittiCalibration(path, original);
  const KittiCalibration read = readKittiCalibration(path);
  EXPECT_EQ(read.calib_time, original.calib_time);
  EXPECT_DOUBLE_EQ(read.corner_dist_m, original.corner_dist_m);
  // "%e" keeps 7 significant digits.
  expectSameCamera(read.stereo.rig.left, original.stereo.rig.left, 1e-6);
  expectSameCamera(read.stereo.rig.right, original.stereo.rig.right, 1e-6);
  EXPECT_LT((read.stereo.rig.R_right_left - original.stereo.rig.R_right_left).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((read.stereo.rig.t_right_left_m - original.stereo.rig.t_right_left_m).cwiseAbs().maxCoeff(), 1e-6);
  const StereoRectification& a = read.stereo.rectification;
  const StereoRectification& b = original.stereo.rectification;
  EXPECT_EQ(a.size_rect_px, b.size_rect_px);
  EXPECT_LT((a.R_rect_00 - b.R_rect_00).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((a.R_rect_01 - b.R_rect_01).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((a.P_rect_00 - b.P_rect_00).cwiseAbs().maxCoeff(), 1e-6 * b.P_rect_00.cwiseAbs().maxCoeff());
  EXPECT_LT((a.P_rect_01 - b.P_rect_01).cwiseAbs().maxCoeff(), 1e-6 * b.P_rect_01.cwiseAbs().maxCoeff());
  // Numbers read back are written back identically.
  const std::string again = test::temporaryPath("calib_cam_to_cam_again.txt");
  writeKittiCalibration(again, read);
  EXPECT_EQ(lines(again), lines(path));
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(KittiCalibration, ReadsKittisOwnFileAndWritesItsFormat) {
  const std::string kitti_path = test::sharedKittiCalibrationPath();
  if (!std::ifstream(kitti_path)) GTEST_SKIP() << "shared data absent: " << kitti_path;
  const KittiCalibration calibration = readKittiCalibration(kitti_path);
  EXPECT_EQ(calibration.calib_time, "09-Jan-2012 13:57:47");
  EXPECT_DOUBLE_EQ(calibration.corner_dist_m, 0.0995);
  expectSameCamera(calibration.stereo.rig.left, StereoRig::kitti_2011_09_26().left, 1e-12);
  expectSameCamera(calibration.stereo.rig.right, StereoRig::kitti_2011_09_26().right, 1e-12);
  EXPECT_DOUBLE_EQ(calibration.stereo.rig.left.fx, 984.2439);
  EXPECT_NEAR(calibration.stereo.rig.t_right_left_m.x(), -0.537, 1e-12);
  EXPECT_EQ(calibration.stereo.rectification.size_rect_px, cv::Size(1242, 375));
  EXPECT_DOUBLE_EQ(calibration.stereo.rectification.P_rect_00(0, 0), 721.5377);
  EXPECT_NEAR(calibration.stereo.rectification.baseline_m(), 387.5744 / 721.5377, 1e-12);

  // Our file has KITTI's lines for cameras 00 and 01 (T_00 aside: KITTI's is
  // 1e-16 round-off, ours exactly zero), in the same order.
  const std::string path = test::temporaryPath("kitti_again.txt");
  writeKittiCalibration(path, calibration);
  const std::vector<std::string> ours = lines(path);
  const std::vector<std::string> kitti = lines(kitti_path);
  ASSERT_EQ(ours.size(), 18U);
  ASSERT_GE(kitti.size(), ours.size());
  for (size_t i = 0; i < ours.size(); ++i) {
    if (ours[i].rfind("T_00:", 0) == 0) {
      EXPECT_EQ(ours[i], "T_00: 0.000000e+00 0.000000e+00 0.000000e+00");
    } else {
      EXPECT_EQ(ours[i], kitti[i]);
    }
  }
  std::remove(path.c_str());
}

TEST(KittiCalibration, MissingOrMalformedKeysNameFileAndKey) {
  const std::string good = test::temporaryPath("good.txt");
  writeKittiCalibration(good, test::kittiRigCalibrationFile());
  std::ostringstream text;
  for (const std::string& line : lines(good)) text << line << "\n";
  const std::string full = text.str();

  const auto expectError = [&](const std::string& contents, const std::string& expected_fragment) {
    const std::string path = test::temporaryPath("bad.txt");
    writeText(path, contents);
    try {
      readKittiCalibration(path);
      ADD_FAILURE() << "no error for " << expected_fragment;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected_fragment), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
  };
  const size_t d01 = full.find("D_01:");
  const size_t d01_end = full.find('\n', d01);
  expectError(full.substr(0, d01) + full.substr(d01_end + 1), "missing key D_01");
  expectError(full.substr(0, d01) + "D_01: 1 2 3 4\n" + full.substr(d01_end + 1), "D_01 needs 5 numbers");
  expectError(full.substr(0, d01) + "D_01: 1 2 x 4 5\n" + full.substr(d01_end + 1), "D_01: 'x'");
  const size_t k00 = full.find("K_00:");
  const size_t k00_end = full.find('\n', k00);
  expectError(full.substr(0, k00) + "K_00: 1 2 3 0 1 2 0 0 1\n" + full.substr(k00_end + 1), "K_00");
  try {
    readKittiCalibration(test::temporaryPath("does_not_exist.txt"));
    ADD_FAILURE() << "no error for a missing file";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.txt"), std::string::npos);
  }
  std::remove(good.c_str());
}

/// The project's own file for the KITTI rig with the line of `key` replaced by `line`.
std::string withLine(const std::string& key, const std::string& line) {
  const std::string good = test::temporaryPath("good_for_edit.txt");
  writeKittiCalibration(good, test::kittiRigCalibrationFile());
  std::ostringstream text;
  for (const std::string& l : lines(good)) text << (l.rfind(key + ":", 0) == 0 ? line : l) << "\n";
  std::remove(good.c_str());
  return text.str();
}

TEST(KittiCalibration, RejectsImpossibleCamerasRotationsAndSizesNamingTheKey) {
  const std::string path = test::temporaryPath("invalid.txt");
  const auto expectError = [&](const std::string& key, const std::string& line, const std::string& fragment) {
    writeText(path, withLine(key, line));
    try {
      readKittiCalibration(path);
      ADD_FAILURE() << "accepted " << line;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": key " + key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    // convert_points, rectify and the nodes read through readStereoCalibration.
    EXPECT_THROW(readStereoCalibration(path), IoError) << line;
  };
  expectError("S_00", "S_00: 1e10 512", "pixels");
  expectError("S_00", "S_00: 70000 70000", "pixels");
  expectError("S_rect_00", "S_rect_00: 1242.5 375", "not an image size");
  expectError("K_00", "K_00: -980 0 690 0 975 250 0 0 1", "pinhole");
  expectError("K_01", "K_01: nan 0 690 0 975 250 0 0 1", "not a number");
  expectError("K_01", "K_01: 1e400 0 690 0 975 250 0 0 1", "not a number");
  expectError("D_00", "D_00: 1e30 0 0 0 0", "distortion");
  expectError("D_01", "D_01: 0 0 0 0 inf", "not a number");
  expectError("R_rect_00", "R_rect_00: 0 0 0 0 0 0 0 0 0", "not a rotation");
  expectError("R_rect_01", "R_rect_01: 1 0 0 0 1 0 0 0 -1", "not a rotation");
  expectError("R_01", "R_01: 2 0 0 0 2 0 0 0 2", "not a rotation");
  expectError("P_rect_00", "P_rect_00: 0 0 0 0 0 0 0 0 0 0 0 0", "focal length not positive");
  std::remove(path.c_str());
}

TEST(KittiCalibration, ReadsBackSubnormalNumbersItsWriterWrites) {
  KittiCalibration calibration = test::kittiRigCalibrationFile();
  calibration.stereo.rig.left.p2 = 5e-320;
  const std::string path = test::temporaryPath("subnormal.txt");
  writeKittiCalibration(path, calibration);
  EXPECT_NEAR(readKittiCalibration(path).stereo.rig.left.p2, 5e-320, 1e-322);
  std::remove(path.c_str());
}

TEST(KittiOdometryCalibration, WritesP0AndP1As12Numbers) {
  const StereoRectification rectification = test::kittiRigCalibration().rectification;
  const std::string path = test::temporaryPath("calib.txt");
  writeKittiOdometryCalibration(path, rectification);
  const std::vector<std::string> text = lines(path);
  ASSERT_EQ(text.size(), 2U);
  const Eigen::Matrix<double, 3, 4>* expected[] = {&rectification.P_rect_00, &rectification.P_rect_01};
  for (int i = 0; i < 2; ++i) {
    std::istringstream in(text[i]);
    std::string key;
    in >> key;
    EXPECT_EQ(key, "P" + std::to_string(i) + ":");
    for (int k = 0; k < 12; ++k) {
      double value = 0.0;
      ASSERT_TRUE(in >> value);
      EXPECT_NEAR(value, (*expected[i])(k / 4, k % 4), 1e-11 * std::abs((*expected[i])(k / 4, k % 4)) + 1e-300);
    }
    EXPECT_FALSE(in >> key);
  }
  EXPECT_NE(text[0].find(" 0.000000000000e+00"), std::string::npos);
  std::remove(path.c_str());
}


TEST(KittiCameras, FourCamerasWriteThenReadGivesTheWrittenNumbers) {
  KittiCameras original;
  original.calib_time = "15-Dec-2026 12:00:00";
  original.cameras.rig = MultiCameraRig::kitti_2011_09_26();
  original.cameras.rectification = computeMultiCameraRectification(original.cameras.rig);
  const std::string path = test::temporaryPath("calib_cam_to_cam_four.txt");
  writeKittiCameras(path, original);
  const KittiCameras read = readKittiCameras(path);
  ASSERT_EQ(read.cameras.rig.size(), 4);
  EXPECT_EQ(read.calib_time, original.calib_time);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("camera " + kittiCameraNumber(k));
    expectSameCamera(read.cameras.rig.cameras[k], original.cameras.rig.cameras[k], 1e-6);
    EXPECT_LT((read.cameras.rig.R_cam_cam0[k] - original.cameras.rig.R_cam_cam0[k]).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((read.cameras.rig.t_cam_cam0_m[k] - original.cameras.rig.t_cam_cam0_m[k]).cwiseAbs().maxCoeff(), 1e-6);
    const MultiCameraRectification& a = read.cameras.rectification;
    const MultiCameraRectification& b = original.cameras.rectification;
    EXPECT_LT((a.R_rect[k] - b.R_rect[k]).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((a.P_rect[k] - b.P_rect[k]).cwiseAbs().maxCoeff(), 1e-6 * b.P_rect[k].cwiseAbs().maxCoeff());
  }
  // Numbers read back are written back identically; the stereo reader takes 00 and 01.
  const std::string again = test::temporaryPath("calib_cam_to_cam_four_again.txt");
  writeKittiCameras(again, read);
  EXPECT_EQ(lines(again), lines(path));
  EXPECT_EQ(lines(path).size(), 2u + 4u * 8u);
  expectSameCamera(readKittiCalibration(path).stereo.rig.right, original.cameras.rig.cameras[1], 1e-6);
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(KittiCameras, ReadsKittisOwnFileAsFourCameras) {
  const std::string kitti_path = test::sharedKittiCalibrationPath();
  if (!std::ifstream(kitti_path)) GTEST_SKIP() << "shared data absent: " << kitti_path;
  const KittiCameras calibration = readKittiCameras(kitti_path);
  const MultiCameraRig built_in = MultiCameraRig::kitti_2011_09_26();
  ASSERT_EQ(calibration.cameras.rig.size(), 4);
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("camera " + kittiCameraNumber(k));
    expectSameCamera(calibration.cameras.rig.cameras[k], built_in.cameras[k], 1e-12);
    EXPECT_LT((calibration.cameras.rig.t_cam_cam0_m[k] - built_in.t_cam_cam0_m[k]).cwiseAbs().maxCoeff(), 1e-9);
  }
  // Camera 02 about 0.06 m left of 00, 03 about 0.47 m right of 00 (0.53 m right of 02).
  const Eigen::Vector3d centre_2 = -built_in.R_cam_cam0[2].transpose() * built_in.t_cam_cam0_m[2];
  const Eigen::Vector3d centre_3 = -built_in.R_cam_cam0[3].transpose() * built_in.t_cam_cam0_m[3];
  EXPECT_NEAR(centre_2.x(), -0.06, 0.005);
  EXPECT_NEAR(centre_3.x(), 0.47, 0.01);
  // KITTI's colour cameras on the common rectified plane: our rectification of KITTI's
  // rig (its K_rect is cv::stereoRectify's, 3.7 px from KITTI's) puts every camera at
  // KITTI's rectified offset P_rect_0k[0][3] / fx_rect to 0.5 mm (0.3 mm measured: KITTI's
  // R_rect_00 is not cv::stereoRectify's either).
  const MultiCameraRectification ours = computeMultiCameraRectification(built_in);
  const MultiCameraRectification& kitti = calibration.cameras.rectification;
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE("camera " + kittiCameraNumber(k));
    EXPECT_NEAR(ours.P_rect[k](0, 3) / ours.P_rect[k](0, 0), kitti.P_rect[k](0, 3) / kitti.P_rect[k](0, 0), 5e-4);
  }
}

}  // namespace
}  // namespace oneshot_calib::core
