#include "oneshot_calib/calibration/calibration_options_schema.h"

#include <cmath>
#include <sstream>

#include "oneshot_calib/io/calibration_validation.h"

namespace oneshot_calib::core {
namespace {

constexpr const char* kBaselineName = "baseline_m";

/// Throws InvalidInputError if `value` of the fixed parameter `name` is one no calibration
/// file could hold (the readers' checks, calibration_validation.h): focal lengths and the
/// baseline positive, the principal point finite, distortion within kMaxDistortionCoefficient.
void checkFixedValue(const std::string& name, double value) {
  std::string problem;
  if (name == kBaselineName || name.rfind("fx", 0) == 0 || name.rfind("fy", 0) == 0) {
    if (!(std::isfinite(value) && value > 0.0)) problem = "must be positive and finite";
  } else if (name.rfind("cx", 0) == 0 || name.rfind("cy", 0) == 0) {
    if (!std::isfinite(value)) problem = "must be finite";
  } else if (!(std::abs(value) <= kMaxDistortionCoefficient)) {
    problem = "must be finite and of magnitude at most " + optionText(kMaxDistortionCoefficient);
  }
  if (!problem.empty()) {
    throw InvalidInputError("option fixed: " + name + " = " + optionText(value) + " " + problem);
  }
}

}  // namespace

std::vector<std::string> fixableIntrinsicNames() {
  std::vector<std::string> names;
  for (int camera = 0; camera < kMaxFixedCameras; ++camera)
    for (int i = 0; i < kNumIntrinsics; ++i)
      names.push_back(intrinsicName(static_cast<Intrinsic>(i)) + std::to_string(camera));
  return names;
}

std::string optionText(const FixedParameters& fixed) {
  std::string text;
  const auto add = [&text](const std::string& name, double value) {
    text += (text.empty() ? "" : ",") + name + "=" + optionText(value);
  };
  for (int camera = 0; camera < kMaxFixedCameras; ++camera) {
    const CameraFixes& fixes = fixed.camera(camera);
    for (int i = 0; i < kNumIntrinsics; ++i) {
      const Intrinsic parameter = static_cast<Intrinsic>(i);
      if (fixes.isFixed(parameter)) add(intrinsicName(parameter) + std::to_string(camera), fixes.value(parameter));
    }
  }
  if (fixed.baseline_m) add(kBaselineName, *fixed.baseline_m);
  return text;
}

bool parseOptionText(const std::string& text, FixedParameters* fixed) {
  FixedParameters parsed;
  std::istringstream list(text);
  std::string entry;
  const std::vector<std::string> intrinsics = fixableIntrinsicNames();
  while (std::getline(list, entry, ',')) {
    const size_t equals = entry.find('=');
    if (equals == std::string::npos) return false;
    const std::string name = entry.substr(0, equals);
    double value = 0.0;
    if (!parseOptionText(entry.substr(equals + 1), &value)) return false;
    if (name == kBaselineName) {
      checkFixedValue(name, value);
      parsed.baseline_m = value;
      continue;
    }
    bool known = false;
    for (const std::string& candidate : intrinsics) known = known || candidate == name;
    if (!known) return false;
    checkFixedValue(name, value);
    CameraFixes& camera = parsed.camera(name.back() - '0');
    camera.fix(intrinsicFromName(name.substr(0, name.size() - 1)), value);
  }
  *fixed = parsed;
  return true;
}

std::string optionTextKind(const FixedParameters&) {
  return "NAME=VALUE,... (NAME: fx0 ... k30, fx1 ... k31, fx2 ... k33 for the colour cameras 02, 03, baseline_m)";
}

}  // namespace oneshot_calib::core
