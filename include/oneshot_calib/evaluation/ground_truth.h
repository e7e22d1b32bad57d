#pragma once
/// Ground truth of a rendered synthetic stereo scene and its YAML file
/// (cv::FileStorage; format in docs/synthetic_scenes.md).
#include <array>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/simulation/scene.h"
#include "oneshot_calib/simulation/scene_renderer.h"

namespace oneshot_calib::core {

struct GroundTruth {
  Scene scene;           ///< the rig's true parameters and every board's size and pose
  RenderOptions render;  ///< how the images were rendered
  /// corners[b][camera]: board b's inner corners projected into CameraId::kLeft /
  /// CameraId::kRight, row-major as BoardTarget::cornersBoard().
  std::vector<std::array<std::vector<ProjectedCorner>, 2>> corners;

  /// Number of corners with in_image set in a camera.
  int cornersInImage(CameraId camera) const;
};

/// The scene's exact corner projections into both cameras.
GroundTruth makeGroundTruth(const Scene& scene, const RenderOptions& render);

/// The true boards whose every corner is inside the camera's image, in the truth's
/// corner order (the board frame's, row-major from its first inner corner), each with
/// id = its index in the scene.
std::vector<Board> trueBoardsInImage(const GroundTruth& truth, CameraId camera);

/// Writes the file (YAML if the name ends in .yaml or .yml). Throws IoError naming it.
void writeGroundTruth(const std::string& path, const GroundTruth& truth);
/// Reads a file written by writeGroundTruth; numbers round-trip exactly.
/// Throws IoError naming the file and the missing or malformed entry.
GroundTruth readGroundTruth(const std::string& path);

}  // namespace oneshot_calib::core
