#include "oneshot_calib/geometry/point_converter.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

PointConverter::PointConverter(const RectifiedCamera& a) : a_(a), b_(a) {}

PointConverter::PointConverter(const RectifiedCamera& a, const RectifiedCamera& b) : a_(a), b_(b) {
  if (a.rawSize() != b.rawSize()) throw InvalidInputError("point conversion: the calibrations' raw sizes differ");
}

bool PointConverter::convert(const Eigen::Vector2d& uv_px, PixelSpace from, PixelSpace to,
                             Eigen::Vector2d* uv_out_px) const {
  if (from == to) {
    *uv_out_px = uv_px;
    return true;
  }
  Eigen::Vector2d uv_raw = uv_px;
  if (from != PixelSpace::kRaw && !camera(from).rectifiedToRaw(uv_px, &uv_raw)) return false;
  if (to == PixelSpace::kRaw) {
    *uv_out_px = uv_raw;
    return true;
  }
  return camera(to).rawToRectified(uv_raw, uv_out_px);
}

}  // namespace oneshot_calib::core
