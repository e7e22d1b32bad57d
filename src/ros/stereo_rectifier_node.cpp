#include "oneshot_calib/ros/stereo_rectifier_node.h"

#include <boost/make_shared.hpp>
#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/camera_info_yaml.h"
#include "oneshot_calib/io/stereo_calibration_file.h"
#include "oneshot_calib/geometry/rectification_options_schema.h"
#include "oneshot_calib/ros/camera_info_conversions.h"
#include "oneshot_calib/ros/node_options_schema.h"
#include "oneshot_calib/ros/option_parameters.h"

namespace oneshot_calib {
namespace {

bool sameCalibration(const sensor_msgs::CameraInfo& a, const sensor_msgs::CameraInfo& b) {
  return a.width == b.width && a.height == b.height && a.distortion_model == b.distortion_model && a.D == b.D &&
         a.K == b.K && a.R == b.R && a.P == b.P && a.binning_x == b.binning_x && a.binning_y == b.binning_y &&
         a.roi == b.roi;
}

}  // namespace

void StereoRectifierNode::readParameters() {
  readOptionParameters(private_nh_, &options_);
  readOptionParameters(private_nh_, &node_options_);
  readOptionParameters(private_nh_, &sync_options_);
  const cv::Size& size = node_options_.size_rect_px;
  const std::string size_text = core::optionText(size);
  if ((size.width == 0) != (size.height == 0)) {
    throw core::InvalidInputError("~size_rect_px: " + size_text + " must be positive on both sides, or 0x0");
  }
  if (static_cast<double>(size.width) * size.height > options_.max_image_pixels) {
    throw core::InvalidInputError("~size_rect_px: " + size_text + " has more than ~max_image_pixels = " +
                                  core::optionText(options_.max_image_pixels) + " pixels");
  }
  if (!node_options_.input_calibration.empty())
    input_calibration_ = core::readStereoCalibration(node_options_.input_calibration);
}

StereoRectifierNode::StereoRectifierNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), private_nh_(private_nh), transport_(nh), hints_("raw", ros::TransportHints(), private_nh) {
  readParameters();
  sync_ = std::make_unique<StereoSynchronizer<sensor_msgs::Image>>(
      left_.image_sub, right_.image_sub, sync_options_,
      [this](const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right) {
        guard_.run("images", [&] { onPair(left, right); });
      },
      [](const sensor_msgs::ImageConstPtr& msg, core::CameraId camera) {
        ROS_WARN_THROTTLE(5.0, "stereo_rectifier: %s image at %.6f has no %s image of the same stamp; dropped",
                          core::cameraName(camera), msg->header.stamp.toSec(),
                          core::cameraName(core::otherCamera(camera)));
      });
  setUpCamera(left_, core::CameraId::kLeft);
  setUpCamera(right_, core::CameraId::kRight);
  if (!node_options_.calibration_file.empty()) {
    const core::StereoCalibration calibration = core::readStereoCalibration(node_options_.calibration_file);
    setCalibration(left_, core::RectifiedCamera::fromCalibration(calibration, core::CameraId::kLeft));
    setCalibration(right_, core::RectifiedCamera::fromCalibration(calibration, core::CameraId::kRight));
    ROS_INFO("stereo_rectifier: calibration from %s", node_options_.calibration_file.c_str());
  } else {
    for (Camera* camera : {&left_, &right_}) {
      camera->info_sub = nh_.subscribe<sensor_msgs::CameraInfo>(
          camera->name + "/camera_info", 1, [this, camera](const sensor_msgs::CameraInfoConstPtr& msg) {
            guard_.run("camera_info", [&] { onCameraInfo(*camera, msg); });
          });
    }
  }
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<StereoRectifierConfig>>(private_nh_);
  reconfigure_->setCallback(
      [this](const StereoRectifierConfig& config, uint32_t level) { onReconfigure(config, level); });
}

void StereoRectifierNode::setUpCamera(Camera& camera, core::CameraId side) {
  camera.side = side;
  camera.name = core::cameraName(side);
  const auto image_status = [this](const image_transport::SingleSubscriberPublisher&) { updateSubscriptions(); };
  const auto info_status = [this](const ros::SingleSubscriberPublisher&) { updateSubscriptions(); };
  camera.rect_pub =
      transport_.advertiseCamera(camera.name + "/rect/image", 1, image_status, image_status, info_status, info_status);
  if (node_options_.row_lines_px > 0) {
    camera.lines_pub = transport_.advertise(camera.name + "/rect/image_lines", 1, image_status, image_status);
  }
}

