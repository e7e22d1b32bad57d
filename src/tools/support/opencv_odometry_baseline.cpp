#include "opencv_odometry_baseline.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "oneshot_calib/odometry/frame_pair_features.h"

namespace oneshot_calib::tools {

core::PoseSequence opencvOdometry(const core::TrackSet& tracks, double min_disparity_px) {
  const core::RectifiedStereoCamera camera = core::RectifiedStereoCamera::fromTracks(tracks);
  const cv::Matx33d K(camera.fx_px, 0.0, camera.cx_px, 0.0, camera.fy_px, camera.cy_px, 0.0, 0.0, 1.0);
  core::PoseSequence poses;
  if (tracks.frames.empty()) return poses;
  poses.push_back(Eigen::Matrix4d::Identity());
  Eigen::Matrix4d T_0_prev = Eigen::Matrix4d::Identity(), last_motion = Eigen::Matrix4d::Identity();
  core::FramePairFeatures pair;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t k = 1; k < tracks.frames.size(); ++k) {
    core::pairFrames(tracks.frames[k - 1], tracks.frames[k], camera, min_disparity_px, &pair);
    object.clear();
    image.clear();
    for (size_t i = 0; i < pair.next.size(); ++i) {
      object.emplace_back(pair.X_prev_m[i].x(), pair.X_prev_m[i].y(), pair.X_prev_m[i].z());
      image.emplace_back(pair.next[i].u_left_px, pair.next[i].v_left_px);
    }
    cv::Mat rvec, tvec;
    std::vector<int> inliers;
    if (object.size() >= 6 &&
        cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, 200, 1.5f, 0.999, inliers)) {
      cv::Mat R;
      cv::Rodrigues(rvec, R);
      Eigen::Matrix3d R_e;
      Eigen::Vector3d t_e;
      cv::cv2eigen(R, R_e);
      cv::cv2eigen(tvec, t_e);
      last_motion.setIdentity();
      last_motion.topLeftCorner<3, 3>() = R_e;
      last_motion.topRightCorner<3, 1>() = t_e;
    }
    T_0_prev = T_0_prev * last_motion.inverse();
    poses.push_back(T_0_prev);
  }
  return poses;
}

}  // namespace oneshot_calib::tools
