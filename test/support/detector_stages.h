#pragma once
/// The detector's stages 1-4 run one after the other on an image, each result kept,
/// for tests of a single stage on the output of the ones before it.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/corner_graph.h"
#include "oneshot_calib/detection/edge_pixels.h"
#include "oneshot_calib/detection/edge_segments.h"
#include "oneshot_calib/detection/image_gradients.h"

namespace oneshot_calib::core::test {

/// Gradients, edge pixels, segments and corner candidates of an image, computed with
/// the given detector options (the defaults unless told).
struct DetectorStages {
  DetectorOptions options;
  ImageGradients gradients;
  EdgePixels edges;
  std::vector<EdgeSegment> segments;
  std::vector<CornerCandidate> candidates;

  explicit DetectorStages(const cv::Mat& image, const DetectorOptions& detector_options = DetectorOptions())
      : options(detector_options) {
    gradients = computeImageGradients(image, options.gaussian_sigma_px);
    edges = extractEdgePixels(gradients, options.min_gradient);
    segments = groupEdgeSegments(edges, options.min_segment_length_px);
    candidates = findCornerCandidates(segments, options);
  }
};

}  // namespace oneshot_calib::core::test
