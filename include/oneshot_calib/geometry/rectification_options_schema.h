#pragma once
/// The schemas of RectificationOptions and RectifierOptions (option_schema.h).
#include <opencv2/imgproc.hpp>

#include "oneshot_calib/geometry/camera_rectifier.h"
#include "oneshot_calib/geometry/stereo_rectification.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::core {

/// The rectified size and alpha, shared by every struct that sets up a rectification.
inline OptionSpec rectifiedSizeSpec() {
  return {"size_rect_px", "px", "rectified image size WIDTHxHEIGHT (KITTI 2011_09_26: 1242x375)", 1.0, 100000.0};
}
inline OptionSpec rectificationAlphaSpec() {
  return {"alpha", "", "0 keeps only valid pixels, 1 the whole raw field of view", 0.0, 1.0};
}

template <typename Options, typename Visitor>
IfOptionsOf<Options, RectificationOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(rectifiedSizeSpec(), options.size_rect_px);
  visit(rectificationAlphaSpec(), options.alpha);
}

/// The one parser of interpolation names: nearest, linear, cubic, lanczos.
template <typename Options, typename Visitor>
IfOptionsOf<Options, RectifierOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"interpolation", "cv::remap interpolation; lanczos is better when re-rectifying sharp images",
                   {{"nearest", cv::INTER_NEAREST},
                    {"linear", cv::INTER_LINEAR},
                    {"cubic", cv::INTER_CUBIC},
                    {"lanczos", cv::INTER_LANCZOS4}}},
        options.interpolation);
  visit(OptionSpec{"border_value", "grey levels", "value of output pixels whose source is outside the input image",
                   0.0, 65535.0},
        options.border_value);
  visit(OptionSpec{"max_image_pixels", "px",
                   "largest raw or rectified image (width x height) to build maps for; larger camera_info or "
                   "size_rect_px are rejected",
                   1.0, kMaxImagePixels},
        options.max_image_pixels);
}

}  // namespace oneshot_calib::core
