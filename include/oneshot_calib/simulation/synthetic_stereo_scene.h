#pragma once
/// Synthetic board corners for calibration tests and benchmarks: planar boards in a
/// KITTI-like layout projected through a stereo rig (CameraModel::project,
/// X_right = R_right_left X_left + t_right_left), with seeded Gaussian corner noise; no image is rendered
/// (scene_renderer.h renders images). Header-only.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "oneshot_calib/calibration/calibration_parameters.h"
#include "oneshot_calib/calibration/calibration_problem.h"
#include "oneshot_calib/geometry/camera_model.h"

namespace oneshot_calib::synthetic {

/// One physical board: size and pose, X_0 = R_0b X_b + t_0b with board points
/// (col * square, row * square, 0).
struct SyntheticBoard {
  int rows = 7;
  int cols = 5;
  double square_m = 0.0;  ///< its square [m]; 0: the scene's (SyntheticSceneOptions::square_m)
  Eigen::Matrix3d R_0b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_0b_m = Eigen::Vector3d::Zero();
};

/// Placement of a board: centre at image position (u, v) as fractions of the left
/// image, at depth_m, turned about the camera's x then y then z axis [deg]; square_m
/// 0 takes the scene's square.
struct BoardPlacement {
  double u_fraction, v_fraction, depth_m, tilt_x_deg, tilt_y_deg, roll_deg;
  int rows, cols;
  double square_m = 0.0;
};

/// The square of a board [m]: its own, or the scene's when it has none.
inline double boardSquare(double board_square_m, double scene_square_m) {
  return board_square_m > 0.0 ? board_square_m : scene_square_m;
}

/// A KITTI-like layout: twelve boards at 3-8 m across the field of view, two 7x11,
/// one 5x7, one 15x5 and eight 7x5, most tilted, one strongly (the "chair" board).
inline std::vector<BoardPlacement> kittiLikeLayout() {
  return {{0.12, 0.30, 6.5, 10, 30, 2, 7, 11},  {0.27, 0.28, 7.0, -5, 25, -3, 7, 11},
          {0.37, 0.45, 4.5, 5, -20, 0, 7, 5},   {0.28, 0.72, 3.8, -25, 15, 3, 7, 5},
          {0.47, 0.50, 5.5, 0, 12, 0, 7, 5},    {0.56, 0.50, 5.5, 6, -10, 0, 7, 5},
          {0.55, 0.15, 7.5, -10, 5, 0, 5, 7},   {0.62, 0.80, 3.4, -55, 5, -5, 7, 5},
          {0.75, 0.42, 7.5, 0, -25, 2, 7, 5},   {0.80, 0.72, 4.2, 10, -30, 0, 7, 5},
          {0.89, 0.33, 6.0, 0, -35, 0, 7, 5},   {0.95, 0.55, 5.0, 5, -40, -3, 15, 5}};
}

/// The board catalogue of mixedSquareLayout(): 7x11 boards of 0.12 m squares, 15x5 of
/// 0.08 m, 7x5 (and 5x7) of 0.05 m.
inline core::BoardCatalogue mixedSquareCatalogue() {
  return core::BoardCatalogue({{7, 11, 0.12}, {15, 5, 0.08}, {7, 5, 0.05}});
}

/// kittiLikeLayout() with each board's square from mixedSquareCatalogue().
inline std::vector<BoardPlacement> mixedSquareLayout() {
  const core::BoardCatalogue catalogue = mixedSquareCatalogue();
  std::vector<BoardPlacement> layout = kittiLikeLayout();
  for (BoardPlacement& p : layout) p.square_m = catalogue.assign(p.rows, p.cols).square_m;
  return layout;
}

/// The board at a placement, for the rig's left camera and a square size.
inline SyntheticBoard placeBoard(const BoardPlacement& p, const core::CameraModel& left, double scene_square_m) {
  const double square_m = boardSquare(p.square_m, scene_square_m);
  Eigen::Vector3d ray;
  left.backProject({p.u_fraction * (left.width_px - 1), p.v_fraction * (left.height_px - 1)}, &ray);
  const double deg = M_PI / 180.0;
  SyntheticBoard board;
  board.rows = p.rows;
  board.cols = p.cols;
  board.square_m = p.square_m;
  board.R_0b = (Eigen::AngleAxisd(p.roll_deg * deg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(p.tilt_y_deg * deg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p.tilt_x_deg * deg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  const Eigen::Vector3d centre_b(0.5 * (p.cols - 1) * square_m, 0.5 * (p.rows - 1) * square_m, 0.0);
  board.t_0b_m = ray * p.depth_m - board.R_0b * centre_b;
  return board;
}

/// Projects a board into one camera (T maps left-camera points into that camera);
/// false if a corner falls outside the image (minus margin_px) or behind the camera.
inline bool projectBoard(const SyntheticBoard& board, const core::CameraModel& camera, const Eigen::Matrix3d& R_c0,
                         const Eigen::Vector3d& T_c0_m, double scene_square_m, double margin_px, core::Board* out) {
  const double square_m = boardSquare(board.square_m, scene_square_m);
  out->rows = board.rows;
  out->cols = board.cols;
  out->corners_px.clear();
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const Eigen::Vector3d X_0 = board.R_0b * Eigen::Vector3d(c * square_m, r * square_m, 0.0) + board.t_0b_m;
      Eigen::Vector2d uv;
      if (!camera.project(R_c0 * X_0 + T_c0_m, &uv) || !camera.inImage(uv, margin_px)) return false;
      out->corners_px.emplace_back(uv.x(), uv.y());
    }
  }
  return true;
}

struct SyntheticSceneOptions {
  unsigned seed = 1;
  double noise_px = 0.03;        ///< sigma of the Gaussian corner noise [px]
  double square_m = 0.06;
  double margin_px = 3.0;        ///< corners must stay this far inside the image
  bool jitter = true;            ///< seeded jitter of depth, position and angles
  bool stereo = true;
};

struct SyntheticScene {
  core::StereoRig rig;
  double square_m = 0.0;
  std::vector<SyntheticBoard> boards;
  core::CalibrationFrame frame;  ///< boards sorted by centroid u, ids in that order
  std::vector<int> left_of_board;   ///< index in frame.left per board, -1 if unseen
  std::vector<int> right_of_board;  ///< index in frame.right per board, -1 if unseen
};

/// Adds noise and covariances, sorts by centroid u and numbers the boards.
inline void finishBoards(std::vector<core::Board>* boards, std::vector<int>* of_board, double noise_px,
                         std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  for (core::Board& b : *boards) {
    for (cv::Point2d& c : b.corners_px) {
      c.x += noise_px * noise(*rng);
      c.y += noise_px * noise(*rng);
    }
    const double variance = std::max(noise_px * noise_px, 1e-6);
    b.covariances_px2.assign(b.corners_px.size(), cv::Vec3d(variance, 0.0, variance));
  }
  std::vector<int> order(boards->size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return (*boards)[a].centroid().x < (*boards)[b].centroid().x; });
  std::vector<core::Board> sorted;
  for (int i : order) sorted.push_back((*boards)[i]);
  for (size_t i = 0; i < sorted.size(); ++i) sorted[i].id = static_cast<int>(i);
  for (int& index : *of_board)
    if (index >= 0) index = static_cast<int>(std::find(order.begin(), order.end(), index) - order.begin());
  *boards = std::move(sorted);
}

/// Projects the boards through the rig: each board seen by a camera when all its
/// corners are inside that image.
inline SyntheticScene renderScene(const core::StereoRig& rig, const std::vector<SyntheticBoard>& boards,
                                  const SyntheticSceneOptions& options) {
  SyntheticScene scene;
  scene.rig = rig;
  scene.square_m = options.square_m;
  scene.boards = boards;
  scene.frame.left_size_px = {rig.left.width_px, rig.left.height_px};
  scene.frame.right_size_px = {rig.right.width_px, rig.right.height_px};
  for (const SyntheticBoard& board : boards) {
    core::Board b;
    const bool left = projectBoard(board, rig.left, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                   options.square_m, options.margin_px, &b);
    scene.left_of_board.push_back(left ? static_cast<int>(scene.frame.left.size()) : -1);
    if (left) scene.frame.left.push_back(b);
    const bool right = options.stereo &&
                       projectBoard(board, rig.right, rig.R_right_left, rig.t_right_left_m, options.square_m,
                                    options.margin_px, &b);
    scene.right_of_board.push_back(right ? static_cast<int>(scene.frame.right.size()) : -1);
    if (right) scene.frame.right.push_back(b);
  }
  std::seed_seq noise_seed{options.seed, 1u};  // a stream apart from the layout's
  std::mt19937 rng(noise_seed);
  finishBoards(&scene.frame.left, &scene.left_of_board, options.noise_px, &rng);
  finishBoards(&scene.frame.right, &scene.right_of_board, options.noise_px, &rng);
  return scene;
}

/// Boards of a layout with seeded jitter (depth +-8 %, position +-0.015, angles
/// +-5 deg); a jittered board that leaves an image falls back to its layout place.
inline std::vector<SyntheticBoard> placeBoards(const core::StereoRig& rig, const std::vector<BoardPlacement>& layout,
                                               const SyntheticSceneOptions& options) {
  std::seed_seq jitter_seed{options.seed, 2u};
  std::mt19937 rng(jitter_seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<SyntheticBoard> boards;
  for (const BoardPlacement& base : layout) {
    SyntheticBoard board = placeBoard(base, rig.left, options.square_m);
    for (int attempt = 0; options.jitter && attempt < 20; ++attempt) {
      BoardPlacement p = base;
      p.depth_m *= 1.0 + 0.08 * unit(rng);
      p.u_fraction += 0.015 * unit(rng);
      p.v_fraction += 0.015 * unit(rng);
      p.tilt_x_deg += 5.0 * unit(rng);
      p.tilt_y_deg += 5.0 * unit(rng);
      p.roll_deg += 5.0 * unit(rng);
      const SyntheticBoard candidate = placeBoard(p, rig.left, options.square_m);
      core::Board b;
      if (projectBoard(candidate, rig.left, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), options.square_m,
                       options.margin_px, &b) &&
          (!options.stereo ||
           projectBoard(candidate, rig.right, rig.R_right_left, rig.t_right_left_m, options.square_m,
                        options.margin_px, &b))) {
        board = candidate;
        break;
      }
    }
    boards.push_back(board);
  }
  return boards;
}

/// The KITTI-like scene through StereoRig::kitti_2011_09_26().
inline SyntheticScene makeKittiLikeScene(const SyntheticSceneOptions& options = SyntheticSceneOptions()) {
  const core::StereoRig rig = core::StereoRig::kitti_2011_09_26();
  return renderScene(rig, placeBoards(rig, kittiLikeLayout(), options), options);
}

/// The KITTI-like scene with the squares of mixedSquareLayout() (0.05 to 0.12 m).
inline SyntheticScene makeMixedSquareScene(const SyntheticSceneOptions& options = SyntheticSceneOptions()) {
  const core::StereoRig rig = core::StereoRig::kitti_2011_09_26();
  return renderScene(rig, placeBoards(rig, mixedSquareLayout(), options), options);
}

/// The KITTI-like scene with a seed and a noise level, other options at default.
inline SyntheticScene makeKittiLikeScene(unsigned seed, double noise_px) {
  SyntheticSceneOptions options;
  options.seed = seed;
  options.noise_px = noise_px;
  return makeKittiLikeScene(options);
}

/// A wall of columns x rows same-size boards (7x5, square 0.1 m) at 9-11 m, tilted
/// up to 20 deg, seen by a distortion-free rig of 4000 px focal length and 0.54 m
/// baseline with images large enough for all of them (400 x 330 px per board): each
/// board has same-size neighbours closer than the disparity range, the matcher's
/// hardest case. Seeded; noise as in options.
inline SyntheticScene makeBoardWallScene(int columns, int rows, const SyntheticSceneOptions& options) {
  core::StereoRig rig;
  core::CameraModel camera;
  camera.width_px = 400 * columns;
  camera.height_px = 330 * rows;
  camera.fx = camera.fy = 4000.0;
  camera.cx = 0.5 * (camera.width_px - 1);
  camera.cy = 0.5 * (camera.height_px - 1);
  rig.left = rig.right = camera;
  rig.R_right_left.setIdentity();
  rig.t_right_left_m = Eigen::Vector3d(-0.54, 0.0, 0.0);
  std::seed_seq wall_seed{options.seed, 3u};
  std::mt19937 rng(wall_seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<BoardPlacement> layout;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      layout.push_back({(c + 0.5) / columns, (r + 0.5) / rows, 10.0 + unit(rng), 20.0 * unit(rng), 20.0 * unit(rng),
                        5.0 * unit(rng), 7, 5});
  SyntheticSceneOptions wall = options;
  wall.square_m = 0.1;
  wall.jitter = false;
  return renderScene(rig, placeBoards(rig, layout, wall), wall);
}

/// A one-frame calibration problem of a scene.
inline core::CalibrationProblem makeProblem(const SyntheticScene& scene, bool stereo = true) {
  core::CalibrationProblem problem;
  problem.stereo = stereo;
  problem.options.square_m = scene.square_m;
  core::CalibrationFrame frame = scene.frame;
  if (!stereo) frame.right.clear();
  problem.frames.push_back(frame);
  return problem;
}

/// The rig's values of the reported parameters (calibration_parameters.h's order).
inline Eigen::VectorXd reportedTruth(const core::StereoRig& rig, bool stereo = true) {
  core::CalibrationParameters parameters;
  parameters.left = core::intrinsicBlock(rig.left);
  parameters.right = core::intrinsicBlock(rig.right);
  parameters.setRightPose(rig.R_right_left, rig.t_right_left_m);
  return core::reportedValues(parameters, stereo);
}

}  // namespace oneshot_calib::synthetic
