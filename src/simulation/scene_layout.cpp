#include "oneshot_calib/simulation/scene_layout.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "oneshot_calib/simulation/deterministic_rng.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

void validate(const LayoutOptions& o) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw InvalidInputError(std::string("LayoutOptions: ") + what);
  };
  require(o.board_count >= 1, "board_count must be at least 1");
  require(o.random_size_boards >= 0, "random_size_boards must not be negative");
  require(o.random_size_min >= 2 && o.random_size_min <= o.random_size_max,
          "need 2 <= random_size_min <= random_size_max");
  require(o.square_m > 0.0 && o.margin_squares >= 0.0, "need square_m > 0, margin_squares >= 0");
  for (const BoardCatalogueEntry& e : o.catalogue)
    require(e.rows >= 2 && e.cols >= 2 && e.square_m > 0.0, "catalogue entries need rows, cols >= 2, square_m > 0");
  require(o.no_margin_fraction >= 0.0 && o.no_margin_fraction <= 1.0,
          "no_margin_fraction must lie in [0, 1]");
  require(o.min_distance_m > 0.0 && o.min_distance_m <= o.max_distance_m,
          "need 0 < min_distance_m <= max_distance_m");
  require(o.max_yaw_deg >= 0.0 && o.max_pitch_deg >= 0.0 && o.max_roll_deg >= 0.0 &&
              o.max_yaw_deg < 90.0 && o.max_pitch_deg < 90.0 && o.max_roll_deg <= 180.0,
          "tilt limits must lie in [0, 90) deg (roll [0, 180])");
  require(o.min_square_px > 0.0 && o.min_square_px <= o.max_square_px,
          "need 0 < min_square_px <= max_square_px");
  require(o.image_margin_px >= 0.0 && o.min_gap_px >= 0.0, "margins must not be negative");
  require(o.attempts_per_board >= 1, "attempts_per_board must be at least 1");
  require(o.rig.left.width_px > 0 && o.rig.left.height_px > 0 && o.rig.right.width_px > 0 &&
              o.rig.right.height_px > 0,
          "rig images must have a positive size");
}

/// Board sizes in KITTI's mix (rows x cols inner corners, portrait), margins drawn.
std::vector<BoardTarget> boardSizes(const LayoutOptions& o, DeterministicRng& rng) {
  std::vector<BoardTarget> boards(static_cast<size_t>(o.board_count));
  for (int i = 0; i < o.board_count; ++i) {
    BoardTarget& b = boards[static_cast<size_t>(i)];
    if (i < 2) {
      b.rows = 11;
      b.cols = 7;
    } else if (i == 2) {
      b.rows = 15;
      b.cols = 5;
    } else if (i < 3 + o.random_size_boards) {
      b.rows = rng.uniformInt(o.random_size_min, o.random_size_max);
      b.cols = rng.uniformInt(o.random_size_min, o.random_size_max);
    } else {
      b.rows = 7;
      b.cols = 5;
    }
    b.square_m = o.square_m;
    if (!o.catalogue.empty()) {
      const BoardCatalogueEntry& entry = o.catalogue[static_cast<size_t>(i) % o.catalogue.size()];
      b.rows = entry.rows;
      b.cols = entry.cols;
      b.square_m = entry.square_m;
    }
    b.margin_squares = rng.bernoulli(o.no_margin_fraction) ? 0.0 : o.margin_squares;
  }
  return boards;
}

/// Rotation taking the camera's z axis onto direction d by the shortest arc.
Eigen::Matrix3d facingRotation(const Eigen::Vector3d& d) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized())
      .toRotationMatrix();
}

bool boxInside(const cv::Rect2d& box, const CameraModel& camera, double margin_px) {
  return box.x >= -0.5 + margin_px && box.y >= -0.5 + margin_px &&
         box.x + box.width <= camera.width_px - 0.5 - margin_px &&
         box.y + box.height <= camera.height_px - 0.5 - margin_px;
}

bool boxesApart(const cv::Rect2d& a, const cv::Rect2d& b, double gap_px) {
  return a.x + a.width + gap_px <= b.x || b.x + b.width + gap_px <= a.x ||
         a.y + a.height + gap_px <= b.y || b.y + b.height + gap_px <= a.y;
}

double leftCentroidU(const StereoRig& rig, const BoardTarget& board) {
  double sum = 0.0;
  for (const ProjectedCorner& c : projectCorners(rig, board, CameraId::kLeft)) sum += c.uv_px.x();
  return sum / board.cornerCount();
}

