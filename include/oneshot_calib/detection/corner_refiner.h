#pragma once
/// Stage 6 of the detector: each corner as the intersection of its two edges,
/// each edge fitted by RANSAC to the edge points of the corner's two collinear
/// segments.
///
/// The fits are local (only the two segments adjacent to the corner, the points
/// near either end left out) and in a frame at the corner along the edge:
///   d(s) = a + b s [+ c s^2] [+ e sign(s)]
/// s along the edge, d across it. The quadratic term follows the lens's bending of
/// the edge, the step term the opposite shifts of the two halves of an edge under
/// over-exposure (white squares grow into black ones on both sides of the corner);
/// the corner lies on the mean curve a + b s + c s^2. Inliers must be near the
/// model and have a gradient perpendicular to the edge.
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/corner_graph.h"
#include "oneshot_calib/detection/edge_pixels.h"
#include "oneshot_calib/detection/edge_segments.h"
#include "oneshot_calib/detection/image_gradients.h"

namespace oneshot_calib::core {

struct RefinedCorner {
  cv::Point2d position_px;
  cv::Vec3d covariance_px2;  ///< (sxx, sxy, syy), propagated from the two fits' offsets
};

class CornerRefiner {
 private:
  /// An edge point in the local frame: s along the edge, d across it.
  struct Sample {
    double s, d;
    cv::Point2d gradient_dir;
  };
  /// The edge points of an edge's two segments, on either side of the corner: those
  /// of the segment before the corner (s < 0) first, then those of the one after it.
  struct EdgeSamples {
    std::vector<Sample> all;
    size_t lo_count = 0;      ///< all[0, lo_count) lie before the corner
    bool one_sided = false;   ///< one of the two segments is missing
    size_t hiCount() const { return all.size() - lo_count; }
  };

 public:
  /// Scratch buffers of refine(), kept between calls so that refining allocates
  /// nothing once they have grown; one per thread.
  struct Workspace {
    EdgeSamples samples;
    std::vector<std::pair<double, Sample>> scored;
    std::vector<char> inliers, trial_inliers;
    cv::Mat patch;
  };

  CornerRefiner(const ImageGradients& gradients, const EdgePixels& edges, const std::vector<EdgeSegment>& segments,
                const DetectorOptions& options);

  /// False if an edge has too few consistent points, the corner moves implausibly
  /// far from its candidate position, or its four quadrants do not alternate
  /// dark / bright as the corner's edge signs say. A corner with a missing segment
  /// fits that edge from one side only, as a straight line.
  bool refine(const CornerCandidate& candidate, RefinedCorner* out, Workspace* workspace) const;
  /// The same with buffers of its own.
  bool refine(const CornerCandidate& candidate, RefinedCorner* out) const;

 private:
  /// Edge model in a local frame (origin, t along the edge, n across it).
  struct EdgeFit {
    cv::Point2d origin, t, n;
    double a = 0, b = 0, c = 0;
    double var_a = 0;
  };
  /// Appends the points of `segment` (none if -1) in the local frame to samples->all,
  /// those nearer than the exclusion to either end of its span left out (a short
  /// segment keeps its two most central).
  void collectSamples(int segment, bool before, const cv::Point2d& origin, const cv::Point2d& t, const cv::Point2d& n,
                      Workspace* ws) const;
  /// Fits the edge through segments `before` and `after` (either may be -1) in the
  /// frame at `origin` along `t`: sampleEdge, findInliers, refitInliers.
  bool fitEdge(int before, int after, const cv::Point2d& origin, const cv::Point2d& t, EdgeFit* fit,
               Workspace* ws) const;
  /// Step 1: the two segments' usable points; false if too few for a fit.
  bool sampleEdge(int before, int after, const cv::Point2d& origin, const cv::Point2d& t, const cv::Point2d& n,
                  Workspace* ws) const;
  /// Step 2: RANSAC on the straight model (with a step when both sides have two
  /// points); false if no trial gathers as many inliers as the model has terms.
  /// The best trial's inliers are left in ws->inliers.
  bool findInliers(const cv::Point2d& t, const cv::Point2d& n, cv::RNG& rng, Workspace* ws) const;
  /// Step 3: least squares through the inliers with the full model (step, bend) that
  /// they support; false if one side has no inlier left or the fit is degenerate.
  bool refitInliers(const Workspace& ws, EdgeFit* fit) const;
  static bool intersect(const EdgeFit& h, const EdgeFit& v, const cv::Point2d& start, RefinedCorner* out);
  /// A short-side corner (short_side_corners.h), or one whose short edge's fit failed:
  /// its long edge (the longer of the two with both segments, of those whose segments
  /// are at most 6 times the short side long: not a stray edge's) fitted as any edge, the
  /// corner along it by the intensity's point symmetry (symmetric_corner_locator.h).
  bool refineAlongLongEdge(const CornerCandidate& c, RefinedCorner* out, Workspace* ws) const;
  cv::Point2d direction(int segment) const;
  /// Whether the quadrants around p, half a square side along t_h and t_v (at least
  /// min_reach_px), are dark and bright as the candidate's sign says: by a margin
  /// (min_gradient, a quarter of their range) if with_margin, else at all.
  bool quadrantsAlternate(const CornerCandidate& c, const cv::Point2d& p, const cv::Point2d& t_h,
                          const cv::Point2d& t_v, bool with_margin, cv::Mat* patch, double min_reach_px = 0.0) const;

  const ImageGradients& gradients_;
  const EdgePixels& edges_;
  const std::vector<EdgeSegment>& segments_;
  DetectorOptions options_;
};

}  // namespace oneshot_calib::core
