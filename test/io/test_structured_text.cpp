#include "oneshot_calib/io/structured_text.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "support/rectification_fixtures.h"

namespace oneshot_calib::core {
namespace {

std::string errorOf(const std::string& text, StructuredFormat format, const StructuredTextLimits& limits = {}) {
  try {
    checkStructuredText(text, format, "t.yaml", limits);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(StructuredText, CountsJsonBrackets) {
  StructuredTextLimits limits;
  limits.max_depth = 3;
  // JSON: brackets only, indentation is layout (YAML: test_yaml_subset_parser).
  EXPECT_EQ(errorOf("{\"a\":\n      [[1]]}", StructuredFormat::kJson, limits), "");
  EXPECT_EQ(errorOf("{\"a\": [[[1]]]}", StructuredFormat::kJson, limits), "t.yaml:1: nested deeper than 3 levels");
}

TEST(StructuredText, OpensYamlThroughTheProjectsParser) {
  // What cv::FileStorage writes reads back through the parser, matrices included.
  cv::FileStorage out(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << 984.2439, 0, 690.0, 0, 980.8141, 233.1966, 0, 0, 1);
  out << "camera_matrix" << K << "name" << "camera_gray_left" << "size" << 1392;
  const std::string text = out.releaseAndGetString();
  const cv::FileStorage in = openStructuredText(text, StructuredFormat::kYaml, "t.yaml");
  cv::Mat K_read;
  in["camera_matrix"] >> K_read;
  EXPECT_EQ(cv::norm(K_read, K, cv::NORM_INF), 0.0);
  EXPECT_EQ(static_cast<std::string>(in["name"]), "camera_gray_left");
  EXPECT_EQ(static_cast<int>(in["size"]), 1392);
  try {
    openStructuredText("a: 1\nb: &x 2\n", StructuredFormat::kYaml, "t.yaml");
    FAIL() << "accepted an anchor";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:2: unsupported YAML (a plain value starting with '&')");
  }
}

TEST(StructuredText, BracketsInStringsAndCommentsDoNotCount) {
  StructuredTextLimits limits;
  limits.max_depth = 2;
  EXPECT_NO_THROW(openStructuredText("a: '[[[[['\nb: \"{{{{\"  # [[[[[\n", StructuredFormat::kYaml, "t.yaml", limits));
  EXPECT_EQ(errorOf("{\"a\": \"[[[[\\\"[[[\"}", StructuredFormat::kJson, limits), "");
}

TEST(StructuredText, RejectsTextAndFilesAboveTheSizeLimit) {
  StructuredTextLimits limits;
  limits.max_bytes = 10;
  EXPECT_EQ(errorOf("a: 12345678", StructuredFormat::kYaml, limits), "t.yaml: 11 bytes, more than the limit of 10");
  const std::string path = test::temporaryPath("big.yaml");
  std::ofstream(path) << "a: 12345678\n";
  EXPECT_THROW(openStructuredFile(path, StructuredFormat::kYaml, limits), IoError);
  limits.max_bytes = 100;
  EXPECT_EQ(static_cast<int>(openStructuredFile(path, StructuredFormat::kYaml, limits)["a"]), 12345678);
  std::remove(path.c_str());
}

TEST(StructuredText, GroundTruthAndReportReadersAreGuarded) {
  const std::string path = test::temporaryPath("deep_truth.yaml");
  std::ofstream(path) << "%YAML:1.0\nformat: " << std::string(100000, '[') << "\n";
  try {
    readGroundTruth(path);
    FAIL() << "accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(openStructuredFile(test::temporaryPath("missing.yaml"), StructuredFormat::kYaml), IoError);
}

}  // namespace
}  // namespace oneshot_calib::core
