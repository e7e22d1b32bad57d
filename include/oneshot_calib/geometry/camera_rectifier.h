#pragma once
/// Rectification of one camera's images through a precomputed fixed-point map:
/// either raw images -> rectified, or images rectified with one calibration (A)
/// -> rectified with another (B) through one composed map (one resampling).
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/geometry/rectified_camera.h"
#include "oneshot_calib/io/image_limits.h"

namespace oneshot_calib::core {

/// Options of CameraRectifier and StereoRectifier.
struct RectifierOptions {
  /// cv::remap interpolation: cv::INTER_NEAREST, cv::INTER_LINEAR (default),
  /// cv::INTER_CUBIC or cv::INTER_LANCZOS4.
  int interpolation = cv::INTER_LINEAR;
  /// Value of output pixels whose source lies outside the input image [grey levels].
  double border_value = 0.0;
  /// Largest input or output image (width x height) a rectifier is built for [px]; a
  /// larger one is InvalidInputError before any map is allocated.
  double max_image_pixels = kDefaultMaxImagePixels;
};

class CameraRectifier {
 public:
  /// Raw images of `camera` -> images rectified with `camera`'s R_rect, P_rect. Both
  /// constructors throw InvalidInputError for an image above options.max_image_pixels.
  explicit CameraRectifier(const RectifiedCamera& camera, const RectifierOptions& options = {});
  /// Images rectified with `input` -> images rectified with `target`, both
  /// calibrations of the same physical camera: a target pixel goes to the raw
  /// pixel through target's model, then to input's rectified image through
  /// input's model. Throws InvalidInputError if the two raw sizes differ.
  CameraRectifier(const RectifiedCamera& input, const RectifiedCamera& target, const RectifierOptions& options = {});

  /// Remaps one frame (any depth and channel count; the type is kept).
  /// Throws InvalidInputError naming both sizes if the image is not inputSize().
  void rectify(const cv::Mat& image, cv::Mat* rectified) const;
  cv::Mat rectify(const cv::Mat& image) const;

  const cv::Size& inputSize() const { return input_size_px_; }
  cv::Size outputSize() const { return map_xy_.size(); }

 private:
  void setMaps(const cv::Mat& map_x, const cv::Mat& map_y);

  RectifierOptions options_;
  cv::Size input_size_px_;
  cv::Mat map_xy_;        ///< CV_16SC2 integer source positions
  cv::Mat map_fraction_;  ///< CV_16UC1 interpolation table indices (empty for nearest)
};

}  // namespace oneshot_calib::core
