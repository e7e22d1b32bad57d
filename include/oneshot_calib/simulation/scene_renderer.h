#pragma once
/// Renders one camera's view of a synthetic scene: every pixel ray-cast with N x N
/// sub-samples through the camera's distortion model onto the board planes, then
/// optical blur (of the sub-samples, before pixel integration), exposure gain, sensor
/// noise, clipping and 8-bit quantisation.
#include <cstdint>

#include <opencv2/core.hpp>

#include "oneshot_calib/simulation/scene.h"
#include "oneshot_calib/simulation/scene_background.h"

namespace oneshot_calib::core {

struct RenderOptions {
  /// N: N x N sub-samples per pixel on a rank-1 lattice (subSampleOffsets): all N^2
  /// samples have distinct u and distinct v offsets (edges along the pixel grid are
  /// resolved to 1/N^2 px instead of 1/N). In [1, 64].
  int supersampling = 8;
  double blur_sigma_px = 0.7;  ///< Gaussian optical blur [px] before pixel integration, 0 = none
  double noise_sigma = 1.5;    ///< Gaussian sensor noise [grey levels], added after the gain
  double gain = 1.0;           ///< exposure gain; above 255 / white_level white squares clip
  double black_level = 30.0;   ///< black squares [grey levels, before gain]
  double white_level = 200.0;  ///< white squares and margins [grey levels, before gain]
  BackgroundOptions background;
  std::uint64_t seed = 1;      ///< clutter and noise (different noise in each view)
  /// Round to 8 bits (CV_8UC1); false leaves the clipped grey levels in a CV_32FC1 image
  /// (the detector's corner-bias diagnostic, without quantisation).
  bool quantise = true;
};

/// The view of camera CameraId::kLeft or CameraId::kRight, CV_8UC1 of the camera's size
/// (CV_32FC1 without quantise).
/// Each sub-sample's ray is the exact back-projection of its pixel position
/// (CameraModel's distortion inverted to about 1e-9 px); it takes the colour of the
/// nearest board it hits (black or white square, white margin) or the background's.
/// Pixel values are the integrals over the pixels of the blurred sub-samples (optical
/// blur before pixel integration, sensor_model.h), multiplied by the gain, noised,
/// clipped to [0, 255] and rounded (unless not quantise). Deterministic given the options.
/// Throws InvalidInputError on a bad camera index or options.
cv::Mat renderView(const Scene& scene, CameraId camera, const RenderOptions& options = RenderOptions());

}  // namespace oneshot_calib::core
