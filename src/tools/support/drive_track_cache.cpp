#include "drive_track_cache.h"

#include <cstdio>
#include <filesystem>

#include "oneshot_calib/geometry/stereo_rectifier.h"
#include "oneshot_calib/odometry/odometry_options_schema.h"
#include "oneshot_calib/odometry/track_file.h"
#include "oneshot_calib/refinement/candidate_cache.h"
#include "sequence_tracker.h"

namespace fs = std::filesystem;

namespace oneshot_calib::tools {

std::string cachedDriveTracks(const DriveSource& drive, const core::StereoCalibration& reference,
                              const std::string& reference_text, const core::OdometryFrontEndOptions& options,
                              const std::string& cache_dir) {
  std::string key = core::contentHash(reference_text);
  for (const ImagePairPaths& frame : drive.frames) key += fs::absolute(frame.left).string() + "\n" + fs::absolute(frame.right).string() + "\n";
  core::OdometryFrontEndOptions copy = options;
  core::forEachOption(copy, [&](const core::OptionSpec& spec, const auto& field) {
    key += std::string(spec.name) + "=" + core::optionValueText(spec, field) + "\n";
  });
  const fs::path path = fs::path(cache_dir) / "tracks" / (core::contentHash(key) + ".tracks");
  if (fs::exists(path)) {
    std::printf("drive %s: front end cached (%s)\n", drive.name.c_str(), path.string().c_str());
    return path.string();
  }
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  if (error) throw core::IoError(path.parent_path().string() + ": cannot create directory");
  std::printf("drive %s: front end on %zu frames under the reference calibration\n", drive.name.c_str(),
              drive.frames.size());
  std::fflush(stdout);
  StereoFrameSource source(drive.frames);
  const core::StereoRectifier rectifier(reference);
  SequenceTiming timing;
  const core::TrackSet tracks = trackSequence(source, &rectifier, reference.rectification, options, true, &timing);
  core::writeTrackFile(path.string(), tracks);
  std::printf("drive %s: front end %.1f ms a frame\n", drive.name.c_str(),
              timing.front_end_ms / std::max<size_t>(1, drive.frames.size()));
  return path.string();
}

}  // namespace oneshot_calib::tools
