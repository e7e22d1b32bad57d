#include "oneshot_calib/calibration/multi_camera_board_influence.h"

#include <limits>
#include <string>

#include "oneshot_calib/calibration/multi_camera_adjustment.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/geometry/multi_camera_calibration.h"

namespace oneshot_calib::core {
namespace {

bool sees(const MultiCameraTarget& target, int camera) {
  for (const MultiCameraObservation& view : target.observations)
    if (view.camera == camera) return true;
  return false;
}

/// Throws CalibrationError, as checkTargetCounts does for a pair, when the targets but
/// `left_out` leave a camera fewer than two placements or none shared with camera 0.
void checkRemaining(const std::vector<MultiCameraTarget>& targets, int left_out, int cameras) {
  for (int k = 0; k < cameras; ++k) {
    int seen = 0, shared = 0;
    for (size_t i = 0; i < targets.size(); ++i) {
      if (static_cast<int>(i) == left_out || !sees(targets[i], k)) continue;
      ++seen;
      shared += sees(targets[i], 0);
    }
    if (seen < 2)
      throw CalibrationError("camera " + kittiCameraNumber(k) + " sees " + std::to_string(seen) +
                             " board(s) without it; a calibration needs at least two");
    if (k > 0 && shared == 0)
      throw CalibrationError("no board without it is seen by cameras 00 and " + kittiCameraNumber(k));
  }
}

}  // namespace

std::vector<std::vector<BoardInfluence>> multiCameraLeaveOneBoardOut(const MultiCameraTargets& targets,
                                                                     const MultiCameraParameters& solution,
                                                                     const CalibrationOptions& options,
                                                                     bool weighted) {
  const int cameras = solution.cameras();
  std::vector<Eigen::VectorXd> reference;
  for (int k = 1; k < cameras; ++k) reference.push_back(reportedValues(solution.pair(k, targets.links[k - 1]), true));
  std::vector<std::vector<BoardInfluence>> influences(cameras - 1);
  for (size_t i = 0; i < targets.targets.size(); ++i) {
    std::vector<BoardInfluence> removal(cameras - 1);
    try {
      checkRemaining(targets.targets, static_cast<int>(i), cameras);
      MultiCameraParameters parameters = solution;
      MultiCameraAdjustment adjustment(targets.targets, options, weighted, &parameters, static_cast<int>(i));
      adjustment.solve();
      for (int k = 1; k < cameras; ++k) {
        removal[k - 1].shift = reportedValues(parameters.pair(k, targets.links[k - 1]), true) - reference[k - 1];
        removal[k - 1].solved = true;
      }
    } catch (const CalibrationError& e) {
      for (int k = 1; k < cameras; ++k) {
        removal[k - 1].reason = e.what();
        removal[k - 1].shift =
            Eigen::VectorXd::Constant(reference[k - 1].size(), std::numeric_limits<double>::quiet_NaN());
      }
    }
    for (int k = 1; k < cameras; ++k) {
      removal[k - 1].target = static_cast<int>(i);
      influences[k - 1].push_back(removal[k - 1]);
    }
  }
  return influences;
}

std::vector<BoardInfluence> pairLeaveOneBoardOut(const std::vector<BoardInfluence>& placement_influences,
                                                 const std::vector<PairTargetLink>& links) {
  std::vector<BoardInfluence> influences;
  for (size_t j = 0; j < links.size(); ++j) {
    influences.push_back(placement_influences.at(links[j].target));
    influences.back().target = static_cast<int>(j);
  }
  return influences;
}

}  // namespace oneshot_calib::core
