#include "oneshot_calib/geometry/camera_id.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

const char* cameraName(CameraId camera) {
  if (camera == CameraId::kLeft) return "left";
  if (camera == CameraId::kRight) return "right";
  throw InvalidInputError("camera index must be 0 (left) or 1 (right), got " +
                          std::to_string(static_cast<int>(camera)));
}

CameraId parseCameraName(const std::string& name) {
  for (const CameraId camera : kStereoCameras)
    if (name == cameraName(camera)) return camera;
  throw InvalidInputError("camera must be \"left\" or \"right\", got \"" + name + "\"");
}

}  // namespace oneshot_calib::core
