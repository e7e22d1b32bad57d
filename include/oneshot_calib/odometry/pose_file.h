#pragma once
/// KITTI odometry pose files: one line per frame, the 12 numbers of the 3x4 row-major
/// [R|t] that maps the frame's left camera into the frame of frame 0 (T_0_k, KITTI's
/// convention: line 0 is the identity, translations in metres).
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace oneshot_calib::core {

/// Poses T_0_k, one per frame, as 4x4 rigid transforms (last row 0 0 0 1).
using PoseSequence = std::vector<Eigen::Matrix4d>;

/// Reads a pose file. Throws IoError naming the file (and the line, counted from 1)
/// when it cannot be read, is empty, or a line does not hold exactly 12 finite numbers.
PoseSequence readPoseFile(const std::string& path);

/// Writes poses with 12 numbers a line ("%e", KITTI's own format). Throws IoError.
void writePoseFile(const std::string& path, const PoseSequence& poses);

}  // namespace oneshot_calib::core
