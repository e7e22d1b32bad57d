#pragma once
/// Stage 4 of the detector, second part: corners of squares too small along one axis
/// for their short sides to leave edge segments (strongly foreshortened boards, 4-6 px
/// along the short axis). Their long sides still meet in junctions; a junction that
/// takes part in no corner becomes a candidate with the short edge's two segments
/// missing, and junctions on neighbouring parallel long edges (opposite sign, side by
/// side, at most max_short_side_ratio of the long side apart: the segments' length plus
/// the junction's gap) are the corners'
/// neighbours across the short side (CornerCandidate::across_right / across_down).
/// The refiner locates such corners along their long edge (symmetric_corner_locator.h).
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/corner_graph.h"
#include "oneshot_calib/detection/edge_segments.h"

namespace oneshot_calib::core {

/// The nearest junction on either side of a junction, across its edge: the parallel long
/// edges of opposite sign at most max_short_side_ratio of the long side away (-1: none).
struct ShortSideNeighbours {
  int before = -1, after = -1;  ///< left / up neighbour, right / down neighbour
  double before_px = 0.0, after_px = 0.0;
};

/// Each junction's neighbours across its edge (`vertical`: V junctions, neighbours along
/// u). Needs the junctions only, not the corners: the detector finds them while it
/// matches the junctions into corners.
std::vector<ShortSideNeighbours> findShortSideNeighbours(const std::vector<EdgeSegment>& segments,
                                                         const std::vector<Junction>& junctions, bool vertical,
                                                         const DetectorOptions& options);

/// Appends the short-side corners of the H and V junctions `h`, `v` to *corners (which
/// holds the corners of the junctions already) and sets across_right, across_down and
/// short_side_px of every corner that has a neighbour across a short side; `across_h`,
/// `across_v`: findShortSideNeighbours of `h` and `v`.
void addShortSideCorners(const std::vector<EdgeSegment>& segments, const std::vector<Junction>& h,
                         const std::vector<Junction>& v, const std::vector<ShortSideNeighbours>& across_h,
                         const std::vector<ShortSideNeighbours>& across_v, std::vector<CornerCandidate>* corners);

}  // namespace oneshot_calib::core
