#include "kitti_odometry_sequences.h"

#include <array>

#include "command_line.h"

namespace oneshot_calib::tools {
namespace {

constexpr std::array<KittiOdometrySequence, 11> kSequences = {{
    {"00", "2011_10_03", "2011_10_03_drive_0027", 0, 4540},
    {"01", "2011_10_03", "2011_10_03_drive_0042", 0, 1100},
    {"02", "2011_10_03", "2011_10_03_drive_0034", 0, 4660},
    {"03", "2011_09_26", "2011_09_26_drive_0067", 0, 800},
    {"04", "2011_09_30", "2011_09_30_drive_0016", 0, 270},
    {"05", "2011_09_30", "2011_09_30_drive_0018", 0, 2760},
    {"06", "2011_09_30", "2011_09_30_drive_0020", 0, 1100},
    {"07", "2011_09_30", "2011_09_30_drive_0027", 0, 1100},
    {"08", "2011_09_30", "2011_09_30_drive_0028", 1100, 5170},
    {"09", "2011_09_30", "2011_09_30_drive_0033", 0, 1590},
    {"10", "2011_09_30", "2011_09_30_drive_0034", 0, 1200},
}};

}  // namespace

const KittiOdometrySequence& kittiOdometrySequence(const std::string& sequence) {
  const std::string padded = sequence.size() == 1 ? "0" + sequence : sequence;
  for (const KittiOdometrySequence& s : kSequences)
    if (padded == s.sequence) return s;
  throw UsageError("sequence '" + sequence +
                   "' has no ground truth: the KITTI odometry ground truth covers sequences 00 to 10");
}

}  // namespace oneshot_calib::tools
