#include "oneshot_calib/odometry/devkit_files.h"

#include <cstdio>

#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {
namespace {

void writeBins(const std::string& path, const std::vector<BinnedError>& bins, bool rotation) {
  writeTextFile(path, [&](FILE* file) {
    for (const BinnedError& bin : bins) std::fprintf(file, "%f %f\n", bin.bin, rotation ? bin.r_err_rad_per_m : bin.t_err);
  });
}

}  // namespace

void writeSegmentErrors(const std::string& path, const std::vector<SegmentError>& errors) {
  writeTextFile(path, [&](FILE* file) {
    for (const SegmentError& e : errors) {
      std::fprintf(file, "%d %f %f %f %f\n", e.first_frame, e.r_err_rad_per_m, e.t_err, e.length_m, e.speed_m_per_s);
    }
  });
}

void writeBinnedErrors(const std::string& dir, const std::string& prefix, const std::vector<SegmentError>& errors) {
  const std::vector<BinnedError> by_length = errorsByLength(errors);
  const std::vector<BinnedError> by_speed = errorsBySpeed(errors);
  const std::string base = dir + "/" + prefix;
  writeBins(base + "_tl.txt", by_length, false);
  writeBins(base + "_rl.txt", by_length, true);
  writeBins(base + "_ts.txt", by_speed, false);
  writeBins(base + "_rs.txt", by_speed, true);
}

void writeStats(const std::string& path, const MeanError& mean) {
  writeTextFile(path, [&](FILE* file) { std::fprintf(file, "%f %f\n", mean.t_err, mean.r_err_rad_per_m); });
}

}  // namespace oneshot_calib::core
