#pragma once
/// OpenCV's corner finders as baselines for the board detector, each given the
/// board's size and a region around it (more help than core::BoardDetector gets):
/// cv::findChessboardCornersSB on a crop, cv::cornerSubPix from a start near the
/// truth. Also the gradient pass the detector's speed target is measured against.
#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/simulation/deterministic_rng.h"

namespace oneshot_calib::tools {

/// Mean distance between row and column neighbours of a board's corners [px].
double meanCornerSpacingPx(const core::Board& board);

/// Bounding box of the board's corners grown by pad_squares mean corner spacings on
/// every side, clipped to the image.
cv::Rect paddedBoardRegion(const core::Board& board, double pad_squares, const cv::Size& image_size);

/// cv::findChessboardCornersSB for a rows x cols board inside `region` of a grey
/// image, with the given CALIB_CB_* flags; corners mapped back to full-image pixels,
/// in SB's order (a grid of rows x cols, possibly flipped). False if SB finds nothing.
bool findChessboardSBInRegion(const cv::Mat& grey, int rows, int cols, const cv::Rect& region, int flags,
                              core::Board* found);

/// The board with each corner moved by a random offset, uniform in a disc of
/// radius max_offset_px.
core::Board perturbCorners(const core::Board& board, double max_offset_px, core::DeterministicRng* rng);

/// cv::cornerSubPix on a grey image from the board's corners, window
/// (2 half_window_px + 1)^2, no dead zone, at most 100 iterations or 1e-4 px steps.
core::Board refineWithCornerSubPix(const cv::Mat& grey, const core::Board& start, int half_window_px);

/// The images of gradientPass, kept between passes.
struct GradientPassImages {
  cv::Mat image, smoothed, gx, gy, magnitude, direction;
};

/// One pass of the detector's front end as plain OpenCV calls: 8-bit -> float,
/// 5x5 Gaussian (sigma 0.8 px), Sobel x and y, cv::magnitude, cv::phase; into
/// *images, which are reused when they already have the size (a warm pass allocates
/// nothing, as the detector's own buffers are reused).
void gradientPass(const cv::Mat& grey, GradientPassImages* images);

}  // namespace oneshot_calib::tools
