#include "stereo_frame_source.h"

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/encoded_image.h"
#include "oneshot_calib/io/grey_image.h"

namespace oneshot_calib::tools {
namespace {

cv::Mat grey8(const cv::Mat& image, const std::string& name) {
  cv::Mat grey;
  try {
    grey = core::toGrey(image);
  } catch (const core::InvalidInputError& e) {
    throw core::IoError(name + ": " + e.what());
  }
  if (grey.depth() == CV_16U) grey.convertTo(grey, CV_8U, 1.0 / 256.0);
  return grey;
}

}  // namespace

StereoFrameSource::StereoFrameSource(std::vector<cv::Mat> left, std::vector<cv::Mat> right)
    : left_(std::move(left)), right_(std::move(right)) {
  if (left_.size() != right_.size()) {
    throw core::InvalidInputError(std::to_string(left_.size()) + " left images but " + std::to_string(right_.size()) +
                                  " right images");
  }
}

void StereoFrameSource::frame(int i, cv::Mat* left, cv::Mat* right) {
  const size_t k = static_cast<size_t>(i);
  const std::string left_name = files_.empty() ? "left image of frame " + std::to_string(i) : files_[k].left;
  const std::string right_name = files_.empty() ? "right image of frame " + std::to_string(i) : files_[k].right;
  *left = grey8(files_.empty() ? left_[k] : core::readImageFile(files_[k].left), left_name);
  *right = grey8(files_.empty() ? right_[k] : core::readImageFile(files_[k].right), right_name);
  if (i == 0) size_px_ = left->size();
  for (const auto& [image, name] : {std::pair<const cv::Mat*, const std::string*>{left, &left_name},
                                    std::pair<const cv::Mat*, const std::string*>{right, &right_name}}) {
    if (image->size() != size_px_) {
      throw core::IoError(*name + ": " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
                          " px, but frame 0 is " + std::to_string(size_px_.width) + "x" +
                          std::to_string(size_px_.height) + " px");
    }
  }
}

}  // namespace oneshot_calib::tools
