#include "oneshot_calib/simulation/scene_background.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr int kShiftBits = 4;  // sub-pixel precision of the drawing calls
constexpr double kShiftScale = 1 << kShiftBits;

cv::Point fixedPoint(double x, double y) {
  return {static_cast<int>(std::lround(x * kShiftScale)), static_cast<int>(std::lround(y * kShiftScale))};
}

/// Filled rectangle of size w x h centred at (x, y), rotated by angle [rad].
void fillRotatedRect(cv::Mat& canvas, double x, double y, double w, double h, double angle,
                     double grey) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<cv::Point> poly;
  for (const auto& [a, b] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})
    poly.push_back(fixedPoint(x + c * a * w - s * b * h, y + s * a * w + c * b * h));
  cv::fillConvexPoly(canvas, poly, cv::Scalar(grey), cv::LINE_AA, kShiftBits);
}

/// 2 rows x k columns of alternating dark and bright squares, kept at least two
/// squares away from every keep-out box (the boards, so that no strip extends a
/// board's grid); not drawn if 20 random positions all fail.
void drawCheckerStrip(cv::Mat& canvas, DeterministicRng& rng, const std::vector<cv::Rect2d>& keep_out) {
  const int columns = rng.uniformInt(2, 5);
  const double side = rng.uniform(6.0, 20.0);
  const double angle = rng.uniform(-0.5, 0.5);
  const double extent = std::hypot(columns, 2.0) * side;
  double x0 = 0.0, y0 = 0.0;
  bool free = false;
  for (int attempt = 0; attempt < 20 && !free; ++attempt) {
    x0 = rng.uniform(0.0, canvas.cols);
    y0 = rng.uniform(0.0, canvas.rows);
    const cv::Rect2d reach(x0 - extent - 2.0 * side, y0 - extent - 2.0 * side,
                           2.0 * (extent + 2.0 * side), 2.0 * (extent + 2.0 * side));
    free = std::none_of(keep_out.begin(), keep_out.end(),
                        [&](const cv::Rect2d& box) { return (box & reach).area() > 0.0; });
  }
  if (!free) return;
  const double c = std::cos(angle), s = std::sin(angle);
  for (int row = 0; row < 2; ++row) {
    for (int col = 0; col < columns; ++col) {
      const double a = (col + 0.5) * side, b = (row + 0.5) * side;
      fillRotatedRect(canvas, x0 + c * a - s * b, y0 + s * a + c * b, side, side, angle,
                      (row + col) % 2 == 0 ? 30.0 : 200.0);
    }
  }
}

void drawClutter(cv::Mat& canvas, const BackgroundOptions& o, const std::vector<cv::Rect2d>& keep_out,
                 DeterministicRng& rng) {
  const int w = canvas.cols, h = canvas.rows;
  for (int i = 0; i < o.rectangles; ++i)
    fillRotatedRect(canvas, rng.uniform(0.0, w), rng.uniform(0.0, h), rng.uniform(8.0, 150.0),
                    rng.uniform(8.0, 150.0), rng.uniform(-0.26, 0.26), rng.uniform(40.0, 220.0));
  for (int i = 0; i < o.ceiling_bars; ++i)
    fillRotatedRect(canvas, rng.uniform(0.0, w), rng.uniform(0.0, 0.08 * h), rng.uniform(100.0, 300.0),
                    rng.uniform(6.0, 12.0), rng.uniform(-0.05, 0.05), 245.0);
  for (int i = 0; i < o.lines; ++i) {
    const double x = rng.uniform(0.0, w), y = rng.uniform(0.0, h);
    const double length = rng.uniform(30.0, 300.0), angle = rng.uniform(0.0, M_PI);
    const int thickness = rng.uniformInt(1, 3);
    const double grey = rng.uniform(20.0, 90.0);
    cv::line(canvas, fixedPoint(x, y),
             fixedPoint(x + length * std::cos(angle), y + length * std::sin(angle)),
             cv::Scalar(grey), thickness, cv::LINE_AA, kShiftBits);
  }
  for (int i = 0; i < o.checker_strips; ++i) drawCheckerStrip(canvas, rng, keep_out);
}

}  // namespace

cv::Mat1f renderBackground(const Scene& scene, CameraId camera, const BackgroundOptions& options,
                           std::uint64_t seed) {
  const StereoRig& rig = scene.rig;
  const CameraModel& model = rigCamera(rig, camera);
  if (!(options.distance_m > 0.0) || options.rectangles < 0 || options.lines < 0 ||
      options.ceiling_bars < 0 || options.checker_strips < 0)
    throw InvalidInputError("BackgroundOptions: need distance_m > 0 and non-negative counts");
  const double disparity_px = rig.right.fx * std::abs(rig.t_right_left_m.x()) / options.distance_m;
  const int pad = static_cast<int>(std::ceil(disparity_px)) + 1;
  const int width = std::max(rig.left.width_px, rig.right.width_px) + 2 * pad;
  const int height = std::max(rig.left.height_px, rig.right.height_px);

  cv::Mat canvas(height, width, CV_8UC1);
  for (int v = 0; v < height; ++v) {
    const double grey = options.level + options.gradient * (0.5 - (v + 0.5) / height);
    canvas.row(v).setTo(cv::Scalar(std::clamp(grey, 0.0, 255.0)));
  }
  const int x0[2] = {pad, pad + static_cast<int>(std::lround(disparity_px))};
  if (options.clutter) {
    std::vector<cv::Rect2d> keep_out;
    for (const BoardTarget& board : scene.boards) {
      for (const CameraId cam : kStereoCameras) {
        cv::Rect2d box;
        if (!projectedOutlineBox(rig, board, cam, &box)) box = cv::Rect2d(0, 0, width, height);
        keep_out.emplace_back(box.x + x0[cameraIndex(cam)], box.y, box.width, box.height);
      }
    }
    DeterministicRng rng(seed);
    drawClutter(canvas, options, keep_out, rng);
  }
  cv::Mat1f background;
  canvas(cv::Rect(x0[cameraIndex(camera)], 0, model.width_px, model.height_px)).convertTo(background, CV_32F);
  return background;
}

}  // namespace oneshot_calib::core
