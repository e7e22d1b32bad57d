// Detection JSON parser (detect_boards --json), through the JSON guard into
// cv::FileStorage. Detections it accepts must survive the round trip through toJson
// with the same boards.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/detection_json.h"

namespace core = oneshot_calib::core;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  core::ImageDetections detections;
  try {
    detections = core::detectionsFromJson(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const core::InvalidInputError&) {
    return 0;
  }
  const core::ImageDetections again = core::detectionsFromJson(core::toJson(detections));
  if (again.boards.size() != detections.boards.size() || again.width_px != detections.width_px) std::abort();
  for (size_t i = 0; i < again.boards.size(); ++i) {
    if (again.boards[i].corners_px.size() != detections.boards[i].corners_px.size()) std::abort();
  }
  return 0;
}
