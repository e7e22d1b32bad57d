#pragma once
/// Stage 6 of the detector, second part (after the grids of stage 5): grids extended by
/// whole rows and columns predicted from their own corners. A board found short of a
/// row or a column (a corner of it lost before any candidate: the two segments of its
/// long edge not paired into a junction, most often on foreshortened boards of 4-6 px
/// squares; or its candidate dropped) is completed where every corner of the next row
/// (column) is found: a refined candidate of the expected sign near the grid's
/// prediction (quadratic extrapolation from the three corners before it along the grid
/// line), else a corner refined from the segments ending and starting at the
/// prediction (at least one collinear pair along the grid's lines, the grid standing
/// in for the junction's gap and lateral tests), by the refiner as any candidate
/// (corner_refiner.h: the long edge and the point symmetry where the short edge has no
/// segments). A grid that takes a corner of another grid absorbs it (the other is
/// dropped: two partial views of one board).
#include <vector>

#include "oneshot_calib/detection/corner_refiner.h"
#include "oneshot_calib/detection/grid_assembler.h"

namespace oneshot_calib::core {

/// What complete() works in, kept between calls by a detector (board_detector.cpp) so
/// that a call allocates little once they have grown.
struct GridCompleterBuffers {
  std::vector<int> owner;    ///< per candidate, the grid holding it, -1 if none
  std::vector<char> removed;  ///< per grid, absorbed by another
  std::vector<int> order;    ///< the grids, largest first
  /// Per corner of the line being added: the candidate found (-1 none, <= -2 the
  /// located corner -2 - i), the prediction, the grid's steps to the next row and
  /// column, the sign.
  std::vector<int> found;
  std::vector<cv::Point2d> predicted, steps_r, steps_c;
  std::vector<char> positives;
  std::vector<std::pair<CornerCandidate, RefinedCorner>> located;
  std::vector<int> corners;  ///< the extended grid's corners
};

class GridCompleter {
 public:
  /// `smoothed`: the detector's smoothed image (ImageGradients::smoothed); the dark and
  /// the bright squares around a new corner differ by at least options.min_gradient.
  GridCompleter(const cv::Mat& smoothed, const std::vector<EdgeSegment>& segments, const CornerRefiner& refiner,
                const DetectorOptions& options);

  /// Extends every grid of *grids while a side extends, largest grids first. Corners
  /// refined here are appended to *candidates, *refined and *dropped (as kept).
  void complete(std::vector<CornerCandidate>* candidates, std::vector<RefinedCorner>* refined,
                std::vector<char>* dropped, std::vector<CornerGrid>* grids, CornerRefiner::Workspace* ws,
                GridCompleterBuffers* buffers) const;

 private:
  struct Context;
  /// Extends `grid` by one row or column at `side` (0 top, 1 bottom, 2 left, 3 right);
  /// false (grid unchanged) unless every corner of it is found.
  bool extend(CornerGrid* grid, int side, Context* context) const;
  /// Whether the four squares around `p` (their centres' nearest pixels) are dark and
  /// bright as a corner of sign `positive` has them.
  bool squaresAlternate(const cv::Point2d& p, bool positive, const cv::Point2d& along_c,
                        const cv::Point2d& along_r) const;
  /// A corner of sign `positive` refined from the segments meeting at `p`; `along_c`,
  /// `along_r` the grid's steps to the next column and row there [px]. False if no
  /// collinear pair of segments meets there or the refiner rejects it.
  bool locate(const cv::Point2d& p, bool positive, const cv::Point2d& along_c, const cv::Point2d& along_r,
              Context* context, RefinedCorner* out, CornerCandidate* candidate) const;

  const cv::Mat& smoothed_;
  const std::vector<EdgeSegment>& segments_;
  const CornerRefiner& refiner_;
  const DetectorOptions& options_;
};

}  // namespace oneshot_calib::core
