/// gtest node for board_detector.test: publishes drawn checkerboards on /test/image
/// and checks what board_detector_node answers on /boards and /image_annotated.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <opencv2/imgproc.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include "support/drawn_checkerboard.h"
#include "oneshot_calib/BoardDetections.h"
#include "reconfigure.h"

namespace enc = sensor_msgs::image_encodings;
using oneshot_calib::BoardDetections;

namespace {

constexpr int kRows = 5, kCols = 7;
constexpr double kTimeoutS = 20.0;

const oneshot_calib::test::DrawnCheckerboard& board() {
  static const auto drawn =
      oneshot_calib::test::drawCheckerboard(cv::Size(320, 240), cv::Point(70, 60), kRows, kCols, 20, 0.8);
  return drawn;
}

/// The drawn board in `encoding` (a grey scene: its Bayer mosaic is the grey image).
sensor_msgs::ImagePtr boardImage(const std::string& encoding, ros::Time stamp) {
  cv::Mat image;
  const cv::Mat& grey = board().image;
  if (encoding == enc::MONO8 || encoding == enc::BAYER_RGGB8 || encoding == enc::BAYER_GRBG8) {
    image = grey;
  } else if (encoding == enc::MONO16) {
    grey.convertTo(image, CV_16U, 256.0);
  } else if (encoding == enc::BGR8 || encoding == enc::RGB8) {
    cv::cvtColor(grey, image, cv::COLOR_GRAY2BGR);
  } else if (encoding == enc::BGRA8 || encoding == enc::RGBA8) {
    cv::cvtColor(grey, image, cv::COLOR_GRAY2BGRA);
  } else if (encoding == enc::TYPE_32FC3) {
    cv::cvtColor(grey, image, cv::COLOR_GRAY2BGR);
    image.convertTo(image, CV_32FC3);
  } else if (encoding == enc::YUV422) {
    image = cv::Mat(grey.size(), CV_8UC2, cv::Scalar(128, 128));
  }
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = "camera";
  return cv_bridge::CvImage(header, encoding, image).toImageMsg();
}

class BoardDetectorNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    image_pub_ = nh_.advertise<sensor_msgs::Image>("/test/image", 10);
    boards_sub_ = nh_.subscribe("/boards", 10, &BoardDetectorNodeTest::onBoards, this);
    ASSERT_TRUE(waitFor([this] { return image_pub_.getNumSubscribers() > 0 && boards_sub_.getNumPublishers() > 0; }))
        << "board_detector_node did not connect";
  }

  template <typename Condition>
  bool waitFor(Condition done, double timeout_s = kTimeoutS) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }

  void onBoards(const oneshot_calib::BoardDetectionsConstPtr& msg) { received_.push_back(msg); }

  /// The detections answering the image with `stamp`, or null if none arrived in time.
  oneshot_calib::BoardDetectionsConstPtr answerTo(ros::Time stamp, double timeout_s = kTimeoutS) {
    oneshot_calib::BoardDetectionsConstPtr answer;
    waitFor(
        [&] {
          for (const auto& m : received_) {
            if (m->header.stamp == stamp) answer = m;
          }
          return answer != nullptr;
        },
        timeout_s);
    return answer;
  }

  /// Publishes the board in `encoding` and checks the answer is the drawn board.
  void expectBoardFound(const std::string& encoding, ros::Time stamp) {
    image_pub_.publish(boardImage(encoding, stamp));
    const auto answer = answerTo(stamp);
    ASSERT_TRUE(answer) << "no detections for the " << encoding << " image";
    EXPECT_EQ(answer->header.frame_id, "camera");
    EXPECT_EQ(answer->image_width, 320u);
    EXPECT_EQ(answer->image_height, 240u);
    EXPECT_GE(answer->detection_time_ms, 0.0);
    ASSERT_EQ(answer->boards.size(), 1u) << encoding;
    const oneshot_calib::Board& b = answer->boards[0];
    EXPECT_EQ(b.id, 0u);
    EXPECT_EQ(b.rows, static_cast<uint32_t>(kRows));
    EXPECT_EQ(b.cols, static_cast<uint32_t>(kCols));
    ASSERT_EQ(b.corners.size(), static_cast<size_t>(kRows * kCols));
    EXPECT_EQ(b.covariances.size(), static_cast<size_t>(3 * kRows * kCols));
    for (size_t i = 0; i < b.corners.size(); ++i) {
      const cv::Point2d& truth = board().truth.corners_px[i];
      EXPECT_NEAR(b.corners[i].x, truth.x, 0.1) << encoding << " corner " << i;
      EXPECT_NEAR(b.corners[i].y, truth.y, 0.1) << encoding << " corner " << i;
    }
  }

  ros::NodeHandle nh_;
  ros::Publisher image_pub_;
  ros::Subscriber boards_sub_;
  std::vector<oneshot_calib::BoardDetectionsConstPtr> received_;
};

