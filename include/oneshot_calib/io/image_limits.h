#pragma once
/// The bounds on image sizes, each defined once (docs/robustness.md).

namespace oneshot_calib::core {

/// Largest image size any reader accepts [pixels] (2^28, e.g. 16384 x 16384): calibration
/// files, detections, size options (their width x height).
constexpr double kMaxImagePixels = 268435456.0;

/// Default of max_image_pixels [pixels] (2^26, e.g. 8192 x 8192; a grey KITTI image has
/// 0.5 M): the largest image file the tools decode (io/encoded_image.h) and the largest
/// raw or rectified image the rectifier builds maps for (RectifierOptions).
constexpr double kDefaultMaxImagePixels = 67108864.0;

}  // namespace oneshot_calib::core
