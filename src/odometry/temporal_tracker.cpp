#include "oneshot_calib/odometry/temporal_tracker.h"

#include <opencv2/video/tracking.hpp>

namespace oneshot_calib::core {

std::vector<cv::Mat> TemporalTracker::pyramid(const cv::Mat& image) const {
  std::vector<cv::Mat> levels;
  const cv::Size window(options_.klt_window_px, options_.klt_window_px);
  cv::buildOpticalFlowPyramid(image, levels, window, options_.klt_levels);
  return levels;
}

void TemporalTracker::track(const std::vector<cv::Mat>& previous_pyramid, const std::vector<cv::Mat>& next_pyramid,
                            const std::vector<cv::Point2f>& previous, std::vector<cv::Point2f>* next,
                            std::vector<bool>* found) const {
  next->clear();
  found->assign(previous.size(), false);
  if (previous.empty()) return;
  const cv::Size window(options_.klt_window_px, options_.klt_window_px);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  std::vector<unsigned char> forward_ok, backward_ok;
  std::vector<float> errors;
  std::vector<cv::Point2f> back;
  cv::calcOpticalFlowPyrLK(previous_pyramid, next_pyramid, previous, *next, forward_ok, errors, window,
                           options_.klt_levels, criteria);
  cv::calcOpticalFlowPyrLK(next_pyramid, previous_pyramid, *next, back, backward_ok, errors, window,
                           options_.klt_levels, criteria);
  const cv::Size size = next_pyramid.front().size();
  const float max2 = static_cast<float>(options_.max_forward_backward_px * options_.max_forward_backward_px);
  for (size_t i = 0; i < previous.size(); ++i) {
    const cv::Point2f& p = (*next)[i];
    const cv::Point2f d = back[i] - previous[i];
    (*found)[i] = forward_ok[i] != 0 && backward_ok[i] != 0 && d.dot(d) <= max2 && p.x >= 0.0f && p.y >= 0.0f &&
                  p.x <= size.width - 1.0f && p.y <= size.height - 1.0f;
  }
}

}  // namespace oneshot_calib::core
