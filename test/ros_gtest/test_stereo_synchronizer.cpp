// StereoSynchronizer (ros/stereo_synchronizer.h) fed by hand through message_filters
// pass-throughs, no master: exact time pairs equal stamps and reports the others,
// approximate time pairs the closest stamps, and ~max_interval_s keeps it from pairing
// messages further apart.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include <message_filters/pass_through.h>
#include <sensor_msgs/Image.h>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/stereo_synchronizer.h"

namespace oneshot_calib {
namespace {

using Image = sensor_msgs::Image;

sensor_msgs::ImageConstPtr image(double stamp_s) {
  auto msg = boost::make_shared<Image>();
  msg->header.stamp = ros::Time(stamp_s);
  return msg;
}

/// The stamps of the pairs the synchronizer makes of left images at 1, 2, ... s and
/// right images `offset_s` later, and the number of dropped messages.
struct Outcome {
  std::vector<std::pair<double, double>> pairs;
  int dropped = 0;
};

Outcome feed(const StereoSyncOptions& options, double offset_s, int frames = 6) {
  ros::Time::init();  // the signal's callback helpers stamp events with the wall clock
  message_filters::PassThrough<Image> left, right;
  Outcome outcome;
  StereoSynchronizer<Image> sync(
      left, right, options,
      [&](const sensor_msgs::ImageConstPtr& l, const sensor_msgs::ImageConstPtr& r) {
        outcome.pairs.emplace_back(l->header.stamp.toSec(), r->header.stamp.toSec());
      },
      [&](const sensor_msgs::ImageConstPtr&, core::CameraId) { ++outcome.dropped; });
  for (int k = 1; k <= frames; ++k) {
    left.add(image(k));
    right.add(image(k + offset_s));
  }
  return outcome;
}

TEST(StereoSynchronizer, ExactTimePairsEqualStampsAndDropsTheOthers) {
  StereoSyncOptions options;
  options.queue_size = 2;
  const Outcome equal = feed(options, 0.0);
  ASSERT_EQ(equal.pairs.size(), 6u);
  EXPECT_EQ(equal.pairs[3], std::make_pair(4.0, 4.0));
  EXPECT_EQ(equal.dropped, 0);
  const Outcome shifted = feed(options, 0.05);
  EXPECT_TRUE(shifted.pairs.empty());
  EXPECT_GT(shifted.dropped, 0);
}

TEST(StereoSynchronizer, ApproximateTimePairsTheClosestStampsWithinTheMaximumInterval) {
  StereoSyncOptions options;
  options.approximate_sync = true;
  const Outcome unlimited = feed(options, 0.05);
  ASSERT_GE(unlimited.pairs.size(), 4u);
  for (const auto& [l, r] : unlimited.pairs) EXPECT_NEAR(r - l, 0.05, 1e-6);

  options.max_interval_s = 0.1;
  EXPECT_EQ(feed(options, 0.05).pairs.size(), unlimited.pairs.size());
  options.max_interval_s = 0.01;
  EXPECT_TRUE(feed(options, 0.05).pairs.empty()) << "pairs 50 ms apart with max_interval_s 0.01";
}

/// Two passes of a looped bag, stamps 1..5 s each, the right images one message behind
/// the left ones (L1 L2 R1 L3 R2 ...): at the wrap, L1 of the second pass comes before
/// R5 of the first.
std::vector<std::pair<double, double>> loopedBag(const StereoSyncOptions& options, int* dropped, int* jumps) {
  ros::Time::init();
  message_filters::PassThrough<Image> left, right;
  std::vector<std::pair<double, double>> pairs;
  StereoSynchronizer<Image> sync(
      left, right, options,
      [&](const sensor_msgs::ImageConstPtr& l, const sensor_msgs::ImageConstPtr& r) {
        pairs.emplace_back(l->header.stamp.toSec(), r->header.stamp.toSec());
      },
      [&](const sensor_msgs::ImageConstPtr&, core::CameraId) { ++*dropped; });
  std::vector<double> stamps;
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 1; k <= 5; ++k) stamps.push_back(k);
  for (size_t i = 0; i <= stamps.size(); ++i) {
    if (i < stamps.size()) left.add(image(stamps[i]));
    if (i > 0) right.add(image(stamps[i - 1]));
  }
  *jumps = sync.timeJumps();
  return pairs;
}

TEST(StereoSynchronizer, PairsEveryFrameAcrossAJumpBackInTime) {
  for (const bool approximate : {false, true}) {
    StereoSyncOptions options;
    options.approximate_sync = approximate;
    int dropped = 0, jumps = 0;
    const auto pairs = loopedBag(options, &dropped, &jumps);
    EXPECT_EQ(jumps, 2) << "approximate " << approximate;
    EXPECT_EQ(dropped, 0) << "approximate " << approximate;
    // Approximate time holds the newest pair back until a later message shows it is
    // the closest: the last frame of the second pass stays pending.
    ASSERT_GE(pairs.size(), approximate ? 9u : 10u) << "approximate " << approximate;
    for (const auto& [l, r] : pairs) EXPECT_EQ(l, r);
    EXPECT_EQ(pairs[4], std::make_pair(5.0, 5.0)) << "the first pass's last frame, paired after the jump";
    EXPECT_EQ(pairs[5], std::make_pair(1.0, 1.0)) << "the second pass's first frame";
  }
}

TEST(StereoSynchronizer, RejectsAnEmptyQueueAndANegativeInterval) {
  message_filters::PassThrough<Image> left, right;
  const auto nothing = [](const sensor_msgs::ImageConstPtr&, const sensor_msgs::ImageConstPtr&) {};
  const auto no_drop = [](const sensor_msgs::ImageConstPtr&, core::CameraId) {};
  StereoSyncOptions options;
  options.queue_size = 0;
  EXPECT_THROW(StereoSynchronizer<Image>(left, right, options, nothing, no_drop), core::InvalidInputError);
  options = StereoSyncOptions();
  options.approximate_sync = true;
  options.max_interval_s = -1.0;
  EXPECT_THROW(StereoSynchronizer<Image>(left, right, options, nothing, no_drop), core::InvalidInputError);
}

}  // namespace
}  // namespace oneshot_calib