/// A placed board with its outline boxes in both images.
struct Placement {
  BoardTarget board;
  cv::Rect2d box[2];
  double centroid_u = 0.0;  ///< of its corners in the left image [px]
  bool inside_right = true;
};

/// Draws a random pose for the board; the placement if it passes every check.
std::optional<Placement> tryPlace(const LayoutOptions& o, BoardTarget board,
                                  const std::vector<Placement>& placed, DeterministicRng& rng) {
  const CameraModel& left = o.rig.left;
  const Eigen::Vector2d centre_px(rng.uniform(0.0, left.width_px - 1.0),
                                  rng.uniform(0.0, left.height_px - 1.0));
  const double depth_m = rng.uniform(o.min_distance_m, o.max_distance_m);
  const double yaw = rng.uniform(-o.max_yaw_deg, o.max_yaw_deg) * kDegToRad;
  const double pitch = rng.uniform(-o.max_pitch_deg, o.max_pitch_deg) * kDegToRad;
  const double roll = rng.uniform(-o.max_roll_deg, o.max_roll_deg) * kDegToRad;
  Eigen::Vector3d ray;
  if (!left.backProject(centre_px, &ray)) return std::nullopt;

  const Eigen::Matrix3d R = facingRotation(ray) *
                            (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const Eigen::Vector3d centre_board(0.5 * (board.cols - 1) * board.square_m,
                                     0.5 * (board.rows - 1) * board.square_m, 0.0);
  board.T_cam0_board.linear() = R;
  board.T_cam0_board.translation() = ray * depth_m - R * centre_board;

  Placement p{board, {}, 0.0, true};
  if (!projectedOutlineBox(o.rig, board, CameraId::kLeft, &p.box[cameraIndex(CameraId::kLeft)]) ||
      !boxInside(p.box[cameraIndex(CameraId::kLeft)], left, o.image_margin_px))
    return std::nullopt;
  const double square_px = meanSquareSizePx(o.rig, board, CameraId::kLeft) * o.square_m / board.square_m;
  if (square_px < o.min_square_px || square_px > o.max_square_px) return std::nullopt;
  p.centroid_u = leftCentroidU(o.rig, board);
  if (!projectedOutlineBox(o.rig, board, CameraId::kRight, &p.box[cameraIndex(CameraId::kRight)])) return std::nullopt;
  p.inside_right = boxInside(p.box[cameraIndex(CameraId::kRight)], o.rig.right, o.image_margin_px);

  for (const Placement& q : placed) {
    for (int cam = 0; cam < 2; ++cam)
      if (!boxesApart(p.box[cam], q.box[cam], o.min_gap_px)) return std::nullopt;
    const bool p_left_of_q = p.centroid_u < q.centroid_u;
    // Only the left-most board may leave the right image.
    if (!q.inside_right && p_left_of_q) return std::nullopt;
    if (!p.inside_right && !p_left_of_q) return std::nullopt;
  }
  if (!p.inside_right && !o.allow_left_board_outside_right) return std::nullopt;
  return p;
}

}  // namespace

Scene makeKittiLikeScene(const LayoutOptions& options) {
  validate(options);
  DeterministicRng rng(DeterministicRng::deriveSeed(options.seed, 0));
  std::vector<BoardTarget> boards = boardSizes(options, rng);
  std::stable_sort(boards.begin(), boards.end(), [](const BoardTarget& a, const BoardTarget& b) {
    return a.cornerCount() > b.cornerCount();
  });

  std::vector<Placement> placed;
  for (const BoardTarget& board : boards) {
    std::optional<Placement> p;
    for (int attempt = 0; attempt < options.attempts_per_board && !p; ++attempt)
      p = tryPlace(options, board, placed, rng);
    if (!p)
      throw InvalidInputError("makeKittiLikeScene: no room for board " +
                              std::to_string(placed.size() + 1) + " of " +
                              std::to_string(options.board_count) + " (" +
                              std::to_string(board.rows) + "x" + std::to_string(board.cols) +
                              ") after " + std::to_string(options.attempts_per_board) +
                              " attempts; use fewer boards or a wider distance range");
    placed.push_back(*p);
  }

  std::stable_sort(placed.begin(), placed.end(),
                   [](const Placement& a, const Placement& b) { return a.centroid_u < b.centroid_u; });
  Scene scene;
  scene.rig = options.rig;
  for (const Placement& p : placed) scene.boards.push_back(p.board);
  return scene;
}

}  // namespace oneshot_calib::core
