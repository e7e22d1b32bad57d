#include "synthetic_frames.h"

#include <algorithm>
#include <sstream>

#include "command_line.h"

#include "oneshot_calib/simulation/scene_layout.h"
#include "oneshot_calib/simulation/scene_renderer.h"

namespace oneshot_calib::tools {

const std::vector<ImagingCondition>& standardImagingConditions() {
  static const std::vector<ImagingCondition> conditions = {
      {"nominal", 0.7, 1.5, 1.0, 10.0},
      {"blurred", 1.3, 3.0, 1.0, 10.0},
      {"overexposed", 0.7, 1.5, 1.6, 10.0},
      {"rolled", 0.7, 1.5, 1.0, 30.0},
  };
  return conditions;
}

std::vector<ImagingCondition> imagingConditions(const std::string& names) {
  // Selectable by name only (no standard condition of the benchmarks' tables).
  static const std::vector<ImagingCondition> by_name_only = {
      {"blur1", 1.0, 1.5, 1.0, 10.0},
  };
  std::vector<ImagingCondition> selected;
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    const auto named = [&](const ImagingCondition& c) { return c.name == name; };
    const std::vector<ImagingCondition>& all = standardImagingConditions();
    const auto it = std::find_if(all.begin(), all.end(), named);
    const auto other = std::find_if(by_name_only.begin(), by_name_only.end(), named);
    if (it == all.end() && other == by_name_only.end()) throw UsageError("unknown condition '" + name + "'");
    selected.push_back(it != all.end() ? *it : *other);
  }
  if (selected.empty()) throw UsageError("--conditions needs at least one name");
  return selected;
}

std::vector<SyntheticFrame> renderStereoFrames(const ImagingCondition& condition, std::uint64_t seed,
                                               const core::LayoutOptions& base) {
  core::LayoutOptions layout = base;
  layout.seed = seed;
  layout.max_roll_deg = condition.max_roll_deg;
  core::RenderOptions render;
  render.seed = seed;
  render.blur_sigma_px = condition.blur_sigma_px;
  render.noise_sigma = condition.noise_sigma;
  render.gain = condition.gain;
  render.supersampling = condition.supersampling;
  const core::Scene scene = core::makeKittiLikeScene(layout);
  const core::GroundTruth truth = core::makeGroundTruth(scene, render);
  std::vector<SyntheticFrame> frames;
  for (const core::CameraId camera : core::kStereoCameras) {
    SyntheticFrame frame;
    frame.seed = seed;
    frame.camera = camera;
    frame.rig = scene.rig;
    frame.image = core::renderView(scene, camera, render);
    frame.truth = core::trueBoardsInImage(truth, camera);
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace oneshot_calib::tools