void StereoRectifierNode::updateSubscriptions() {
  bool wanted = false;
  for (const Camera* camera : {&left_, &right_}) {
    wanted = wanted || camera->rect_pub.getNumSubscribers() > 0 ||
             (camera->lines_pub && camera->lines_pub.getNumSubscribers() > 0);
  }
  const std::lock_guard<std::mutex> lock(subscription_mutex_);
  if (wanted == subscribed_) return;
  for (Camera* camera : {&left_, &right_}) {
    if (wanted) {
      camera->image_sub.subscribe(transport_, camera->name + "/image_raw", static_cast<uint32_t>(sync_options_.queue_size),
                                  hints_);
    } else {
      camera->image_sub.unsubscribe();
    }
  }
  subscribed_ = wanted;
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

StereoRectifierNode::Calibration StereoRectifierNode::makeCalibration(const Camera& camera,
                                                                      const core::RectifiedCamera& calibrated) const {
  const core::RectifiedCamera target =
      node_options_.size_rect_px.area() > 0
          ? core::RectifiedCamera(calibrated.raw(), calibrated.R_rect(), calibrated.P_rect(), node_options_.size_rect_px)
          : calibrated;
  std::shared_ptr<const core::CameraRectifier> rectifier =
      input_calibration_
          ? std::make_shared<const core::CameraRectifier>(
                core::RectifiedCamera::fromCalibration(*input_calibration_, camera.side), target, options_)
          : std::make_shared<const core::CameraRectifier>(target, options_);
  return {target, std::move(rectifier), toMsg(core::rectifiedCameraInfo(target, camera.name))};
}

void StereoRectifierNode::setCalibration(Camera& camera, const core::RectifiedCamera& target) {
  const std::lock_guard<std::mutex> lock(mutex_);
  camera.calibration = makeCalibration(camera, target);
}

void StereoRectifierNode::onReconfigure(const StereoRectifierConfig& config, uint32_t) {
  try {
    core::RectifierOptions requested;
    core::setOptions(requested, {{"interpolation", config.interpolation}});
    const int interpolation = requested.interpolation;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (interpolation == options_.interpolation) return;
    options_.interpolation = interpolation;
    for (Camera* camera : {&left_, &right_}) {
      if (camera->calibration) camera->calibration = makeCalibration(*camera, camera->calibration->target);
    }
    ROS_INFO("stereo_rectifier: interpolation %s", config.interpolation.c_str());
  } catch (const std::exception& e) {
    ROS_ERROR("stereo_rectifier: reconfiguration rejected: %s", e.what());
  }
}

void StereoRectifierNode::onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right) {
  rectify(left_, left);
  rectify(right_, right);
}

void StereoRectifierNode::rectify(Camera& camera, const sensor_msgs::ImageConstPtr& msg) {
  std::optional<Calibration> calibration;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    calibration = camera.calibration;
  }
  if (!calibration) {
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
    calibration->rectifier->rectify(image->image, &rectified);
  } catch (const cv_bridge::Exception& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s image: %s", camera.name.c_str(), e.what());
    return;
  } catch (const core::InvalidInputError& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s %s", camera.name.c_str(), e.what());
    return;
  }
  const cv_bridge::CvImageConstPtr rectified_image =
      boost::make_shared<const cv_bridge::CvImage>(msg->header, msg->encoding, rectified);
  const boost::shared_ptr<sensor_msgs::CameraInfo> info =
      boost::make_shared<sensor_msgs::CameraInfo>(calibration->rect_info);
  info->header = msg->header;
  camera.rect_pub.publish(sensor_msgs::ImageConstPtr(rectified_image->toImageMsg()),
                          sensor_msgs::CameraInfoConstPtr(info));
  if (camera.lines_pub && camera.lines_pub.getNumSubscribers() > 0) publishRowLines(camera, rectified_image);
}

void StereoRectifierNode::publishRowLines(Camera& camera, const cv_bridge::CvImageConstPtr& rectified) {
  cv_bridge::CvImagePtr lines;
  try {
    lines = cv_bridge::cvtColor(rectified, sensor_msgs::image_encodings::BGR8);
  } catch (const cv_bridge::Exception& e) {
    ROS_ERROR_THROTTLE(5.0, "stereo_rectifier: %s rect/image_lines: %s", camera.name.c_str(), e.what());
    return;
  }
  for (int row = 0; row < lines->image.rows; row += node_options_.row_lines_px) {
    cv::line(lines->image, cv::Point(0, row), cv::Point(lines->image.cols - 1, row), cv::Scalar(0, 255, 0), 1);
  }
  camera.lines_pub.publish(lines->toImageMsg());
}

}  // namespace oneshot_calib
