#include "oneshot_calib/io/camera_info_yaml.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "oneshot_calib/errors.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

void expectSameInfo(const CameraInfoCalibration& a, const CameraInfoCalibration& b, double tolerance) {
  EXPECT_EQ(a.camera_name, b.camera_name);
  EXPECT_EQ(a.model.width_px, b.model.width_px);
  EXPECT_EQ(a.model.height_px, b.model.height_px);
  EXPECT_LT(cv::norm(a.model.K(), b.model.K(), cv::NORM_INF), tolerance * 1e3);
  EXPECT_LT(cv::norm(a.model.D(), b.model.D(), cv::NORM_INF), tolerance);
  EXPECT_LT((a.R - b.R).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_LT((a.P - b.P).cwiseAbs().maxCoeff(), tolerance * 1e3);
}

/// readCameraInfoYaml(path) throws IoError with `fragment` in the message.
void expectRejected(const std::string& path, const std::string& fragment) {
  try {
    readCameraInfoYaml(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CameraInfoYaml, WriteThenReadGivesTheSameNumbers) {
  const StereoCalibration calibration = test::kittiRigCalibration();
  for (const CameraId side : kStereoCameras) {
    const CameraInfoCalibration info = cameraInfoFromStereo(calibration, side, cameraName(side));
    const std::string path = test::temporaryPath(std::string(cameraName(side)) + ".yaml");
    writeCameraInfoYaml(path, info);
    expectSameInfo(readCameraInfoYaml(path), info, 1e-11);
    std::remove(path.c_str());
  }
}

TEST(CameraInfoYaml, StereoCalibrationSurvivesTheCameraInfoPair) {
  const StereoCalibration calibration = test::perturbedKittiCalibration();
  const StereoCalibration back =
      stereoFromCameraInfos(cameraInfoFromStereo(calibration, CameraId::kLeft, "left"),
                            cameraInfoFromStereo(calibration, CameraId::kRight, "right"));
  EXPECT_LT((back.rig.R_right_left - calibration.rig.R_right_left).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((back.rig.t_right_left_m - calibration.rig.t_right_left_m).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(back.rectification.size_rect_px, cv::Size(1392, 512));
}

TEST(CameraInfoYaml, RectifiedCameraInfoHasNoDistortion) {
  const StereoCalibration calibration = test::kittiRigCalibration();
  const CameraInfoCalibration info = rectifiedCameraInfo(calibration, CameraId::kRight, "right");
  EXPECT_EQ(info.model.width_px, 1242);
  EXPECT_EQ(info.model.height_px, 375);
  EXPECT_EQ(cv::norm(info.model.D()), 0.0);
  EXPECT_EQ(info.R, Eigen::Matrix3d::Identity());
  EXPECT_EQ(info.P, calibration.rectification.P_rect_01);
  EXPECT_DOUBLE_EQ(info.model.fx, calibration.rectification.P_rect_01(0, 0));
  EXPECT_DOUBLE_EQ(info.model.cy, calibration.rectification.P_rect_01(1, 2));
}

TEST(CameraInfoYaml, ReadsTheRosCalibratorsLayout) {
  // As written by the ROS camera calibrator (flow lists split over lines, ints).
  const std::string path = test::temporaryPath("ros.yaml");
  std::ofstream(path) << "image_width: 640\nimage_height: 480\ncamera_name: narrow_stereo/left\n"
                         "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [500.1, 0, 320.5,\n    0, 501, 240, 0, 0, 1]\n"
                         "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n"
                         "  data: [-0.1, 0.01, 0.001, -0.002, 0]\n"
                         "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                         "projection_matrix:\n  rows: 3\n  cols: 4\n"
                         "  data: [480, 0, 321, 0, 0, 480, 241, 0, 0, 0, 1, 0]\n";
  const CameraInfoCalibration info = readCameraInfoYaml(path);
  EXPECT_EQ(info.camera_name, "narrow_stereo/left");
  EXPECT_EQ(info.model.width_px, 640);
  EXPECT_DOUBLE_EQ(info.model.fx, 500.1);
  EXPECT_DOUBLE_EQ(info.model.fy, 501.0);
  EXPECT_DOUBLE_EQ(info.model.p2, -0.002);
  EXPECT_DOUBLE_EQ(info.P(1, 2), 241.0);
  std::remove(path.c_str());
}

TEST(CameraInfoYaml, MissingOrMalformedKeysNameFileAndKey) {
  const std::string path = test::temporaryPath("bad.yaml");
  const auto expectError = [&](const std::string& contents, const std::string& fragment) {
    std::ofstream(path) << contents;
    try {
      readCameraInfoYaml(path);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  const std::string head = "image_width: 640\nimage_height: 480\ncamera_name: left\n";
  const std::string K = "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [500, 0, 320, 0, 500, 240, 0, 0, 1]\n";
  expectError(head, "camera_matrix");
  expectError(head + "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [500, 0, 320]\n", "camera_matrix");
  expectError(head + K + "distortion_model: equidistant\n", "distortion_model");
  expectError(head + K + "distortion_model: plumb_bob\n", "distortion_coefficients");
  expectError("image_width: [1\n", path);
  std::remove(path.c_str());
}

TEST(CameraInfoYaml, RejectsNonFiniteOrImpossibleNumbersAndAbsurdSizesNamingTheKey) {
  const std::string path = test::temporaryPath("invalid.yaml");
  const auto matrix = [](const std::string& key, int rows, int cols, const std::string& data) {
    return key + ":\n  rows: " + std::to_string(rows) + "\n  cols: " + std::to_string(cols) + "\n  data: [" + data + "]\n";
  };
  const std::string K = matrix("camera_matrix", 3, 3, "500, 0, 320, 0, 500, 240, 0, 0, 1");
  const std::string D = "distortion_model: plumb_bob\n" + matrix("distortion_coefficients", 1, 5, "-0.1, 0.01, 0, 0, 0");
  const std::string R = matrix("rectification_matrix", 3, 3, "1, 0, 0, 0, 1, 0, 0, 0, 1");
  const std::string P = matrix("projection_matrix", 3, 4, "480, 0, 321, 0, 0, 480, 241, 0, 0, 0, 1, 0");
  const std::string head = "image_width: 640\nimage_height: 480\ncamera_name: left\n";
  std::ofstream(path) << head + K + D + R + P;
  EXPECT_NO_THROW(readCameraInfoYaml(path));
  const auto expectError = [&](const std::string& contents, const std::string& key, const std::string& fragment) {
    std::ofstream(path) << contents;
    try {
      readCameraInfoYaml(path);
      ADD_FAILURE() << "accepted " << fragment << " in " << key;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": key " + key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string tail = K + D + R + P;
  expectError("image_width: 65535\nimage_height: 65535\ncamera_name: left\n" + tail, "image_width", "pixels");
  expectError("image_width: 0\nimage_height: 480\ncamera_name: left\n" + tail, "image_width", "not an image size");
  expectError(head + matrix("camera_matrix", 3, 3, ".nan, 0, 320, 0, 500, 240, 0, 0, 1") + D + R + P, "camera_matrix",
              "not finite");
  expectError(head + matrix("camera_matrix", 3, 3, "-980, 0, 320, 0, 500, 240, 0, 0, 1") + D + R + P, "camera_matrix",
              "focal length not positive");
  expectError(head + K + "distortion_model: plumb_bob\n" + matrix("distortion_coefficients", 1, 5, "1e30, 0, 0, 0, 0") +
                  R + P,
              "distortion_coefficients", "distortion coefficient");
  expectError(head + K + "distortion_model: plumb_bob\n" + matrix("distortion_coefficients", 1, 5, "0, .inf, 0, 0, 0") +
                  R + P,
              "distortion_coefficients", "not finite");
  expectError(head + K + D + matrix("rectification_matrix", 3, 3, "0, 0, 0, 0, 0, 0, 0, 0, 0") + P,
              "rectification_matrix", "not a rotation");
  expectError(head + K + D + R + matrix("projection_matrix", 3, 4, "0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0"),
              "projection_matrix", "focal length not positive");
  std::remove(path.c_str());
}

TEST(CameraInfoYaml, DeeplyNestedYamlIsRejectedBeforeTheParser) {
  // Without the guard, cv::FileStorage overflows the stack on this (issue 12).
  const std::string path = test::temporaryPath("deep.yaml");
  std::ofstream(path) << "image_width: " << std::string(100000, '[') << "\n";
  expectRejected(path, path + ":1: nested deeper than 64 levels");
  std::remove(path.c_str());
}

TEST(CameraInfoYaml, ParserErrorsOtherThanCvExceptionBecomeIoError) {
  // Found by fuzz_camera_info_yaml: an empty key ("  :") made cv::FileStorage throw
  // std::length_error, which escaped the reader; now our own parser stops at the line.
  const std::string path = "test/data/fuzz_camera_info_length_error.yaml";
  expectRejected(path, path + ":19: expected \"key: value\"");
}

TEST(CameraInfoYaml, ControlCharactersAreRejectedBeforeTheParser) {
  // Found by fuzz_camera_info_yaml: this file (a vertical tab among other bytes) kept
  // cv::FileStorage's YAML parser busy without end.
  const std::string path = "test/data/fuzz_camera_info_parser_hang.yaml";
  // Its line 2 is also indented less than line 1: either check stops it.
  expectRejected(path, path + ":2: ");
  const std::string vertical_tab = test::temporaryPath("vt.yaml");
  std::ofstream(vertical_tab) << "image_width: 640\nimage_height: 480\x0b\n";
  expectRejected(vertical_tab, vertical_tab + ":2: control character 11");
  std::remove(vertical_tab.c_str());
}

TEST(CameraInfoYaml, ALineIndentedLessThanTheFirstIsRejectedBeforeTheParser) {
  // Found by fuzz_camera_info_yaml: another endless loop of cv::FileStorage's YAML parser
  // (reduced, " w:9\ncaM-\no": a first line indented more than the next).
  const std::string path = "test/data/fuzz_camera_info_parser_hang_indent.yaml";
  expectRejected(path, path + ":2: indented less than the first line");
}

TEST(CameraInfoYaml, AKeyOfAListIsAnIoErrorNotACvException) {
  // cv::FileNode::operator[] asserts (cv::Exception) on a node that is not a map.
  const std::string path = test::temporaryPath("list.yaml");
  std::ofstream(path) << "image_width: 640\nimage_height: 480\ncamera_name: left\ncamera_matrix: [1, 2]\n";
  expectRejected(path, path + ": unexpected structure");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace oneshot_calib::core
