// The option schema (io/option_schema.h) and the schemas of every user-facing option
// struct: parsing and range checks, each schema against its struct's declaration, and
// the documentation's tables against the schemas. (Working directory: the package's
// source folder.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/geometry/rectification_options_schema.h"
#include "oneshot_calib/io/calibration_output_options_schema.h"
#include "oneshot_calib/refinement/command_odometry_options_schema.h"
#include "oneshot_calib/refinement/grid_search_options_schema.h"
#include "oneshot_calib/refinement/sensitivity_options_schema.h"
#include "oneshot_calib/refinement/slurm_options_schema.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "support/option_schema_checks.h"

namespace core = oneshot_calib::core;
using oneshot_calib::test::documentation;
using oneshot_calib::test::expectDocumented;
using oneshot_calib::test::expectSchemaMatchesDeclaration;

TEST(OptionSchema, EverySchemaListsItsStructsFieldsInOrder) {
  expectSchemaMatchesDeclaration<core::DetectorOptions>(
      "include/oneshot_calib/detection/board_detector.h", "DetectorOptions", {},
      {{"junction_model", {"include/oneshot_calib/detection/junction_model_refiner.h", "JunctionModelOptions"}},
       {"grid_consistency", {"include/oneshot_calib/detection/grid_consistency.h", "GridConsistencyOptions"}}});
  expectSchemaMatchesDeclaration<core::CalibrationOptions>(
      "include/oneshot_calib/calibration/calibration_problem.h", "CalibrationOptions", {"matching"});
  expectSchemaMatchesDeclaration<core::CalibrationOutputOptions>("include/oneshot_calib/io/calibration_outputs.h",
                                                                 "CalibrationOutputOptions");
  expectSchemaMatchesDeclaration<core::RectificationOptions>(
      "include/oneshot_calib/geometry/stereo_rectification.h", "RectificationOptions");
  expectSchemaMatchesDeclaration<core::RectifierOptions>("include/oneshot_calib/geometry/camera_rectifier.h",
                                                         "RectifierOptions");
  expectSchemaMatchesDeclaration<core::SensitivityOptions>(
      "include/oneshot_calib/refinement/sensitivity_analysis.h", "SensitivityOptions");
  expectSchemaMatchesDeclaration<core::SlurmOptions>("include/oneshot_calib/refinement/slurm_executor.h",
                                                     "SlurmOptions");
  expectSchemaMatchesDeclaration<core::GridSearchOptions>("include/oneshot_calib/refinement/grid_search.h",
                                                          "GridSearchOptions");
  expectSchemaMatchesDeclaration<core::CommandOdometryOptions>("include/oneshot_calib/refinement/command_odometry.h",
                                                               "CommandOdometryOptions");
  expectSchemaMatchesDeclaration<core::OdometryBackEndOptions>("include/oneshot_calib/odometry/odometry_back_end.h",
                                                               "OdometryBackEndOptions");
  expectSchemaMatchesDeclaration<core::OdometryFrontEndOptions>(
      "include/oneshot_calib/odometry/odometry_front_end.h", "OdometryFrontEndOptions");
}

TEST(OptionSchema, DocumentationTablesMatchTheSchemas) {
  const std::string docs = documentation();
  expectDocumented<core::DetectorOptions>(docs, "DetectorOptions");
  expectDocumented<core::CalibrationOptions>(docs, "CalibrationOptions");
  expectDocumented<core::CalibrationOutputOptions>(docs, "CalibrationOutputOptions");
  expectDocumented<core::RectificationOptions>(docs, "RectificationOptions");
  expectDocumented<core::RectifierOptions>(docs, "RectifierOptions");
  expectDocumented<core::SensitivityOptions>(docs, "SensitivityOptions");
  expectDocumented<core::SlurmOptions>(docs, "SlurmOptions");
  expectDocumented<core::GridSearchOptions>(docs, "GridSearchOptions");
  expectDocumented<core::CommandOdometryOptions>(docs, "CommandOdometryOptions");
  expectDocumented<core::OdometryBackEndOptions>(docs, "OdometryBackEndOptions");
  expectDocumented<core::OdometryFrontEndOptions>(docs, "OdometryFrontEndOptions");
}

