#include "oneshot_calib/odometry/track_converter.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

bool sameMatrix(const Eigen::Matrix<double, 3, 4>& a, const Eigen::Matrix<double, 3, 4>& b) {
  return (a - b).cwiseAbs().maxCoeff() <= 1e-9 * std::max(1.0, a.cwiseAbs().maxCoeff());
}

}  // namespace

bool tracksMatchRectification(const TrackSet& tracks, const StereoRectification& rectification) {
  return tracks.size_rect_px == rectification.size_rect_px && sameMatrix(tracks.P_rect_00, rectification.P_rect_00) &&
         sameMatrix(tracks.P_rect_01, rectification.P_rect_01);
}

TrackConverter::TrackConverter(const StereoCalibration& reference, const StereoCalibration& candidate)
    : candidate_(candidate.rectification),
      reference_(reference.rectification),
      left_(RectifiedCamera::fromCalibration(reference, CameraId::kLeft),
            RectifiedCamera::fromCalibration(candidate, CameraId::kLeft)),
      right_(RectifiedCamera::fromCalibration(reference, CameraId::kRight),
             RectifiedCamera::fromCalibration(candidate, CameraId::kRight)) {}

TrackSet TrackConverter::convert(const TrackSet& tracks) const {
  if (!tracksMatchRectification(tracks, reference_)) {
    throw InvalidInputError("the tracks were matched under another rectification than the reference calibration's");
  }
  TrackSet converted;
  converted.size_rect_px = candidate_.size_rect_px;
  converted.P_rect_00 = candidate_.P_rect_00;
  converted.P_rect_01 = candidate_.P_rect_01;
  converted.frames.resize(tracks.frames.size());
  for (size_t k = 0; k < tracks.frames.size(); ++k) {
    TrackedFrame& out = converted.frames[k];
    out.reserve(tracks.frames[k].size());
    for (const StereoObservation& o : tracks.frames[k]) {
      Eigen::Vector2d left, right;
      if (!left_.convert({o.u_left_px, o.v_left_px}, PixelSpace::kRectifiedA, PixelSpace::kRectifiedB, &left) ||
          !right_.convert({o.u_right_px, o.v_right_px}, PixelSpace::kRectifiedA, PixelSpace::kRectifiedB, &right)) {
        continue;
      }
      out.push_back({o.track_id, static_cast<float>(left.x()), static_cast<float>(left.y()),
                     static_cast<float>(right.x()), static_cast<float>(right.y())});
    }
  }
  return converted;
}

}  // namespace oneshot_calib::core
