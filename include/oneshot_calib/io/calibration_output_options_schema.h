#pragma once
/// The schema of CalibrationOutputOptions (option_schema.h).
#include "oneshot_calib/geometry/rectification_options_schema.h"
#include "oneshot_calib/io/calibration_outputs.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::core {

template <typename Options, typename Visitor>
IfOptionsOf<Options, CalibrationOutputOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(rectifiedSizeSpec(), options.size_rect_px);
  visit(rectificationAlphaSpec(), options.alpha);
  visit(OptionSpec{"calib_time", "", "KITTI's calib_time; empty writes the current UTC time"}, options.calib_time);
  visit(OptionSpec{"left_camera_name", "", "camera_name in left.yaml"}, options.left_camera_name);
  visit(OptionSpec{"right_camera_name", "", "camera_name in right.yaml"}, options.right_camera_name);
}

}  // namespace oneshot_calib::core
