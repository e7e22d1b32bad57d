// CameraSynchronizer (ros/camera_synchronizer.h) with four inputs fed by hand, no
// master: exact time groups equal stamps and reports a message whose stamp another
// input lacks, approximate time groups the closest stamps, a jump back in time loses no
// group, and an input count outside 2..4 is refused.
#include <gtest/gtest.h>

#include <vector>

#include <sensor_msgs/Image.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/camera_synchronizer.h"

namespace oneshot_calib {
namespace {

using Image = sensor_msgs::Image;
using Group = std::vector<double>;  // the stamps of one group, in input order

sensor_msgs::ImageConstPtr image(double stamp_s) {
  auto msg = boost::make_shared<Image>();
  msg->header.stamp = ros::Time(stamp_s);
  return msg;
}

struct Outcome {
  std::vector<Group> groups;
  std::vector<int> dropped_inputs;
  int jumps = 0;
};

/// Four inputs; message k of input i is stamped stamps[k] + offsets_s[i], the inputs
/// fed in turn (input i's message k after input i - 1's).
Outcome feed(const StereoSyncOptions& options, const std::vector<double>& stamps, const std::vector<double>& offsets_s,
             int skipped_input = -1, int skipped_message = -1) {
  ros::Time::init();  // the signal's callback helpers stamp events with the wall clock
  Outcome outcome;
  CameraSynchronizer<Image> sync(
      4, options,
      [&](const std::vector<sensor_msgs::ImageConstPtr>& msgs) {
        Group group;
        for (const auto& msg : msgs) group.push_back(msg->header.stamp.toSec());
        outcome.groups.push_back(group);
      },
      [&](const sensor_msgs::ImageConstPtr&, int input) { outcome.dropped_inputs.push_back(input); });
  for (size_t k = 0; k < stamps.size(); ++k)
    for (int i = 0; i < 4; ++i)
      if (!(i == skipped_input && static_cast<int>(k) == skipped_message)) sync.add(image(stamps[k] + offsets_s[i]), i);
  outcome.jumps = sync.timeJumps();
  return outcome;
}

TEST(CameraSynchronizer, ExactTimeGroupsFourEqualStampsAndReportsAnIncompleteStamp) {
  StereoSyncOptions options;
  options.queue_size = 2;
  const Outcome all = feed(options, {1, 2, 3, 4, 5}, {0, 0, 0, 0});
  ASSERT_EQ(all.groups.size(), 5u);
  EXPECT_EQ(all.groups[2], Group({3, 3, 3, 3}));
  EXPECT_TRUE(all.dropped_inputs.empty());

  // Camera 02's second message is missing: stamp 2 is never complete, the others are.
  const Outcome missing = feed(options, {1, 2, 3, 4, 5}, {0, 0, 0, 0}, 2, 1);
  ASSERT_EQ(missing.groups.size(), 4u);
  EXPECT_EQ(missing.groups[1], Group({3, 3, 3, 3}));
  ASSERT_FALSE(missing.dropped_inputs.empty()) << "the incomplete stamp is reported";
  for (const int input : missing.dropped_inputs) EXPECT_NE(input, 2);
}

TEST(CameraSynchronizer, ApproximateTimeGroupsTheClosestStampsWithinTheMaximumInterval) {
  StereoSyncOptions options;
  options.approximate_sync = true;
  const std::vector<double> offsets_s = {0.0, 0.01, 0.02, 0.03};
  const Outcome unlimited = feed(options, {1, 2, 3, 4, 5, 6}, offsets_s);
  ASSERT_GE(unlimited.groups.size(), 4u);
  for (const Group& group : unlimited.groups)
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(group[i] - group[0], offsets_s[i], 1e-6);
  options.max_interval_s = 0.02;
  EXPECT_TRUE(feed(options, {1, 2, 3, 4, 5, 6}, offsets_s).groups.empty()) << "groups spanning 30 ms";
}

TEST(CameraSynchronizer, GroupsEveryFrameAcrossAJumpBackInTime) {
  for (const bool approximate : {false, true}) {
    StereoSyncOptions options;
    options.approximate_sync = approximate;
    const Outcome looped = feed(options, {1, 2, 3, 1, 2, 3}, {0, 0, 0, 0});
    EXPECT_EQ(looped.jumps, 4) << "approximate " << approximate;
    EXPECT_TRUE(looped.dropped_inputs.empty()) << "approximate " << approximate;
    // Approximate time holds the newest group back until a later message shows it is the closest.
    ASSERT_GE(looped.groups.size(), approximate ? 5u : 6u) << "approximate " << approximate;
    EXPECT_EQ(looped.groups[2], Group({3, 3, 3, 3})) << "the first pass's last frame";
    EXPECT_EQ(looped.groups[3], Group({1, 1, 1, 1})) << "the second pass's first frame";
  }
}

TEST(CameraSynchronizer, RefusesInputCountsOutsideTwoToFour) {
  const auto nothing = [](const std::vector<sensor_msgs::ImageConstPtr>&) {};
  const auto no_drop = [](const sensor_msgs::ImageConstPtr&, int) {};
  EXPECT_THROW(CameraSynchronizer<Image>(1, StereoSyncOptions(), nothing, no_drop), core::InvalidInputError);
  EXPECT_THROW(CameraSynchronizer<Image>(5, StereoSyncOptions(), nothing, no_drop), core::InvalidInputError);
  EXPECT_NO_THROW(CameraSynchronizer<Image>(3, StereoSyncOptions(), nothing, no_drop));
}

}  // namespace
}  // namespace oneshot_calib
