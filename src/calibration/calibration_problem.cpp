#include "oneshot_calib/calibration/calibration_problem.h"

#include <algorithm>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {
constexpr const char* kIntrinsicNames[kNumIntrinsics] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
}

const char* intrinsicName(Intrinsic parameter) { return kIntrinsicNames[static_cast<int>(parameter)]; }

Intrinsic intrinsicFromName(const std::string& name) {
  for (int i = 0; i < kNumIntrinsics; ++i)
    if (name == kIntrinsicNames[i]) return static_cast<Intrinsic>(i);
  throw InvalidInputError("unknown intrinsic parameter '" + name + "' (expected fx, fy, cx, cy, k1, k2, p1, p2, k3)");
}

CameraFixes& CameraFixes::fix(Intrinsic parameter, double value) {
  values[static_cast<int>(parameter)] = value;
  return *this;
}

int CameraFixes::count() const {
  return static_cast<int>(std::count_if(values.begin(), values.end(), [](const auto& v) { return v.has_value(); }));
}

}  // namespace oneshot_calib::core