TEST_F(BoardDetectorNodeTest, DetectionsCarryTheImageStamp) {
  expectBoardFound(enc::MONO8, ros::Time(1000, 250));
}

TEST_F(BoardDetectorNodeTest, ConvertsEverySupportedEncodingToGrey) {
  const std::vector<std::string> encodings = {enc::MONO16, enc::BGR8, enc::RGB8, enc::BGRA8,
                                              enc::RGBA8,  enc::BAYER_RGGB8, enc::BAYER_GRBG8};
  for (size_t i = 0; i < encodings.size(); ++i) expectBoardFound(encodings[i], ros::Time(2000 + i, 0));
}

TEST_F(BoardDetectorNodeTest, DropsBadImagesWithAWarningAndKeepsAnswering) {
  std::vector<rosgraph_msgs::LogConstPtr> logs;
  ros::Subscriber log_sub = nh_.subscribe<rosgraph_msgs::Log>(
      "/rosout", 100, [&](const rosgraph_msgs::LogConstPtr& msg) { logs.push_back(msg); });
  // Our own /rosout publisher and the node's.
  ASSERT_TRUE(waitFor([&] { return log_sub.getNumPublishers() >= 2; }));

  sensor_msgs::ImagePtr empty(new sensor_msgs::Image);
  empty->encoding = enc::MONO8;
  sensor_msgs::ImagePtr truncated = boardImage(enc::MONO8, ros::Time());
  truncated->data.resize(truncated->data.size() / 2);
  const std::vector<sensor_msgs::ImagePtr> bad = {boardImage(enc::TYPE_32FC3, ros::Time()),
                                                  boardImage(enc::YUV422, ros::Time()), empty, truncated};
  std::vector<ros::Time> bad_stamps;
  for (size_t i = 0; i < bad.size(); ++i) {
    bad[i]->header.stamp = ros::Time(3000 + i, 0);
    bad_stamps.push_back(bad[i]->header.stamp);
    image_pub_.publish(bad[i]);
    // Answered after the bad image (same connection, in order): the node lives on.
    expectBoardFound(enc::MONO8, ros::Time(3100 + i, 0));
  }
  for (const auto& m : received_) {
    for (const ros::Time& stamp : bad_stamps) EXPECT_NE(m->header.stamp, stamp) << "a bad image was answered";
  }
  // The first problem is warned about by name (later ones fall in the throttle period).
  EXPECT_TRUE(waitFor([&] {
    for (const auto& log : logs) {
      if (log->name == "/board_detector" && log->level == rosgraph_msgs::Log::WARN &&
          log->msg.find("unsupported encoding '32FC3'") != std::string::npos) {
        return true;
      }
    }
    return false;
  }, 5.0)) << "no warning naming the unsupported encoding";
}

/// dynamic_reconfigure: a smallest board larger than the drawn one leaves it out; the
/// default brings it back.
TEST_F(BoardDetectorNodeTest, ReconfigurationReplacesTheDetectorOptions) {
  using oneshot_calib::testing_support::intParameter;
  using oneshot_calib::testing_support::reconfigure;
  ASSERT_TRUE(reconfigure("/board_detector", intParameter("min_rows", kCols + 1)));
  const ros::Time stamp(5000, 0);
  image_pub_.publish(boardImage(enc::MONO8, stamp));
  const auto answer = answerTo(stamp);
  ASSERT_TRUE(answer) << "no detections after the reconfiguration";
  EXPECT_TRUE(answer->boards.empty()) << "min_rows " << kCols + 1 << " still finds the " << kRows << "x" << kCols
                                      << " board";
  ASSERT_TRUE(reconfigure("/board_detector", intParameter("min_rows", 3)));
  expectBoardFound(enc::MONO8, ros::Time(5001, 0));
}

TEST_F(BoardDetectorNodeTest, PublishesTheAnnotatedImageWhileSubscribed) {
  sensor_msgs::ImageConstPtr annotated;
  ros::Subscriber sub = nh_.subscribe<sensor_msgs::Image>(
      "/image_annotated", 1, [&](const sensor_msgs::ImageConstPtr& msg) { annotated = msg; });
  ASSERT_TRUE(waitFor([&] { return sub.getNumPublishers() > 0; }));
  const ros::Time stamp(4000, 0);
  // The node may see the subscription a little after we do: resend until it draws.
  for (int attempt = 0; attempt < 20 && !annotated; ++attempt) {
    image_pub_.publish(boardImage(enc::MONO8, stamp));
    waitFor([&] { return annotated != nullptr; }, 1.0);
  }
  ASSERT_TRUE(annotated) << "no image on /image_annotated";
  EXPECT_EQ(annotated->header.stamp, stamp);
  EXPECT_EQ(annotated->encoding, enc::BGR8);
  EXPECT_EQ(annotated->width, 320u);
  EXPECT_EQ(annotated->height, 240u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "board_detector_node_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
