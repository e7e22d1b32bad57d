#include "oneshot_calib/calibration/frame_combiner.h"

#include <cmath>
#include <limits>
#include <numeric>

namespace oneshot_calib::core {
namespace {

double maxCornerDistance(const Board& a, const Board& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.corners_px.size(); ++i) worst = std::max(worst, cv::norm(a.corners_px[i] - b.corners_px[i]));
  return worst;
}

/// For each board of `reference`, the index of the board of `boards` showing it at the
/// same place (same size, every corner within threshold_px); empty if some board has
/// no such counterpart or the counts differ.
std::vector<int> staticCounterparts(const std::vector<Board>& reference, const std::vector<Board>& boards,
                                    double threshold_px) {
  if (reference.size() != boards.size()) return {};
  std::vector<int> counterpart(reference.size(), -1);
  std::vector<bool> used(boards.size(), false);
  for (size_t i = 0; i < reference.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < boards.size(); ++j) {
      if (used[j] || boards[j].rows != reference[i].rows || boards[j].cols != reference[i].cols) continue;
      const double distance = maxCornerDistance(reference[i], boards[j]);
      if (distance < threshold_px && distance < best) {
        best = distance;
        counterpart[i] = static_cast<int>(j);
      }
    }
    if (counterpart[i] < 0) return {};
    used[counterpart[i]] = true;
  }
  return counterpart;
}

/// Averages boards[member][counterparts[member][i]] into board i of `combined`.
void averageBoards(const std::vector<const std::vector<Board>*>& members,
                   const std::vector<std::vector<int>>& counterparts, std::vector<Board>* combined) {
  const double n = static_cast<double>(members.size());
  for (size_t i = 0; i < combined->size(); ++i) {
    Board& board = (*combined)[i];
    bool has_covariances = true;
    for (size_t m = 0; m < members.size(); ++m)
      has_covariances = has_covariances && !(*members[m])[counterparts[m][i]].covariances_px2.empty();
    board.covariances_px2.assign(has_covariances ? board.corners_px.size() : 0, cv::Vec3d(0, 0, 0));
    std::fill(board.corners_px.begin(), board.corners_px.end(), cv::Point2d(0, 0));
    for (size_t m = 0; m < members.size(); ++m) {
      const Board& source = (*members[m])[counterparts[m][i]];
      for (size_t k = 0; k < board.corners_px.size(); ++k) {
        board.corners_px[k] += source.corners_px[k] * (1.0 / n);
        if (has_covariances) board.covariances_px2[k] += source.covariances_px2[k] * (1.0 / (n * n));
      }
    }
  }
}

std::vector<int> identity(size_t n) {
  std::vector<int> indices(n);
  std::iota(indices.begin(), indices.end(), 0);
  return indices;
}

struct Group {
  std::vector<int> frames;
  std::vector<std::vector<int>> left_counterparts;
  std::vector<std::vector<int>> right_counterparts;
};

}  // namespace

std::vector<CombinedFrame> combineStaticFrames(const std::vector<CalibrationFrame>& frames, double threshold_px) {
  std::vector<Group> groups;
  for (int f = 0; f < static_cast<int>(frames.size()); ++f) {
    bool joined = false;
    for (Group& group : groups) {
      if (threshold_px <= 0.0) break;
      const CalibrationFrame& reference = frames[group.frames.front()];
      if (reference.left_size_px != frames[f].left_size_px || reference.right_size_px != frames[f].right_size_px)
        continue;
      std::vector<int> left = staticCounterparts(reference.left, frames[f].left, threshold_px);
      std::vector<int> right = staticCounterparts(reference.right, frames[f].right, threshold_px);
      if (left.size() != reference.left.size() || right.size() != reference.right.size()) continue;
      group.frames.push_back(f);
      group.left_counterparts.push_back(std::move(left));
      group.right_counterparts.push_back(std::move(right));
      joined = true;
      break;
    }
    if (joined) continue;
    Group group;
    group.frames.push_back(f);
    group.left_counterparts.push_back(identity(frames[f].left.size()));
    group.right_counterparts.push_back(identity(frames[f].right.size()));
    groups.push_back(std::move(group));
  }
  std::vector<CombinedFrame> combined;
  for (const Group& group : groups) {
    CombinedFrame out;
    out.source_frames = group.frames;
    out.frame = frames[group.frames.front()];
    if (group.frames.size() > 1) {
      std::vector<const std::vector<Board>*> lefts, rights;
      for (int f : group.frames) {
        lefts.push_back(&frames[f].left);
        rights.push_back(&frames[f].right);
      }
      averageBoards(lefts, group.left_counterparts, &out.frame.left);
      averageBoards(rights, group.right_counterparts, &out.frame.right);
    }
    combined.push_back(std::move(out));
  }
  return combined;
}

}  // namespace oneshot_calib::core
