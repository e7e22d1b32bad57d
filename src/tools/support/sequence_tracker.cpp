#include "sequence_tracker.h"

#include <chrono>
#include <optional>

#include "cpu_time.h"
#include "progress_bar.h"

namespace oneshot_calib::tools {
namespace {

double msSince(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

core::TrackSet trackSequence(StereoFrameSource& source, const core::StereoRectifier* rectifier,
                             const core::StereoRectification& reference, const core::OdometryFrontEndOptions& options,
                             bool progress, SequenceTiming* timing) {
  core::TrackSet tracks;
  tracks.size_rect_px = reference.size_rect_px;
  tracks.P_rect_00 = reference.P_rect_00;
  tracks.P_rect_01 = reference.P_rect_01;
  core::OdometryFrontEnd front_end(options);
  std::optional<ProgressBar> bar;
  if (progress) bar.emplace(source.size());
  cv::Mat left, right, left_rect, right_rect;
  for (int i = 0; i < source.size(); ++i) {
    const auto read_start = std::chrono::steady_clock::now();
    source.frame(i, &left, &right);
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = processCpuMs();
    timing->read_ms += msSince(read_start);
    if (rectifier != nullptr) {
      rectifier->rectify(left, right, &left_rect, &right_rect);
    } else {
      left_rect = left;
      right_rect = right;
    }
    timing->rectification_cpu_ms += processCpuMs() - cpu_start;
    tracks.frames.push_back(front_end.process(left_rect, right_rect, &timing->stages));
    timing->front_end_ms += msSince(start);
    timing->front_end_cpu_ms += processCpuMs() - cpu_start;
    if (bar) bar->update(i + 1);
  }
  if (tracks.size_rect_px.area() == 0) tracks.size_rect_px = left_rect.size();
  return tracks;
}

}  // namespace oneshot_calib::tools
