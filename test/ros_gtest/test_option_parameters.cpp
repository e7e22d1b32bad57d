// parameterText: the private parameters' values as the option schema's text, so that
// a node reads every option the way the tools and YAML files do (no master needed).
#include <gtest/gtest.h>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/option_parameters.h"

namespace core = oneshot_calib::core;

TEST(OptionParameters, EveryScalarTypeBecomesTheSchemasText) {
  XmlRpc::XmlRpcValue real(0.06), integer(40), flag(false), text(std::string("huber"));
  EXPECT_EQ(oneshot_calib::parameterText("square_m", real), "0.06");
  EXPECT_EQ(oneshot_calib::parameterText("max_iterations", integer), "40");
  EXPECT_EQ(oneshot_calib::parameterText("use_corner_covariances", flag), "false");
  EXPECT_EQ(oneshot_calib::parameterText("robust_loss", text), "huber");

  core::CalibrationOptions options;
  XmlRpc::XmlRpcValue whole_metres(1);  // an int where a double is expected
  core::setOptions(options, {{"square_m", oneshot_calib::parameterText("square_m", whole_metres)},
                             {"robust_loss", oneshot_calib::parameterText("robust_loss", text)}});
  EXPECT_DOUBLE_EQ(options.square_m, 1.0);
  EXPECT_EQ(options.robust_loss, core::RobustLoss::huber);
}

TEST(OptionParameters, ListsAreRejectedNamingTheParameter) {
  XmlRpc::XmlRpcValue list;
  list[0] = 1;
  list[1] = 2;
  try {
    oneshot_calib::parameterText("size_rect_px", list);
    FAIL() << "no error";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("~size_rect_px"), std::string::npos) << e.what();
  }
}
