#pragma once
/// Which camera of a rig: KITTI's camera number, left = camera 00, right = camera 01
/// (room for KITTI's colour cameras 02 and 03). The one "which camera" type of the
/// package; the names "left" / "right" appear only at user-facing boundaries (file
/// keys, topics, command-line options), written by cameraName and read by
/// parseCameraName.
#include <cstddef>
#include <string>

namespace oneshot_calib::core {

enum class CameraId : int { kLeft = 0, kRight = 1 };

/// The cameras of a stereo rig, in index order.
constexpr CameraId kStereoCameras[] = {CameraId::kLeft, CameraId::kRight};

/// The camera's index in per-camera arrays (its KITTI camera number).
constexpr std::size_t cameraIndex(CameraId camera) { return static_cast<std::size_t>(camera); }

/// The other camera of a stereo pair.
constexpr CameraId otherCamera(CameraId camera) {
  return camera == CameraId::kLeft ? CameraId::kRight : CameraId::kLeft;
}

/// "left" or "right"; throws InvalidInputError for any other value.
const char* cameraName(CameraId camera);
/// The camera named by cameraName; throws InvalidInputError naming the accepted names.
CameraId parseCameraName(const std::string& name);

}  // namespace oneshot_calib::core
