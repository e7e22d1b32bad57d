#pragma once
/// The background behind the boards of a synthetic scene: a mid-grey wall with a
/// vertical brightness gradient and, optionally, seeded clutter that tests the
/// detector for false boards: bright ceiling bars, rectangles, cables (lines) and
/// small two-row checker strips (1 x k inner corners, too small to be a board; kept
/// away from the boards).
#include <cstdint>

#include <opencv2/core.hpp>

#include "oneshot_calib/simulation/scene.h"

namespace oneshot_calib::core {

struct BackgroundOptions {
  bool clutter = true;       ///< draw the clutter; false leaves the plain gradient
  double level = 110.0;      ///< mean grey level [grey levels, before gain]
  double gradient = 50.0;    ///< brightness drop from the top row to the bottom row [grey levels]
  int rectangles = 40;       ///< filled, slightly rotated rectangles, 8 to 150 px
  int lines = 25;            ///< dark cables, 1 to 3 px thick
  int ceiling_bars = 3;      ///< bright (245) bars near the top, like KITTI's lamps
  int checker_strips = 6;    ///< 2 x k squares (k in 2..5), 6 to 20 px squares
  /// Depth of the flat background [m]: the right view sees it shifted by the
  /// disparity fx_right * |t_right_left.x| / distance_m (rotation and cy ignored).
  double distance_m = 12.0;
};

/// The background of one camera's view at pixel resolution, CV_32FC1, grey levels
/// before gain. The same seed gives the same wall in both views, shifted by its
/// disparity in the right one. Throws InvalidInputError on a bad camera or options.
cv::Mat1f renderBackground(const Scene& scene, CameraId camera, const BackgroundOptions& options,
                           std::uint64_t seed);

}  // namespace oneshot_calib::core
