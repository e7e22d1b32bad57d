// The nodes' own parameters (ros/node_options.h): each schema against its struct's
// declaration, README.md's tables against the schemas, defaults in range, and the
// values a parameter server gives read the way the tools' options are.
#include <gtest/gtest.h>

#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/node_options_schema.h"
#include "oneshot_calib/ros/option_parameters.h"
#include "support/option_schema_checks.h"

namespace oneshot_calib {
namespace {

using test::documentation;
using test::expectDocumented;
using test::expectSchemaMatchesDeclaration;

constexpr const char* kHeader = "include/oneshot_calib/ros/node_options.h";

TEST(NodeOptions, EverySchemaListsItsStructsFieldsInOrder) {
  expectSchemaMatchesDeclaration<StereoSyncOptions>(kHeader, "StereoSyncOptions");
  expectSchemaMatchesDeclaration<CalibratorNodeOptions>(kHeader, "CalibratorNodeOptions");
  expectSchemaMatchesDeclaration<RectifierNodeOptions>(kHeader, "RectifierNodeOptions");
  expectSchemaMatchesDeclaration<OdometryNodeOptions>(kHeader, "OdometryNodeOptions");
}

TEST(NodeOptions, TheReadmesTablesMatchTheSchemas) {
  const std::string docs = documentation();
  expectDocumented<StereoSyncOptions>(docs, "StereoSyncOptions");
  expectDocumented<CalibratorNodeOptions>(docs, "CalibratorNodeOptions");
  expectDocumented<RectifierNodeOptions>(docs, "RectifierNodeOptions");
  expectDocumented<OdometryNodeOptions>(docs, "OdometryNodeOptions");
}

TEST(NodeOptions, DefaultsAreInRange) {
  EXPECT_NO_THROW(core::checkOptions(StereoSyncOptions()));
  EXPECT_NO_THROW(core::checkOptions(CalibratorNodeOptions()));
  EXPECT_NO_THROW(core::checkOptions(RectifierNodeOptions()));
  EXPECT_NO_THROW(core::checkOptions(OdometryNodeOptions()));
}

TEST(NodeOptions, ParameterValuesAreParsedAndCheckedAgainstTheirRange) {
  StereoSyncOptions sync;
  XmlRpc::XmlRpcValue flag(true), gap(0.02), queue(0);
  core::setOptions(sync, {{"approximate_sync", parameterText("approximate_sync", flag)},
                          {"max_interval_s", parameterText("max_interval_s", gap)}});
  EXPECT_TRUE(sync.approximate_sync);
  EXPECT_DOUBLE_EQ(sync.max_interval_s, 0.02);
  try {
    core::setOptions(sync, {{"queue_size", parameterText("queue_size", queue)}});
    FAIL() << "queue_size 0 accepted";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("queue_size"), std::string::npos) << e.what();
  }

  RectifierNodeOptions rectifier;
  XmlRpc::XmlRpcValue size(std::string("1242x375")), lines(16);
  core::setOptions(rectifier, {{"size_rect_px", parameterText("size_rect_px", size)},
                               {"row_lines_px", parameterText("row_lines_px", lines)}});
  EXPECT_EQ(rectifier.size_rect_px, cv::Size(1242, 375));
  EXPECT_EQ(rectifier.row_lines_px, 16);
  EXPECT_THROW(core::setOptions(rectifier, {{"size_rect_px", "1242x-1"}}), core::InvalidInputError);

  CalibratorNodeOptions calibrator;
  EXPECT_THROW(core::setOptions(calibrator, {{"max_frames", "0"}}), core::InvalidInputError);
  core::setOptions(calibrator, {{"output_dir", "/tmp/calib"}, {"mono", "true"}});
  EXPECT_EQ(calibrator.output_dir, "/tmp/calib");
  EXPECT_TRUE(calibrator.mono);
}

}  // namespace
}  // namespace oneshot_calib
