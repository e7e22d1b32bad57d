// JunctionModelRefiner: the 2-D blurred X-junction model on supersampled, blurred,
// pixel-integrated renders of non-perpendicular junctions and of a sheared board of
// small squares, against their exact corners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/junction_model_refiner.h"

namespace oneshot_calib::core {
namespace {

constexpr int kSuper = 16;  ///< samples per pixel along each axis

/// Renders `pattern(u, v)` (true for the bright level) at kSuper x kSuper samples per
/// pixel, blurs it by blur_px (Gaussian) and integrates each pixel: 60 dark, 180
/// bright, times gain, clipped and rounded to 8 bits.
template <typename Pattern>
cv::Mat render(int width, int height, double blur_px, double gain, Pattern pattern) {
  cv::Mat1f fine(height * kSuper, width * kSuper);
  for (int y = 0; y < fine.rows; ++y)
    for (int x = 0; x < fine.cols; ++x) {
      const double u = (x + 0.5) / kSuper - 0.5, v = (y + 0.5) / kSuper - 0.5;
      fine(y, x) = pattern(u, v) ? 180.0f : 60.0f;
    }
  const double s = blur_px * kSuper;
  const int half = static_cast<int>(std::ceil(4.0 * s));
  cv::GaussianBlur(fine, fine, cv::Size(2 * half + 1, 2 * half + 1), s, s, cv::BORDER_REFLECT);
  cv::Mat1f coarse;
  cv::resize(fine, coarse, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  cv::Mat out;
  coarse.convertTo(out, CV_8U, gain);
  return out;
}

/// Edge directions (unit) at angles deg from +u.
cv::Point2d unit(double deg) {
  const double r = deg * M_PI / 180.0;
  return {std::cos(r), std::sin(r)};
}

TEST(JunctionModelRefiner, RecoversANonPerpendicularBlurredJunction) {
  const cv::Point2d corner(20.37, 19.71);
  const JunctionModelOptions options;
  for (const double gain : {1.0, 1.6}) {
    for (const double angle_deg : {90.0, 62.0, 118.0}) {
      const cv::Point2d e0 = unit(8.0), e1 = unit(8.0 + angle_deg);
      const cv::Point2d n0(-e0.y, e0.x), n1(-e1.y, e1.x);
      const cv::Mat image = render(40, 40, 1.3, gain, [&](double u, double v) {
        const cv::Point2d d(u - corner.x, v - corner.y);
        return (n0.dot(d) > 0) == (n1.dot(d) > 0);
      });
      const JunctionModelRefiner refiner(image, options);
      // Started 0.3 px off, the edges 4 deg off.
      const cv::Point2d dirs[2] = {unit(12.0), unit(4.0 + angle_deg)};
      JunctionFit fit;
      ASSERT_TRUE(refiner.fit(corner + cv::Point2d(0.25, -0.17), dirs, 6.0, &fit)) << angle_deg;
      const double error_px = std::hypot(fit.position_px.x - corner.x, fit.position_px.y - corner.y);
      std::printf("[ measured ] gain %.1f, angle %5.1f deg: error %.4f px, sigma %.3f px, residual %.3f, clipped %d, "
                  "predicted sigma %.4f px\n",
                  gain, angle_deg, error_px, fit.blur_sigma_px, fit.residual_rms, fit.clipped,
                  std::sqrt(fit.covariance_px2[0]));
      EXPECT_LT(error_px, 0.01);
      EXPECT_NEAR(fit.blur_sigma_px, std::sqrt(1.3 * 1.3 + 1.0 / 12.0), 0.1);
      EXPECT_EQ(fit.clipped, gain > 1.0);
    }
  }
}

TEST(JunctionModelRefiner, RejectsAStraightEdgeAndTheImageBorder) {
  const cv::Mat edge = render(30, 30, 1.0, 1.0, [](double u, double) { return u > 15.2; });
  const JunctionModelRefiner refiner(edge, JunctionModelOptions());
  const cv::Point2d dirs[2] = {unit(0.0), unit(90.0)};
  JunctionFit fit;
  EXPECT_FALSE(refiner.fit({15.2, 15.0}, dirs, 5.0, &fit));  // no second edge: no fixed corner
  EXPECT_FALSE(refiner.fit({3.0, 15.0}, dirs, 5.0, &fit));   // the window leaves the image
}

/// A board of 9 x 11 squares of `side_px` sheared so that its edges meet at
/// angle_deg, blurred by 1.3 px, noise-free; its 8 x 10 inner corners.
struct ShearedBoard {
  cv::Mat image;
  std::vector<cv::Point2d> corners;
  ShearedBoard(double side_px, double angle_deg) {
    const cv::Point2d origin(14.23, 12.61), a = side_px * unit(3.0), b = side_px * unit(3.0 + angle_deg);
    const double det = a.x * b.y - a.y * b.x;
    image = render(static_cast<int>(11 * side_px + 30), static_cast<int>(9 * side_px + 30), 1.3, 1.0,
                   [&](double u, double v) {
                     const cv::Point2d d(u - origin.x, v - origin.y);
                     const double i = (d.x * b.y - d.y * b.x) / det, j = (a.x * d.y - a.y * d.x) / det;
                     if (i < 0 || j < 0 || i > 11 || j > 9) return true;  // white margin
                     return (static_cast<int>(std::floor(i)) + static_cast<int>(std::floor(j))) % 2 == 1;
                   });
    for (int r = 1; r <= 8; ++r)
      for (int c = 1; c <= 10; ++c) corners.push_back(origin + c * a + r * b);
  }
};

/// RMS distance from each true corner to the nearest detected one (within 1 px), and
/// how many were found.
double cornerRms(const std::vector<Board>& boards, const std::vector<cv::Point2d>& truth, int* found) {
  double sum = 0.0;
  *found = 0;
  for (const cv::Point2d& t : truth) {
    double best = 1.0;
    for (const Board& b : boards)
      for (const cv::Point2d& p : b.corners_px) best = std::min(best, std::hypot(p.x - t.x, p.y - t.y));
    if (best < 1.0) {
      sum += best * best;
      ++*found;
    }
  }
  return *found > 0 ? std::sqrt(sum / *found) : 1.0;
}

TEST(JunctionModelRefiner, RemovesTheLineIntersectionsBiasOnASmallShearedBoard) {
  const ShearedBoard board(7.0, 75.0);
  DetectorOptions lines, model;
  lines.junction_model.junction_max_square_px = 0.0;
  model.junction_model.junction_max_square_px = 9.0;
  lines.repair_grid_outliers = model.repair_grid_outliers = false;
  int found_lines = 0, found_model = 0;
  const double rms_lines = cornerRms(BoardDetector(lines).detect(board.image), board.corners, &found_lines);
  const double rms_model = cornerRms(BoardDetector(model).detect(board.image), board.corners, &found_model);
  std::printf("[ measured ] 7 px squares at 75 deg, blur 1.3, noise-free: line intersections %.4f px (%d corners), "
              "junction model %.4f px (%d corners)\n",
              rms_lines, found_lines, rms_model, found_model);
  EXPECT_GE(found_model, 48);  // 8 x 10, reduced to its complete part where the border's corners are lost
  EXPECT_EQ(found_lines, found_model);
  EXPECT_GT(rms_lines, 0.02);  // the line intersections are biased here
  EXPECT_LT(rms_model, 0.01);
}

}  // namespace
}  // namespace oneshot_calib::core
