#pragma once
/// Random KITTI-like board layouts: about a dozen checkerboards of several sizes at
/// 3 to 8 m, tilted, not overlapping, all inside the left image (and by default the
/// right one), squares 6 to 20 px. Deterministic given the seed.
#include <cstdint>

#include <vector>

#include "oneshot_calib/calibration/board_catalogue.h"
#include "oneshot_calib/simulation/scene.h"

namespace oneshot_calib::core {

struct LayoutOptions {
  std::uint64_t seed = 1;
  StereoRig rig = StereoRig::kitti_2011_09_26();
  /// Number of boards. Sizes (rows x cols inner corners, portrait like KITTI's):
  /// boards 0-1 are 11x7, board 2 is 15x5, of the rest random_size_boards have
  /// random rows and cols in [random_size_min, random_size_max], the others are 7x5.
  int board_count = 12;
  int random_size_boards = 3;
  int random_size_min = 3;
  int random_size_max = 9;
  double square_m = 0.06;         ///< square side of every board [m]
  /// When not empty, board i has the grid and square of entry i % size instead of
  /// the sizes above (a scene of several square sizes); min_square_px and
  /// max_square_px then scale with each board's square / square_m.
  std::vector<BoardCatalogueEntry> catalogue;
  double margin_squares = 1.0;    ///< white margin of boards that have one [squares]
  double no_margin_fraction = 0.25;  ///< probability that a board has no margin
  double min_distance_m = 3.0;    ///< depth range of the board centres [m]
  double max_distance_m = 8.0;
  double max_yaw_deg = 40.0;      ///< |rotation about the camera's y axis| [deg]
  double max_pitch_deg = 25.0;    ///< |rotation about the camera's x axis| [deg]
  double max_roll_deg = 10.0;     ///< |in-plane rotation| [deg]
  double min_square_px = 6.0;     ///< bounds on each board's mean square size [px]
  double max_square_px = 20.0;
  double image_margin_px = 6.0;   ///< outlines (margin included) stay this far inside
  double min_gap_px = 8.0;        ///< gap between the outlines' bounding boxes [px]
  /// If true, the board that is left-most in the left image (by centroid) may leave the right
  /// image (as at KITTI's left border); all others stay fully inside both.
  bool allow_left_board_outside_right = false;
  int attempts_per_board = 4000;  ///< random placements tried per board
};

/// Places options.board_count boards (sizes as above) in front of the rig, largest
/// first, each at a random depth, image position and tilt, rejecting placements that
/// leave an image, overlap a placed board (bounding boxes of the projected outlines
/// plus min_gap_px, checked in both images) or have squares outside the size range.
/// The returned boards are sorted by the left-image centroid u of their corners, the
/// order in which the detector reports them.
/// Throws InvalidInputError on bad options or when a board cannot be placed.
Scene makeKittiLikeScene(const LayoutOptions& options = LayoutOptions());

}  // namespace oneshot_calib::core