TEST(OptionSchema, DefaultsAreInRange) {
  EXPECT_NO_THROW(core::checkOptions(core::DetectorOptions()));
  EXPECT_NO_THROW(core::checkOptions(core::CalibrationOptions()));
  EXPECT_NO_THROW(core::checkOptions(core::CalibrationOutputOptions()));
  EXPECT_NO_THROW(core::checkOptions(core::RectificationOptions()));
  EXPECT_NO_THROW(core::checkOptions(core::RectifierOptions()));
  EXPECT_NO_THROW(core::checkOptions(core::OdometryBackEndOptions()));
  EXPECT_NO_THROW(core::checkOptions(core::OdometryFrontEndOptions()));
}

TEST(OptionSchema, SetsFieldsOfEveryTypeFromText) {
  core::CalibrationOptions calibration;
  EXPECT_EQ(core::setOptions(calibration, {{"square_m", "0.06"},
                                           {"robust_loss", "huber"},
                                           {"use_corner_covariances", "false"},
                                           {"max_iterations", "50"},
                                           {"fixed", "fx0=975.5,cy1=180,cx2=600.5,baseline_m=0.54"},
                                           {"not_an_option", "1"}}),
            5);
  EXPECT_DOUBLE_EQ(calibration.square_m, 0.06);
  EXPECT_EQ(calibration.robust_loss, core::RobustLoss::huber);
  EXPECT_FALSE(calibration.use_corner_covariances);
  EXPECT_EQ(calibration.max_iterations, 50);
  EXPECT_DOUBLE_EQ(calibration.fixed.left.value(core::Intrinsic::fx), 975.5);
  EXPECT_DOUBLE_EQ(calibration.fixed.right.value(core::Intrinsic::cy), 180.0);
  EXPECT_DOUBLE_EQ(calibration.fixed.camera(2).value(core::Intrinsic::cx), 600.5);  // camera 02
  EXPECT_EQ(calibration.fixed.left.count() + calibration.fixed.right.count(), 2);
  EXPECT_EQ(calibration.fixed.colour[1].count(), 0);
  EXPECT_DOUBLE_EQ(*calibration.fixed.baseline_m, 0.54);
  EXPECT_EQ(core::optionText(calibration.fixed), "fx0=975.5,cy1=180,cx2=600.5,baseline_m=0.54");

  core::CalibrationOutputOptions output;
  core::setOptions(output, {{"size_rect_px", "1241x376"}, {"left_camera_name", "cam0"}});
  EXPECT_EQ(output.size_rect_px, cv::Size(1241, 376));
  EXPECT_EQ(output.left_camera_name, "cam0");

  core::RectifierOptions rectifier;
  core::setOptions(rectifier, {{"interpolation", "lanczos"}});
  EXPECT_EQ(rectifier.interpolation, cv::INTER_LANCZOS4);
  EXPECT_EQ(core::optionDocs(rectifier).front().default_text, "lanczos");
}

