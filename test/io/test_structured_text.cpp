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

TEST(StructuredText, CountsFlowBracketsAndBlockIndentation) {
  StructuredTextLimits limits;
  limits.max_depth = 3;
  EXPECT_EQ(errorOf("a: [[[1]]]\n", StructuredFormat::kYaml, limits), "");
  EXPECT_EQ(errorOf("a: [[[[1]]]]\n", StructuredFormat::kYaml, limits), "t.yaml:1: nested deeper than 3 levels");
  EXPECT_EQ(errorOf("a:\n b:\n  c:\n   d: 1\n", StructuredFormat::kYaml, limits), "");
  EXPECT_EQ(errorOf("a:\n b:\n  c:\n   d:\n    e: 1\n", StructuredFormat::kYaml, limits),
            "t.yaml:5: nested deeper than 3 levels");
  EXPECT_EQ(errorOf("a:\n - - - 1\n", StructuredFormat::kYaml, limits), "t.yaml:2: nested deeper than 3 levels");
  // Closed levels no longer count.
  EXPECT_EQ(errorOf("a:\n b:\n  c: 1\nd:\n e: [[1]]\n", StructuredFormat::kYaml, limits), "");
  EXPECT_EQ(errorOf(" w:9\ncaM-\no", StructuredFormat::kYaml, limits), "t.yaml:2: indented less than the first line");
  EXPECT_EQ(errorOf("\n\n  a: 1\n  b: 2\n", StructuredFormat::kYaml, limits), "");
  // Found by fuzz_camera_info_yaml (600 s run), reduced: an endless loop of cv::FileStorage.
  EXPECT_EQ(errorOf("----a\n%\n\r", StructuredFormat::kYaml, limits), "t.yaml:2: directive after the first line");
  // Found by CI's 30 s fuzz run (fuzz_camera_info_yaml, seed 1): an indented directive.
  EXPECT_EQ(errorOf("%YAML:1.0\n---igamol{: 3\n  %Y0-,\n ", StructuredFormat::kYaml, limits),
            "t.yaml:3: directive after the first line");
  EXPECT_EQ(errorOf("%YAML:1.0\n---\na: 1\n", StructuredFormat::kYaml, limits), "");
  // JSON: brackets only, indentation is layout.
  EXPECT_EQ(errorOf("{\"a\":\n      [[1]]}", StructuredFormat::kJson, limits), "");
  EXPECT_EQ(errorOf("{\"a\": [[[1]]]}", StructuredFormat::kJson, limits), "t.yaml:1: nested deeper than 3 levels");
}

TEST(StructuredText, BracketsInStringsAndCommentsDoNotCount) {
  StructuredTextLimits limits;
  limits.max_depth = 2;
  EXPECT_EQ(errorOf("a: '[[[[['\nb: \"{{{{\"  # [[[[[\n", StructuredFormat::kYaml, limits), "");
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
  std::ofstream(path) << "%YAML:1.0\nformat: " << std::string(100000, '{') << "\n";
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
