// rostest of stereo_rectifier_node: lazy, picks up a calibration that arrives
// after the images, keeps encodings, stamps and frame ids, drops images of the
// wrong size and keeps going, publishes the rectified camera (rect/image and
// rect/camera_info). A second rectifier (namespace stereo_approx) pairs images by
// approximate time, rectifies to ~size_rect_px and rejects binning.
#include <gtest/gtest.h>

#include <cv_bridge/cv_bridge.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <map>
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/geometry/camera_rectifier.h"
#include "oneshot_calib/geometry/stereo_rectification.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "reconfigure.h"
#include "spin_until.h"

namespace oneshot_calib {
namespace {

/// Everything the node published on one camera's outputs, by stamp.
struct Received {
  std::map<double, sensor_msgs::ImageConstPtr> images;
  std::map<double, sensor_msgs::CameraInfoConstPtr> infos;
};

class StereoRectifierNodeTest : public testing::Test {
 protected:
  void SetUp() override { setUpIn(""); }

  /// Subscribes to the outputs of the rectifier in namespace `ns` ("" for the test's own).
  void setUpIn(const std::string& ns) {
    const std::string prefix = ns.empty() ? "" : ns + "/";
    calibration_.rig = core::StereoRig::kitti_2011_09_26();
    // ROS rectifies to the raw size.
    calibration_.rectification = core::computeRectification(calibration_.rig, {cv::Size(1392, 512), 0.0});
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::LogConstPtr& msg) {
      if (msg->level == rosgraph_msgs::Log::ERROR) errors_.push_back(msg->msg);
    });
    for (const char* side : {"left", "right"}) {
      Received& received = received_[side];
      image_subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
          prefix + side + "/rect/image", 10,
          [&received](const sensor_msgs::ImageConstPtr& msg) { received.images[msg->header.stamp.toSec()] = msg; }));
      info_subs_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
          prefix + side + "/rect/camera_info", 10, [&received](const sensor_msgs::CameraInfoConstPtr& msg) {
            received.infos[msg->header.stamp.toSec()] = msg;
          }));
      image_pubs_[side] = nh_.advertise<sensor_msgs::Image>(prefix + side + "/image_raw", 10);
      info_pubs_[side] = nh_.advertise<sensor_msgs::CameraInfo>(prefix + side + "/camera_info", 1, true);
    }
  }

  /// Waits until `done` holds, spinning; false on timeout.
  template <typename F>
  bool waitFor(F done, double timeout_s = 10.0) {
    return testing_support::spinUntil(done, timeout_s);
  }

  void publishImage(const std::string& side, const cv::Mat& image, const std::string& encoding, double stamp_s) {
    std_msgs::Header header;
    header.stamp = ros::Time(stamp_s);
    header.frame_id = side + "_camera";
    image_pubs_[side].publish(cv_bridge::CvImage(header, encoding, image).toImageMsg());
  }

  /// The node subscribes to both raw images (it does while someone takes its outputs).
  bool waitForRawSubscriptions() {
    return waitFor([&] {
      return image_pubs_["left"].getNumSubscribers() > 0 && image_pubs_["right"].getNumSubscribers() > 0;
    });
  }

  /// A raw-size image of uniform noise.
  static cv::Mat noise(int type, uint64_t seed) {
    cv::Mat image(512, 1392, type);
    cv::RNG rng(seed);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    return image;
  }

  bool errorContains(const std::string& a, const std::string& b) const {
    for (const std::string& e : errors_) {
      if (e.find(a) != std::string::npos && e.find(b) != std::string::npos) return true;
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::Subscriber log_sub_;
  std::vector<std::string> errors_;  ///< ERROR messages on /rosout
  core::StereoCalibration calibration_;
  std::map<std::string, Received> received_;
  std::vector<ros::Subscriber> image_subs_, info_subs_;
  std::map<std::string, ros::Publisher> image_pubs_, info_pubs_;
};

TEST_F(StereoRectifierNodeTest, RectifiesOnceCalibratedAndSurvivesBadImages) {
  // Lazy: the node subscribes to the raw images because we subscribe its outputs.
  ASSERT_TRUE(waitForRawSubscriptions()) << "the node never subscribed to the raw images";
  const cv::Mat left = noise(CV_8UC1, 4), right = noise(CV_8UC3, 5);

  // No calibration yet: nothing comes out, the node says why.
  EXPECT_TRUE(waitFor([&] {
    publishImage("left", left, "mono8", 1.0);
    publishImage("right", right, "bgr8", 1.0);
    return errorContains("no left calibration", "left/camera_info");
  }));
  EXPECT_TRUE(received_["left"].images.empty());

  // The calibration arrives later, as the calibrator would latch it.
  for (const core::CameraId side : core::kStereoCameras) {
    sensor_msgs::CameraInfo info = toMsg(core::cameraInfoFromStereo(calibration_, side, core::cameraName(side)));
    info.header.frame_id = std::string(core::cameraName(side)) + "_camera";
    info_pubs_[core::cameraName(side)].publish(info);
  }
  // Repeat until the node has taken the calibration.
  ASSERT_TRUE(waitFor([&] {
    publishImage("left", left, "mono8", 2.0);
    publishImage("right", right, "bgr8", 2.0);
    return received_["left"].images.count(2.0) > 0 && received_["right"].images.count(2.0) > 0;
  }));

  // Wrong size: dropped with an error naming both sizes; good images still go through.
  EXPECT_TRUE(waitFor([&] {
    publishImage("left", cv::Mat(480, 640, CV_8UC1, cv::Scalar(7)), "mono8", 3.0);
    publishImage("right", right, "bgr8", 3.0);
    return errorContains("640x480", "1392x512");
  }));
  ASSERT_TRUE(waitFor([&] {
    publishImage("left", left, "mono8", 4.0);
    publishImage("right", right, "bgr8", 4.0);
    return received_["left"].images.count(4.0) > 0 && received_["left"].infos.count(4.0) > 0;
  }));
  EXPECT_EQ(received_["left"].images.count(3.0), 0U);

  for (const core::CameraId side : core::kStereoCameras) {
    const std::string name = core::cameraName(side);
    const double stamp = 4.0;
    ASSERT_TRUE(waitFor([&] { return received_[name].infos.count(stamp) > 0; })) << name;
    const sensor_msgs::Image& image = *received_[name].images.at(stamp);
    EXPECT_EQ(image.encoding, side == core::CameraId::kLeft ? "mono8" : "bgr8");
    EXPECT_EQ(image.header.frame_id, name + "_camera");
    EXPECT_EQ(image.width, 1392U);
    EXPECT_EQ(image.height, 512U);
    // The same pixels as the core rectifier gives.
    const core::CameraRectifier rectifier(core::RectifiedCamera::fromCalibration(calibration_, side));
    const cv::Mat expected = rectifier.rectify(side == core::CameraId::kLeft ? left : right);
    EXPECT_EQ(cv::norm(cv_bridge::toCvCopy(image)->image, expected, cv::NORM_INF), 0.0) << name;

    const sensor_msgs::CameraInfo& info = *received_[name].infos.at(stamp);
    EXPECT_EQ(info.header.frame_id, name + "_camera");
    EXPECT_EQ(info.width, 1392U);
    for (const double d : info.D) EXPECT_EQ(d, 0.0);
    const Eigen::Matrix<double, 3, 4>& P =
        side == core::CameraId::kLeft ? calibration_.rectification.P_rect_00 : calibration_.rectification.P_rect_01;
    for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(info.P[i], P(i / 4, i % 4)) << name << " P[" << i << "]";
    EXPECT_DOUBLE_EQ(info.K[0], P(0, 0));
    EXPECT_DOUBLE_EQ(info.R[0], 1.0);
  }

  // Lazy: with nobody listening the node lets go of the raw images.
  for (ros::Subscriber& sub : image_subs_) sub.shutdown();
  for (ros::Subscriber& sub : info_subs_) sub.shutdown();
  EXPECT_TRUE(waitFor([&] {
    return image_pubs_["left"].getNumSubscribers() == 0 && image_pubs_["right"].getNumSubscribers() == 0;
  })) << "the node kept its raw image subscriptions";
}

/// dynamic_reconfigure: interpolation nearest rebuilds the maps; the next pair comes
/// out as the core rectifier with nearest neighbours gives it.
TEST_F(StereoRectifierNodeTest, ReconfiguredInterpolationRebuildsTheMaps) {
  ASSERT_TRUE(waitForRawSubscriptions());
  for (const core::CameraId side : core::kStereoCameras) {
    info_pubs_[core::cameraName(side)].publish(toMsg(core::cameraInfoFromStereo(calibration_, side, core::cameraName(side))));
  }
  ASSERT_TRUE(testing_support::reconfigure("/stereo/rectifier",
                                           testing_support::stringParameter("interpolation", "nearest")));
  const cv::Mat left = noise(CV_8UC1, 8), right = noise(CV_8UC1, 9);
  ASSERT_TRUE(waitFor([&] {
    publishImage("left", left, "mono8", 30.0);
    publishImage("right", right, "mono8", 30.0);
    return received_["left"].images.count(30.0) > 0;
  }));
  core::RectifierOptions nearest;
  nearest.interpolation = cv::INTER_NEAREST;
  const core::RectifiedCamera camera = core::RectifiedCamera::fromCalibration(calibration_, core::CameraId::kLeft);
  const cv::Mat rectified = cv_bridge::toCvCopy(received_["left"].images.at(30.0))->image;
  EXPECT_EQ(cv::norm(rectified, core::CameraRectifier(camera, nearest).rectify(left), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(rectified, core::CameraRectifier(camera).rectify(left), cv::NORM_INF), 0.0);
}

/// The second rectifier, in namespace stereo_approx: ~approximate_sync, ~size_rect_px
/// 1242x375.
class StereoRectifierApproxTest : public StereoRectifierNodeTest {
 protected:
  void SetUp() override { setUpIn("/stereo_approx"); }

  /// Publishes the calibration as the calibrator does: P_rect for the rectified size
  /// inside a camera_info of the raw size; binning as given.
  void publishCalibration(uint32_t binning) {
    for (const core::CameraId side : core::kStereoCameras) {
      sensor_msgs::CameraInfo info = toMsg(core::cameraInfoFromStereo(calibration_, side, core::cameraName(side)));
      info.header.frame_id = std::string(core::cameraName(side)) + "_camera";
      info.binning_x = binning;
      info.binning_y = binning;
      info_pubs_[core::cameraName(side)].publish(info);
    }
  }
};

TEST_F(StereoRectifierApproxTest, PairsCloseStampsRectifiesToTheRectifiedSizeAndRejectsBinning) {
  calibration_.rectification = core::computeRectification(calibration_.rig, {cv::Size(1242, 375), 0.0});
  ASSERT_TRUE(waitForRawSubscriptions()) << "the node never subscribed to the raw images";
  const cv::Mat left = noise(CV_8UC1, 6), right = noise(CV_8UC1, 7);
  // The right image 4 ms after the left one, new stamps each time (approximate time
  // wants them in order).
  double stamp_s = 10.0;
  const auto publishPair = [&] {
    stamp_s += 1.0;
    publishImage("left", left, "mono8", stamp_s);
    publishImage("right", right, "mono8", stamp_s + 0.004);
  };

  // Binned camera_info: rejected, naming the binning; nothing comes out.
  publishCalibration(2);
  EXPECT_TRUE(waitFor([&] {
    publishPair();
    return errorContains("binning 2x2", "not supported");
  }));
  EXPECT_TRUE(received_["left"].images.empty());

  publishCalibration(0);
  std::map<std::string, double> pair_stamps;  ///< of one pair the node rectified
  ASSERT_TRUE(waitFor([&] {
    publishPair();
    for (const auto& [stamp, info] : received_["left"].infos) {
      const double right_stamp = stamp + 0.004;
      if (received_["left"].images.count(stamp) > 0 && received_["right"].images.count(right_stamp) > 0 &&
          received_["right"].infos.count(right_stamp) > 0) {
        pair_stamps = {{"left", stamp}, {"right", right_stamp}};
        return true;
      }
    }
    return false;
  })) << "no pair of rectified images 4 ms apart";

  for (const core::CameraId side : core::kStereoCameras) {
    const std::string name = core::cameraName(side);
    const sensor_msgs::Image& image = *received_[name].images.at(pair_stamps[name]);
    EXPECT_EQ(image.width, 1242U) << name;
    EXPECT_EQ(image.height, 375U) << name;
    const core::CameraRectifier rectifier(core::RectifiedCamera::fromCalibration(calibration_, side));
    const cv::Mat expected = rectifier.rectify(side == core::CameraId::kLeft ? left : right);
    EXPECT_EQ(cv::norm(cv_bridge::toCvCopy(image)->image, expected, cv::NORM_INF), 0.0) << name;

    // The camera_info of the rectified camera: its size, no distortion, K = P's block, R = I.
    const sensor_msgs::CameraInfo& info = *received_[name].infos.at(pair_stamps[name]);
    EXPECT_EQ(info.header.stamp, image.header.stamp) << name;
    EXPECT_EQ(info.width, 1242U) << name;
    EXPECT_EQ(info.height, 375U) << name;
    EXPECT_FALSE(info.D.empty()) << name;
    for (const double d : info.D) EXPECT_EQ(d, 0.0) << name;
    const Eigen::Matrix<double, 3, 4>& P =
        side == core::CameraId::kLeft ? calibration_.rectification.P_rect_00 : calibration_.rectification.P_rect_01;
    for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(info.P[i], P(i / 4, i % 4)) << name << " P[" << i << "]";
    for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(info.K[i], P(i / 3, i % 3)) << name << " K[" << i << "]";
    for (int i = 0; i < 9; ++i) EXPECT_EQ(info.R[i], i % 4 == 0 ? 1.0 : 0.0) << name << " R[" << i << "]";
  }
}

}  // namespace
}  // namespace oneshot_calib

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stereo_rectifier_test");
  return RUN_ALL_TESTS();
}
