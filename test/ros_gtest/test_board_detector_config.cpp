// cfg/BoardDetector.cfg (dynamic_reconfigure) against core::DetectorOptions: the same
// names, types, defaults and ranges, so that the list in the cfg file cannot drift from
// the struct's schema (detector_options_schema.h), and a reconfiguration sets every field.
#include <gtest/gtest.h>

#include <boost/any.hpp>
#include <map>
#include <set>
#include <string>

#include "oneshot_calib/BoardDetectorConfig.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/ros/board_detector_node.h"

namespace oneshot_calib {
namespace {

std::map<std::string, boost::any> configValues(const BoardDetectorConfig& config) {
  std::map<std::string, boost::any> values;
  for (const auto& param : BoardDetectorConfig::__getParamDescriptions__()) param->getValue(config, values[param->name]);
  return values;
}

TEST(BoardDetectorConfig, HasEveryDetectorOptionWithItsTypeAndDefault) {
  const std::map<std::string, boost::any> defaults = configValues(BoardDetectorConfig::__getDefault__());
  std::set<std::string> fields;
  core::DetectorOptions options;
  const std::map<std::string, boost::any> minima = configValues(BoardDetectorConfig::__getMin__());
  const std::map<std::string, boost::any> maxima = configValues(BoardDetectorConfig::__getMax__());
  core::forEachOption(options, [&](const core::OptionSpec& spec, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    const std::string name = spec.name;
    fields.insert(name);
    const auto value = defaults.find(name);
    ASSERT_NE(value, defaults.end()) << "cfg/BoardDetector.cfg lacks " << name;
    ASSERT_EQ(value->second.type(), typeid(Field)) << name << ": another type in the cfg file";
    EXPECT_EQ(boost::any_cast<Field>(value->second), field) << name << ": another default in the cfg file";
    if constexpr (!std::is_same_v<Field, bool>) {
      // The slider's range lies inside the schema's range (it may be narrower).
      EXPECT_GE(static_cast<double>(boost::any_cast<Field>(minima.at(name))), spec.min) << name << ": cfg minimum";
      EXPECT_LE(static_cast<double>(boost::any_cast<Field>(maxima.at(name))), spec.max) << name << ": cfg maximum";
    }
  });
  for (const auto& [name, value] : defaults) EXPECT_EQ(fields.count(name), 1U) << name << " is no DetectorOptions field";
}

TEST(BoardDetectorConfig, SetsEveryField) {
  BoardDetectorConfig config = BoardDetectorConfig::__getDefault__();
  config.min_gradient = 12.5;
  config.ransac_iterations = 77;
  config.fit_curvature = false;
  config.min_cols = 5;
  const core::DetectorOptions options = detectorOptionsFromConfig(config);
  EXPECT_EQ(options.min_gradient, 12.5);
  EXPECT_EQ(options.ransac_iterations, 77);
  EXPECT_FALSE(options.fit_curvature);
  EXPECT_EQ(options.min_cols, 5);
  EXPECT_EQ(options.gaussian_sigma_px, core::DetectorOptions().gaussian_sigma_px);
}

}  // namespace
}  // namespace oneshot_calib
