#pragma once
/// Multi-checkerboard detector: corners as intersections of lines fitted to the
/// edges of the squares (Cvisic et al., ECMR 2021), every board in the image at
/// once, without being told board sizes.
///
/// Pipeline, one stage per file:
///   image_gradients  -> float image, 5x5 Gaussian, Sobel, magnitude
///   edge_pixels      -> threshold, non-maximum suppression, sub-pixel edge points
///                       classed H+/H-/V+/V- by gradient direction and sign
///   edge_segments    -> connected same-class edge points, one segment per square side
///   corner_graph     -> X-junctions of four segments = corner candidates, linked into
///                       a grid graph through the segments they share
///   short_side_corners -> candidates from the long sides' junctions where the short
///                       sides leave no segments, linked across the short side
///   grid_assembler   -> integer grid coordinates, consistency checks, full rectangles
///   grid_completer   -> grids extended by the rows and columns predicted from them
///   corner_refiner   -> RANSAC fit of each corner's two lines (local, curvature-aware),
///                       intersection and its covariance; short-side corners along
///                       their long edge (symmetric_corner_locator)
///   junction_model_refiner -> corners of small squares by a 2-D blurred X-junction fit
///   grid_consistency -> corners that disagree with their grid neighbours
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/board.h"
#include "oneshot_calib/detection/grid_consistency.h"
#include "oneshot_calib/detection/junction_model_refiner.h"

namespace oneshot_calib::core {

/// Options of the detector; units in the names or comments.
struct DetectorOptions {
  /// Sigma of the 5x5 Gaussian applied before the Sobel filter [px].
  double gaussian_sigma_px = 0.8;
  /// Edge pixels need a gradient magnitude of at least this [grey levels / px].
  double min_gradient = 8.0;
  /// Segments shorter than this are dropped [px].
  double min_segment_length_px = 1.5;
  /// Two collinear segments meeting at a corner may differ in length by this factor.
  double max_segment_length_ratio = 3.0;
  /// Ends of two segments meeting at a corner may be max_end_gap_px plus
  /// max_end_gap_ratio times the shorter segment's length apart [px].
  double max_end_gap_px = 3.0;
  double max_end_gap_ratio = 0.6;
  /// Segments meeting at a corner must be collinear within this angle [deg].
  double max_collinear_angle_deg = 25.0;
  /// Edge points closer than this to the corner (along the line) are not used in
  /// its line fits: the X-junction itself blurs them [px].
  double corner_exclusion_px = 2.0;
  /// RANSAC line fit: iterations and inlier distance [px].
  int ransac_iterations = 40;
  double ransac_inlier_px = 0.35;
  /// Inliers' gradient must be perpendicular to the line within this angle [deg].
  double max_gradient_angle_deg = 20.0;
  /// Fit a quadratic (lens-bent) edge instead of a straight line when each side of
  /// the corner has at least curvature_min_points edge points.
  bool fit_curvature = true;
  int curvature_min_points = 6;
  /// Corner covariance model (corner_refiner.h): each edge offset's variance is its
  /// least-squares variance from the fit's residuals times edge_noise_correlation
  /// (neighbouring edge points share their noise through the Gaussian and the Sobel
  /// filter, the fit counts them as independent), plus edge_model_error_px squared
  /// (what the edge model leaves: pixel phase, quantisation, the junction) [px].
  /// Measured against rendered truth, docs/detector.md.
  double edge_noise_correlation = 4.0;
  double edge_model_error_px = 0.012;
  /// Corners of squares too small along one axis for their short sides' segments
  /// (short_side_corners.h): candidates from junctions of the long sides alone, linked
  /// to the junctions on the neighbouring parallel long edges at most
  /// max_short_side_ratio times the long side (the segments' mean length plus the
  /// junction's gap) away, and located along
  /// their long edge by the intensity's point symmetry (symmetric_corner_locator.h),
  /// as are corners whose short edge's fit fails.
  bool short_side_corners = true;
  double max_short_side_ratio = 1.2;
  /// Extend each grid by whole rows and columns predicted from its corners, each corner
  /// a kept candidate near the prediction or refined from the segments meeting there
  /// (grid_completer.h): boards found short of a row or a column.
  bool complete_grids = true;
  /// Replace corners that disagree with their row and column neighbours by the
  /// grid's prediction (grid_consistency.h).
  bool repair_grid_outliers = true;
  /// Smallest board returned [inner corners].
  int min_rows = 3;
  int min_cols = 3;
  /// Threads of the detector: stages 1 and 2 in horizontal bands, stage 6 one
  /// candidate at a time; 0: one per core. The output is the same, to the last bit,
  /// for any number of threads. The helper threads are kept between calls.
  int detector_threads = 0;
  /// The junction-model stage (junction_model_refiner.h), before grid consistency.
  JunctionModelOptions junction_model;
  /// The grid-consistency stage (with repair_grid_outliers).
  GridConsistencyOptions grid_consistency;
};

/// Wall time of each stage of one detect() call [ms], and the page faults (minor and
/// major) the process took meanwhile (getrusage, all threads of the process).
struct DetectorTimings {
  double gradients_ms = 0.0;   ///< stage 1
  double edge_pixels_ms = 0.0; ///< stage 2
  double segments_ms = 0.0;    ///< stage 3
  double candidates_ms = 0.0;  ///< stage 4: corner candidates
  double refine_ms = 0.0;      ///< stage 6
  double boards_ms = 0.0;      ///< linking, stages 5, 7 and 8
  long gradients_faults = 0, edge_pixels_faults = 0, segments_faults = 0, candidates_faults = 0, refine_faults = 0,
       boards_faults = 0;
};

/// Buffers a detector keeps between calls (board_detector.cpp).
struct DetectorWorkspace;

class BoardDetector {
 public:
  explicit BoardDetector(const DetectorOptions& options = DetectorOptions());

  /// Detects every board in a grey image (CV_8UC1, CV_16UC1 or CV_32FC1).
  /// Boards are sorted by centroid u and numbered from 0 in that order.
  /// Throws InvalidInputError on an empty image or an unsupported type.
  /// The full-size images and the refiner's buffers are kept for the next call, so a
  /// detector reused on images of one size allocates no new image; a call made while
  /// another is running (other thread, or a copy of this detector) uses buffers of its own.
  /// With `timings`, the wall time and page faults of each stage.
  std::vector<Board> detect(const cv::Mat& grey, DetectorTimings* timings = nullptr) const;

  const DetectorOptions& options() const { return options_; }

 private:
  /// Stage 7 on every corner of `boards`, the threads of `ws` sharing the corners.
  void refineJunctions(const cv::Mat& grey, std::vector<Board>* boards, DetectorWorkspace* ws) const;

  DetectorOptions options_;
  std::shared_ptr<DetectorWorkspace> workspace_;
};

}  // namespace oneshot_calib::core
