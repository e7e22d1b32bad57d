#include "stereo_bag.h"

#include <stdexcept>

#include <cv_bridge/cv_bridge.h>
#include <rosbag/bag.h>
#include <sensor_msgs/image_encodings.h>

namespace oneshot_calib::tools {
namespace {

sensor_msgs::ImagePtr monoMessage(const cv::Mat& image, const char* frame_id, const ros::Time& stamp) {
  if (image.type() != CV_8UC1) throw std::runtime_error("stereo bag images must be CV_8UC1");
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = frame_id;
  return cv_bridge::CvImage(header, sensor_msgs::image_encodings::MONO8, image).toImageMsg();
}

}  // namespace

void writeStereoBag(const std::string& path, const cv::Mat& left, const cv::Mat& right,
                    const ros::Time& first_stamp, int frames, double period_s) {
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int k = 0; k < frames; ++k) {
      const ros::Time stamp = first_stamp + ros::Duration(k * period_s);
      bag.write(kLeftImageTopic, stamp, monoMessage(left, kLeftFrameId, stamp));
      bag.write(kRightImageTopic, stamp, monoMessage(right, kRightFrameId, stamp));
    }
    bag.close();
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot write bag " + path + ": " + e.what());
  }
}

}  // namespace oneshot_calib::tools
