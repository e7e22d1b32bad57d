#pragma once
/// Stage 4 of the detector: checkerboard corners as X-junctions of four segments
/// (two collinear H segments of opposite sign meeting two collinear V segments of
/// opposite sign), linked to their grid neighbours through the segments they share.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/detector_thread_pool.h"
#include "oneshot_calib/detection/edge_segments.h"

namespace oneshot_calib::core {

struct CornerCandidate {
  cv::Point2d position_px;  ///< estimate: intersection of the two segment pairs' lines
  /// Segment indices; at most one of the four is -1 (a side occluded or lost), but
  /// both of one edge for a short-side corner (short_side_corners.h).
  int left = -1, right = -1, up = -1, down = -1;
  /// Neighbouring corners (indices into the candidate list), -1 if none.
  int right_neighbour = -1, down_neighbour = -1;
  /// Sign of the left and up segments (the right and down ones have the other):
  /// true when the top-left quadrant is dark.
  bool positive = false;
  /// Squares too small along one axis for their short sides' segments
  /// (short_side_corners.h): the corner's neighbours across the short side, found by
  /// their long edges (-1 if none), and the distance to the nearer one [px], 0 if none.
  int across_right = -1, across_down = -1;
  double short_side_px = 0.0;
};

/// Two collinear segments of opposite sign meeting end to start.
struct Junction {
  int first = -1, second = -1;  ///< left / up segment, right / down segment
  cv::Point2d point_px;
  cv::Point2d direction;
  double min_length_px = 0.0;
};

/// Pairs H (or V) segments whose end meets the start of a collinear one of the
/// opposite sign, greedily by gap.
std::vector<Junction> findJunctions(const std::vector<EdgeSegment>& segments, bool horizontal,
                                    const DetectorOptions& options);

/// Finds X-junctions among the segments (options: max_end_gap_ratio,
/// max_segment_length_ratio, max_collinear_angle_deg). Each segment end takes part
/// in at most one corner. Where a junction finds no partner junction, a single
/// perpendicular segment ending at it makes a three-segment corner. With a pool and
/// threads > 1, the H and the V junctions are searched on two threads, then the second
/// finds the junctions' short-side neighbours while the first matches junctions into
/// corners (the same output).
std::vector<CornerCandidate> findCornerCandidates(const std::vector<EdgeSegment>& segments,
                                                  const DetectorOptions& options, DetectorThreadPool* pool = nullptr,
                                                  int threads = 1);

/// Sets right_neighbour / down_neighbour: two corners are neighbours when one's
/// right (down) segment is the other's left (up) segment, else when one is the
/// other's across_right (across_down) neighbour. Candidates flagged in `dropped`
/// take no part.
void linkCornerCandidates(std::vector<CornerCandidate>* corners, const std::vector<bool>& dropped, size_t segment_count);

}  // namespace oneshot_calib::core
