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

/// Appends the short-side corners of the H and V junctions `h`, `v` to *corners (which
/// holds the corners of the junctions already) and sets across_right, across_down and
/// short_side_px of every corner that has a neighbour across a short side.
void addShortSideCorners(const std::vector<EdgeSegment>& segments, const std::vector<Junction>& h,
                         const std::vector<Junction>& v, const DetectorOptions& options,
                         std::vector<CornerCandidate>* corners);

}  // namespace oneshot_calib::core