TEST(OptionSchema, RejectsBadTextAndOutOfRangeValuesNamingOptionValueAndRange) {
  core::DetectorOptions detector;
  const auto message = [&detector](const std::string& name, const std::string& text) {
    try {
      core::setOptions(detector, {{name, text}});
    } catch (const core::InvalidInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("gaussian_sigma_px", "20"), "option gaussian_sigma_px = 20 is out of its range [0.1, 10] px");
  EXPECT_EQ(message("min_rows", "1"), "option min_rows = 1 is out of its range [2, 1000] inner corners");
  EXPECT_EQ(message("min_rows", "3.5"), "option min_rows: '3.5' is not an integer");
  EXPECT_EQ(message("fit_curvature", "yes"), "option fit_curvature: 'yes' is not true or false");
  EXPECT_EQ(message("gaussian_sigma_px", "nan"), "option gaussian_sigma_px = nan is out of its range [0.1, 10] px");
  EXPECT_EQ(detector.gaussian_sigma_px, core::DetectorOptions().gaussian_sigma_px);

  core::CalibrationOptions calibration;
  EXPECT_THROW(core::setOptions(calibration, {{"robust_loss", "tukey"}}), core::InvalidInputError);
  EXPECT_THROW(core::setOptions(calibration, {{"fixed", "fx4=1"}}), core::InvalidInputError);
  EXPECT_THROW(core::setOptions(calibration, {{"fixed", "fx0"}}), core::InvalidInputError);
  core::CalibrationOutputOptions output;
  EXPECT_THROW(core::setOptions(output, {{"size_rect_px", "0x375"}}), core::InvalidInputError);
  EXPECT_THROW(core::setOptions(output, {{"size_rect_px", "1242"}}), core::InvalidInputError);
  calibration.square_m = -1.0;
  EXPECT_THROW(core::checkOptions(calibration), core::InvalidInputError);
}

TEST(OptionSchema, NumbersReadBackExactly) {
  for (const double value : {0.8, 0.0995, 1e-7, 3.0, 1234567.125, 0.1 + 0.2}) {
    double parsed = 0.0;
    ASSERT_TRUE(core::parseOptionText(core::optionText(value), &parsed)) << value;
    EXPECT_EQ(parsed, value);
  }
  EXPECT_EQ(core::optionText(8.0), "8");
  EXPECT_EQ(core::optionText(0.35), "0.35");
}

TEST(OptionSchema, ReadsFlatYamlFilesAndNamesBadOnes) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/options.yaml") << "# comment\nsquare_m: 0.06\nmax_iterations: 20\nrobust_loss: cauchy\n"
                                          "fixed: \"fx0=975\"\nuse_corner_covariances: false\n";
  const std::map<std::string, std::string> values = core::readOptionFile(dir + "/options.yaml");
  core::CalibrationOptions options;
  EXPECT_EQ(core::setOptions(options, values), 5);
  EXPECT_DOUBLE_EQ(options.square_m, 0.06);
  EXPECT_EQ(options.max_iterations, 20);
  EXPECT_EQ(options.robust_loss, core::RobustLoss::cauchy);
  EXPECT_TRUE(options.fixed.left.isFixed(core::Intrinsic::fx));
  EXPECT_FALSE(options.use_corner_covariances);

  EXPECT_THROW(core::readOptionFile(dir + "/missing.yaml"), core::IoError);
  std::ofstream(dir + "/list.yaml") << "min_rows: [1, 2]\n";
  EXPECT_THROW(core::readOptionFile(dir + "/list.yaml"), core::IoError);
}

// Numbers are the whole text (number_text.h), sizes bounded by their area, fixed values
// only those a calibration file can hold.
TEST(OptionSchema, RejectsTrailingGarbageHugeSizesAndImpossibleFixedValues) {
  core::DetectorOptions detector;
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"min_rows", "12abc"}, {"min_rows", " 12"}, {"min_rows", "99999999999"}, {"gaussian_sigma_px", "1.5x"},
           {"gaussian_sigma_px", "0x1p0"}, {"gaussian_sigma_px", " 1"}, {"gaussian_sigma_px", "1 "}}) {
    EXPECT_THROW(core::setOptions(detector, {{name, text}}), core::InvalidInputError) << name << " '" << text << "'";
  }
  core::CalibrationOutputOptions output;
  for (const std::string text : {"640x480junk", "640x 480", " 640x480", "640x480x3", "99999999999x1", "x480", "640x"}) {
    EXPECT_THROW(core::setOptions(output, {{"size_rect_px", text}}), core::InvalidInputError) << text;
  }
  try {
    core::setOptions(output, {{"size_rect_px", "2147483647x2147483647"}});
    ADD_FAILURE() << "accepted";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("size_rect_px"), std::string::npos) << e.what();
  }
  EXPECT_THROW(core::setOptions(output, {{"size_rect_px", "20000x20000"}}), core::InvalidInputError);  // 4e8 px
  EXPECT_EQ(core::setOptions(output, {{"size_rect_px", "16384x16384"}}), 1);

  core::CalibrationOptions calibration;
  for (const std::string text : {"fx0=-980", "fx0=0", "fy1=nan", "cx0=inf", "k10=1e6", "p20=nan", "baseline_m=0",
                                 "baseline_m=-0.5", "fx0=980,fx1=-1", "fx0=980abc"}) {
    EXPECT_THROW(core::setOptions(calibration, {{"fixed", text}}), core::InvalidInputError) << text;
  }
  try {
    core::setOptions(calibration, {{"fixed", "fx0=-980"}});
  } catch (const core::InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()), "option fixed: fx0 = -980 must be positive and finite");
  }
  EXPECT_EQ(core::setOptions(calibration, {{"fixed", "fx0=980,cx1=-3,k31=-0.5,baseline_m=0.54"}}), 1);
}
