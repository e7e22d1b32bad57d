#include "oneshot_calib/ros/stereo_rectifier_node.h"

#include <boost/make_shared.hpp>
#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "oneshot_calib/geometry/rectification_options_schema.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "oneshot_calib/ros/option_parameters.h"

namespace oneshot_calib {
namespace {

bool sameCalibration(const sensor_msgs::CameraInfo& a, const sensor_msgs::CameraInfo& b) {
  return a.width == b.width && a.height == b.height && a.distortion_model == b.distortion_model && a.D == b.D &&
         a.K == b.K && a.R == b.R && a.P == b.P;
}

}  // namespace

void StereoRectifierNode::readParameters() {
  readOptionParameters(private_nh_, &options_);
  row_lines_px_ = private_nh_.param<int>("row_lines_px", 0);
  const std::string input_file = private_nh_.param<std::string>("input_calibration", "");
  if (!input_file.empty()) input_calibration_ = core::readStereoCalibration(input_file);
  calibration_file_ = private_nh_.param<std::string>("calibration_file", "");
}

StereoRectifierNode::StereoRectifierNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), transport_(nh), hints_("raw", ros::TransportHints(), private_nh) {
  readParameters();
  setUpCamera(left_, core::StereoSide::kLeft);
  setUpCamera(right_, core::StereoSide::kRight);

  if (!calibration_file_.empty()) {
    const core::KittiCalibration calibration = core::readStereoCalibration(calibration_file_);
    setCalibration(left_, core::RectifiedCamera::fromCalibration(calibration, core::StereoSide::kLeft));
    setCalibration(right_, core::RectifiedCamera::fromCalibration(calibration, core::StereoSide::kRight));
    ROS_INFO("stereo_rectifier: calibration from %s", calibration_file_.c_str());
  } else {
    for (Camera* camera : {&left_, &right_}) {
      camera->info_sub = nh_.subscribe<sensor_msgs::CameraInfo>(
          camera->name + "/camera_info", 1,
          [this, camera](const sensor_msgs::CameraInfoConstPtr& msg) { onCameraInfo(*camera, msg); });
    }
  }
}

void StereoRectifierNode::setUpCamera(Camera& camera, core::StereoSide side) {
  camera.side = side;
  camera.name = core::toString(side);
  const auto image_status = [this, &camera](const image_transport::SingleSubscriberPublisher&) {
    updateSubscription(camera);
  };
  const auto info_status = [this, &camera](const ros::SingleSubscriberPublisher&) { updateSubscription(camera); };
  camera.image_pub = transport_.advertise(camera.name + "/image_rect", 1, image_status, image_status);
  camera.info_pub = nh_.advertise<sensor_msgs::CameraInfo>(camera.name + "/camera_info_rect", 1, info_status,
                                                           info_status);
  if (row_lines_px_ > 0) {
    camera.lines_pub = transport_.advertise(camera.name + "/image_rect_lines", 1, image_status, image_status);
  }
}

void StereoRectifierNode::updateSubscription(Camera& camera) {
  const bool wanted = camera.image_pub.getNumSubscribers() > 0 || camera.info_pub.getNumSubscribers() > 0 ||
                      (camera.lines_pub && camera.lines_pub.getNumSubscribers() > 0);
  if (wanted && !camera.image_sub) {
    camera.image_sub = transport_.subscribe(
        camera.name + "/image_raw", 2, [this, &camera](const sensor_msgs::ImageConstPtr& msg) { onImage(camera, msg); },
        ros::VoidPtr(), hints_);
  } else if (!wanted && camera.image_sub) {
    camera.image_sub.shutdown();
  }
}

void StereoRectifierNode::onCameraInfo(Camera& camera, const sensor_msgs::CameraInfoConstPtr& msg) {
  if (camera.last_info && sameCalibration(*camera.last_info, *msg)) return;
  try {
    setCalibration(camera, core::rectifiedCamera(fromMsg(*msg)));
    camera.last_info = *msg;
    ROS_INFO("stereo_rectifier: %s calibration from %s (%ux%u)", camera.name.c_str(),
             camera.info_sub.getTopic().c_str(), msg->width, msg->height);
  } catch (const core::Error& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: unusable %s camera_info: %s", camera.name.c_str(), e.what());
  }
}

void StereoRectifierNode::setCalibration(Camera& camera, const core::RectifiedCamera& target) {
  std::unique_ptr<core::CameraRectifier> rectifier =
      input_calibration_
          ? std::make_unique<core::CameraRectifier>(
                core::RectifiedCamera::fromCalibration(*input_calibration_, camera.side), target, options_)
          : std::make_unique<core::CameraRectifier>(target, options_);
  camera.rect_info = toMsg(core::rectifiedCameraInfo(target, camera.name));
  camera.rectifier = std::move(rectifier);
}

void StereoRectifierNode::onImage(Camera& camera, const sensor_msgs::ImageConstPtr& msg) {
  if (!camera.rectifier) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: no %s calibration yet (~calibration_file unset, nothing on %s)",
                       camera.name.c_str(), nh_.resolveName(camera.name + "/camera_info").c_str());
    return;
  }
  if (sensor_msgs::image_encodings::isBayer(msg->encoding)) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s image is Bayer (%s); debayer it first", camera.name.c_str(),
                       msg->encoding.c_str());
    return;
  }
  cv_bridge::CvImageConstPtr image;
  cv::Mat rectified;
  try {
    image = cv_bridge::toCvShare(msg);
    camera.rectifier->rectify(image->image, &rectified);
  } catch (const cv_bridge::Exception& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s image: %s", camera.name.c_str(), e.what());
    return;
  } catch (const core::InvalidInputError& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s %s", camera.name.c_str(), e.what());
    return;
  }
  const cv_bridge::CvImageConstPtr rectified_image =
      boost::make_shared<const cv_bridge::CvImage>(msg->header, msg->encoding, rectified);
  camera.image_pub.publish(rectified_image->toImageMsg());
  sensor_msgs::CameraInfo info = camera.rect_info;
  info.header = msg->header;
  camera.info_pub.publish(info);
  if (camera.lines_pub && camera.lines_pub.getNumSubscribers() > 0) publishRowLines(camera, rectified_image);
}

void StereoRectifierNode::publishRowLines(Camera& camera, const cv_bridge::CvImageConstPtr& rectified) {
  cv_bridge::CvImagePtr lines;
  try {
    lines = cv_bridge::cvtColor(rectified, sensor_msgs::image_encodings::BGR8);
  } catch (const cv_bridge::Exception& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s image_rect_lines: %s", camera.name.c_str(), e.what());
    return;
  }
  for (int row = 0; row < lines->image.rows; row += row_lines_px_) {
    cv::line(lines->image, cv::Point(0, row), cv::Point(lines->image.cols - 1, row), cv::Scalar(0, 255, 0), 1);
  }
  camera.lines_pub.publish(lines->toImageMsg());
}

}  // namespace oneshot_calib
