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

CameraFixes& FixedParameters::camera(int k) {
  return const_cast<CameraFixes&>(static_cast<const FixedParameters&>(*this).camera(k));
}

const CameraFixes& FixedParameters::camera(int k) const {
  switch (k) {
    case 0: return left;
    case 1: return right;
    case 2:
    case 3: return colour[k - 2];
    default:
      throw InvalidInputError("fixed parameters of camera " + std::to_string(k) + ": cameras 0 to " +
                              std::to_string(kMaxFixedCameras - 1) + " only");
  }
}

int CameraFixes::count() const {
  return static_cast<int>(std::count_if(values.begin(), values.end(), [](const auto& v) { return v.has_value(); }));
}

}  // namespace oneshot_calib::core
