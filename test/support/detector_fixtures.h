#pragma once
/// Scenes and checks shared by the detector's tests: rendered views with their true
/// boards in the detector's corner order, hand-placed boards in a small camera, and
/// comparisons of detected grids with true ones.
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/evaluation/ground_truth.h"
#include "oneshot_calib/simulation/scene.h"
#include "oneshot_calib/simulation/scene_renderer.h"

namespace oneshot_calib::core::test {

/// KITTI-like rendering (blur 0.7 px, noise 1.5 grey levels); supersampling 4 where
/// corner accuracy is not what a test is about, 8 (the renderer's default) where it is.
inline RenderOptions kittiRender(std::uint64_t seed, int supersampling = 4) {
  RenderOptions o;
  o.seed = seed;
  o.supersampling = supersampling;
  o.blur_sigma_px = 0.7;
  o.noise_sigma = 1.5;
  return o;
}

/// Reorders a grid given row-major in any of its 8 symmetric orders (rows x cols as
/// listed) into the detector's convention: rows along the image's v direction
/// (the grid axis that is closer to vertical), columns going right, rows going down.
inline Board imageOrdered(int rows, int cols, const std::vector<cv::Point2d>& corners) {
  const auto at = [&](int r, int c) { return corners[static_cast<size_t>(r * cols + c)]; };
  cv::Point2d col_step(0, 0), row_step(0, 0);  // mean steps along the listed columns and rows
  for (int r = 0; r < rows; ++r) col_step += at(r, cols - 1) - at(r, 0);
  for (int c = 0; c < cols; ++c) row_step += at(rows - 1, c) - at(0, c);
  const double col_vertical = cols > 1 ? std::abs(col_step.y) / cv::norm(col_step) : 1.0;
  const double row_vertical = rows > 1 ? std::abs(row_step.y) / cv::norm(row_step) : 0.0;
  const bool transpose = col_vertical > row_vertical;
  Board b;
  b.rows = transpose ? cols : rows;
  b.cols = transpose ? rows : cols;
  // After transposition the image columns follow the listed rows and vice versa.
  const cv::Point2d down = transpose ? col_step : row_step;
  const cv::Point2d right = transpose ? row_step : col_step;
  const bool flip_rows = down.y < 0, flip_cols = right.x < 0;
  for (int r = 0; r < b.rows; ++r) {
    for (int c = 0; c < b.cols; ++c) {
      const int rr = flip_rows ? b.rows - 1 - r : r, cc = flip_cols ? b.cols - 1 - c : c;
      b.corners_px.push_back(transpose ? at(cc, rr) : at(rr, cc));
    }
  }
  return b;
}

/// The true boards of one camera's view in the detector's order: corners in the
/// image convention, boards sorted by centroid u and numbered from 0.
inline std::vector<Board> trueBoards(const GroundTruth& truth, CameraId camera) {
  std::vector<Board> boards;
  for (size_t i = 0; i < truth.scene.boards.size(); ++i) {
    const BoardTarget& target = truth.scene.boards[i];
    std::vector<cv::Point2d> corners;
    for (const ProjectedCorner& p : truth.corners[i][cameraIndex(camera)])
      corners.emplace_back(p.uv_px.x(), p.uv_px.y());
    boards.push_back(imageOrdered(target.rows, target.cols, corners));
  }
  std::stable_sort(boards.begin(), boards.end(),
                   [](const Board& a, const Board& b) { return a.centroid().x < b.centroid().x; });
  for (size_t i = 0; i < boards.size(); ++i) boards[i].id = static_cast<int>(i);
  return boards;
}

/// A rig of two identical distortion-free cameras of KITTI's focal length with a small
/// image, for hand-placed boards that render and detect quickly.
inline StereoRig smallPinholeRig(int width_px = 360, int height_px = 280) {
  StereoRig rig;
  CameraModel& c = rig.left;
  c.width_px = width_px;
  c.height_px = height_px;
  c.fx = c.fy = 721.5;
  c.cx = 0.5 * (width_px - 1);
  c.cy = 0.5 * (height_px - 1);
  rig.right = c;
  return rig;
}

/// A board facing the camera (board x along camera x, y along camera y) whose centre
/// (the middle of its inner corners) is at centre_m in the camera frame, turned in
/// the image plane by roll_deg (positive turns clockwise in the image).
inline BoardTarget facingBoard(int rows, int cols, const Eigen::Vector3d& centre_m, double roll_deg = 0.0,
                               double margin_squares = 1.0, double square_m = 0.06) {
  BoardTarget b;
  b.rows = rows;
  b.cols = cols;
  b.square_m = square_m;
  b.margin_squares = margin_squares;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d centre_board(0.5 * (cols - 1) * square_m, 0.5 * (rows - 1) * square_m, 0.0);
  b.T_cam0_board.linear() = R;
  b.T_cam0_board.translation() = centre_m - R * centre_board;
  return b;
}

/// The scene's left view rendered with the given options and its true boards.
struct RenderedView {
  cv::Mat image;
  std::vector<Board> truth;
};

inline RenderedView renderLeft(const Scene& scene, const RenderOptions& render) {
  return {renderView(scene, CameraId::kLeft, render), trueBoards(makeGroundTruth(scene, render), CameraId::kLeft)};
}

/// Success if every detected corner lies within tol_px of a distinct corner of the true
/// grid and the detected grid is a sub-rectangle of the true one (the index map is one
/// of the grid's 8 symmetries plus an offset): the detection may be smaller than the
/// board but never has a wrong topology.
inline ::testing::AssertionResult isSubGridOf(const Board& detected, const Board& truth, double tol_px) {
  if (detected.rows < 2 || detected.cols < 2)
    return ::testing::AssertionFailure() << "grid of " << detected.rows << "x" << detected.cols;
  std::vector<int> index(detected.corners_px.size());
  for (size_t i = 0; i < detected.corners_px.size(); ++i) {
    double best = 1e30;
    for (size_t j = 0; j < truth.corners_px.size(); ++j) {
      const double d = cv::norm(detected.corners_px[i] - truth.corners_px[j]);
      if (d < best) {
        best = d;
        index[i] = static_cast<int>(j);
      }
    }
    if (best > tol_px)
      return ::testing::AssertionFailure() << "detected corner " << i << " at " << detected.corners_px[i] << " is "
                                           << best << " px from the nearest true corner";
  }
  const auto cell = [&](int r, int c) {
    const int j = index[static_cast<size_t>(r * detected.cols + c)];
    return cv::Point(j % truth.cols, j / truth.cols);
  };
  const cv::Point origin = cell(0, 0), col_step = cell(0, 1) - origin, row_step = cell(1, 0) - origin;
  const bool unit_steps = std::abs(col_step.x) + std::abs(col_step.y) == 1 &&
                          std::abs(row_step.x) + std::abs(row_step.y) == 1 && col_step.dot(row_step) == 0;
  if (!unit_steps) return ::testing::AssertionFailure() << "neighbouring detected corners are not true neighbours";
  for (int r = 0; r < detected.rows; ++r) {
    for (int c = 0; c < detected.cols; ++c) {
      if (cell(r, c) != origin + r * row_step + c * col_step)
        return ::testing::AssertionFailure() << "detected corner (" << r << ", " << c
                                             << ") sits on the wrong true corner";
    }
  }
  return ::testing::AssertionSuccess();
}

inline std::string sizeText(const Board& b) { return std::to_string(b.rows) + "x" + std::to_string(b.cols); }

}  // namespace oneshot_calib::core::test
