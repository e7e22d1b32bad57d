#pragma once
/// Stage 7 of the detector: corners of small squares re-located by a 2-D model of the
/// blurred X-junction fitted to the image's intensities around the corner.
///
/// Near a corner the two edges' blur zones overlap; where the edges are not
/// perpendicular (perspective) the blurred edges bend there, and lines fitted to edge
/// points close to the corner (all a small square has) meet off the corner. The model
/// is the ideal junction, sign(n1.(x - c)) sign(n2.(x - c)), blurred by an isotropic
/// Gaussian of sigma (optics, pixel area and the lens's blur in one):
///   E(x) = 4 Phi2(h, k; rho) - 2 Phi(h) - 2 Phi(k) + 1,  h = n1.(x - c) / sigma,
///   k = n2.(x - c) / sigma, rho = n1.n2,
///   I(x) = min(clip, mean + amplitude E(x)),
/// Phi2 the bivariate normal distribution (Drezner and Wesolowsky's integral over the
/// correlation, Gauss-Legendre), clip the image type's largest value where pixels of
/// the window reach it (over-exposure), no clip otherwise. Seven parameters: the
/// corner c, the two normals' angles, sigma, mean and amplitude, fitted by
/// Levenberg-Marquardt (fixed-size matrices, no allocation) to the raw image's pixels
/// within a radius of junction_window_ratio times the local square side (at most
/// junction_max_window_px), tapered and
/// re-centred on the estimate until it stays (a point-symmetric window about a
/// point-symmetric junction: what the model does not describe, the next corners
/// included, then does not move the corner to first order). The corner's covariance
/// is the fit's sandwich covariance from its residuals plus junction_model_error_px squared
/// per axis. The corner keeps its former position and covariance where the fit
/// fails, does not converge or moves more than junction_max_shift_px.
#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// Options of the junction-model stage (DetectorOptions::junction_model; units in the
/// names or comments).
struct JunctionModelOptions {
  /// Corners whose local square side (the smaller of the mean distances to the row
  /// and to the column neighbours) is below this get the model; 0: the stage is off [px].
  double junction_max_square_px = 0.0;
  /// Radius of the fit's window as a share of the local square side, at most
  /// junction_max_window_px (itself at most 8 px).
  double junction_window_ratio = 0.7;
  double junction_max_window_px = 8.0;
  /// A fit moving the corner farther than this is not used [px].
  double junction_max_shift_px = 0.5;
  /// Model error added in quadrature to the fit's sigma along each axis [px].
  double junction_model_error_px = 0.015;
};

/// A fitted junction.
struct JunctionFit {
  cv::Point2d position_px;
  cv::Vec3d covariance_px2;  ///< (sxx, sxy, syy) of the position, floored by junction_model_error_px
  double normal_angle_rad[2] = {0.0, 0.0};  ///< the two edges' normals, angle from +u towards +v
  double blur_sigma_px = 0.0;
  double mean = 0.0, amplitude = 0.0;  ///< grey levels: mean +- amplitude far from the edges
  double residual_rms = 0.0;           ///< grey levels
  bool clipped = false;                ///< whether the clip term was used
};

class JunctionModelRefiner {
 public:
  /// `grey`: the detector's input image (CV_8UC1, CV_16UC1 or CV_32FC1), kept by reference.
  JunctionModelRefiner(const cv::Mat& grey, const JunctionModelOptions& options);

  /// Fits the junction from `start`, whose edges run along `edge_dir[0]` and
  /// `edge_dir[1]`, within window_radius_px (at most junction_max_window_px and 8 px). False if the window leaves
  /// the image, the fit is degenerate or does not converge, or it moves farther than
  /// junction_max_shift_px.
  bool fit(const cv::Point2d& start, const cv::Point2d edge_dir[2], double window_radius_px, JunctionFit* out) const;

  /// The fit of corner `index` (row-major) of `board` if its local square side (the
  /// smaller of its mean distances to its row and to its column neighbours) is below
  /// junction_max_square_px, from its position with the edges along its grid
  /// neighbours, in a window of junction_window_ratio times that side; false where it
  /// is not fitted or the fit fails (the corner then stays as it is). Reads only
  /// `board`, so the corners of a board may be fitted in any order or at once.
  bool refineCorner(const Board& board, int index, JunctionFit* out) const;

 private:
  const cv::Mat& grey_;
  JunctionModelOptions options_;
};

}  // namespace oneshot_calib::core
