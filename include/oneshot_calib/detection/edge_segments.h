#pragma once
/// Stage 3 of the detector: adjacent same-class edge pixels grouped into segments,
/// ideally one per square side (the edge's sign flips at every checkerboard
/// corner, so the sides of neighbouring squares fall into different segments).
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/detector_thread_pool.h"
#include "oneshot_calib/detection/edge_pixels.h"

namespace oneshot_calib::core {

struct EdgeSegment {
  EdgeClass edge_class = EdgeClass::HPos;
  std::vector<int> pixels;   ///< indices into EdgePixels::pixels
  cv::Point2d centroid_px;
  cv::Point2d direction;     ///< unit, pointing to +u for H segments, +v for V segments
  cv::Point2d start_px;      ///< extreme point on the fitted line, low end (left / top)
  cv::Point2d end_px;        ///< high end (right / bottom)
  double length_px = 0.0;
};

/// Groups 8-connected edge pixels of the same class and fits each group's line by
/// principal components. Groups shorter than min_length_px are dropped.
std::vector<EdgeSegment> groupEdgeSegments(const EdgePixels& edges, double min_length_px);

/// What groupEdgeSegments works in, kept between calls by a detector: the union-find
/// arrays, every group of pixels before the length test (the vector only grows) and
/// the output segments of earlier calls beyond the current output's size, all with
/// their pixel lists' memory, so that a call on a similar image allocates nothing.
struct EdgeSegmentBuffers {
  std::vector<int> parent, size_of_root, segment_of_root;
  std::vector<int> band_start;  ///< the first pixel of each band of rows the threads join in
  std::vector<std::vector<int>> core_pixels;  ///< one per thread
  std::vector<EdgeSegment> groups;
  std::vector<EdgeSegment> spare;
};
/// The same into *segments (replacing its contents; its elements' memory is reused),
/// in the given buffers. With a pool and threads > 1, the pixels are joined in that many
/// bands of rows (then across the bands' borders) and the groups' line fits are split
/// among that many threads (the same output).
void groupEdgeSegments(const EdgePixels& edges, double min_length_px, EdgeSegmentBuffers* buffers,
                       std::vector<EdgeSegment>* segments, DetectorThreadPool* pool = nullptr, int threads = 1);

}  // namespace oneshot_calib::core
