#pragma once
/// Which camera of a stereo pair: left = KITTI camera 00, right = camera 01.

namespace oneshot_calib::core {

enum class StereoSide { kLeft, kRight };

inline const char* toString(StereoSide side) { return side == StereoSide::kLeft ? "left" : "right"; }

}  // namespace oneshot_calib::core
