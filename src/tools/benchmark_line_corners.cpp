// benchmark_line_corners: issue 8's controlled experiment on the line-fit corners. One
// board with big squares rendered alone (scene_renderer), fronto-parallel without
// distortion, noise-free, then one effect at a time; per setting the detector's corner
// errors against the exact projections, the error of each line at its corner (the
// corner error along the two true edge normals), and the edge points' own offsets from
// the true edges (stage 2) by their distance from the nearest junction along the edge.
//
//   benchmark_line_corners [--sweep NAME] [--square PX] [--phases N] [detector options]
//
// Prints markdown tables (docs/benchmarks.md, "Corner bias"). Exit codes: 0, 2 bad arguments.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/detection/detector_options_schema.h"
#include "oneshot_calib/detection/edge_pixels.h"
#include "oneshot_calib/detection/image_gradients.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/simulation/scene.h"
#include "oneshot_calib/simulation/scene_renderer.h"
#include "support/command_line.h"

using namespace oneshot_calib;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage("benchmark_line_corners [--sweep NAME] [--square PX] [--phases N]",
                         "Issue 8's controlled experiment: one rendered board, one effect at a time; corner,\n"
                         "line and edge-point errors against the exact truth.");
  usage.option("sweep", "NAME", "which effects: all, or one of base,roll,tilt,distortion,blur,supersampling,"
                                "quantisation,border", "all")
      .option("square", "PX", "side of the board's squares in the image", "20")
      .option("phases", "N", "sub-pixel shifts of the board per setting (N x N)", "3")
      .option("supersampling", "N", "N x N render samples a pixel, except in the supersampling sweep", "8")
      .options("detector options", core::DetectorOptions());
  return usage;
}

/// One rendered setting.
struct Setting {
  std::string name;
  double roll_deg = 0.0, yaw_deg = 0.0, pitch_deg = 0.0;
  bool distortion = false;
  double blur_px = 0.7;
  int supersampling = 8;
  bool quantise = true;
  double centre_u_px = 696.0, centre_v_px = 256.0;  ///< where the board's centre is seen
};

/// Sums of an error and its square.
struct Moments {
  double n = 0.0, sum = 0.0, sum2 = 0.0;
  void add(double x) {
    n += 1.0;
    sum += x;
    sum2 += x * x;
  }
  double mean() const { return n > 0 ? sum / n : 0.0; }
  double rms() const { return n > 0 ? std::sqrt(sum2 / n) : 0.0; }
};

/// Distance bands of an edge point from the nearest junction along its edge [px].
constexpr int kBands = 6;
const double kBandEdges[kBands] = {0.0, 1.0, 2.0, 3.0, 4.0, 6.0};
int bandOf(double distance_px) {
  int b = 0;
  while (b + 1 < kBands && distance_px >= kBandEdges[b + 1]) ++b;
  return b;
}

struct Result {
  int boards = 0, corners = 0, expected = 0;
  Moments corner, line;
  Moments edge[kBands];
};

core::StereoRig makeRig(bool distortion) {
  core::StereoRig rig = core::StereoRig::kitti_2011_09_26();
  if (!distortion) rig.left.setD({0, 0, 0, 0, 0});
  rig.right = rig.left;
  return rig;
}

constexpr int kRows = 5, kCols = 7;
constexpr double kDepthM = 3.0;

/// The board, its centre seen at the setting's pixel shifted by (du, dv).
core::BoardTarget makeBoard(const core::StereoRig& rig, const Setting& s, double square_px, double du, double dv) {
  const core::CameraModel& cam = rig.left;
  core::BoardTarget b;
  b.rows = kRows;
  b.cols = kCols;
  b.square_m = square_px * kDepthM / cam.fx;
  b.margin_squares = 1.0;
  Eigen::Vector3d ray;
  if (!cam.backProject({s.centre_u_px + du, s.centre_v_px + dv}, &ray)) throw core::InvalidInputError("centre");
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(s.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(s.pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d centre_board(0.5 * (kCols - 1) * b.square_m, 0.5 * (kRows - 1) * b.square_m, 0.0);
  b.T_cam0_board.linear() = R;
  b.T_cam0_board.translation() = kDepthM * ray - R * centre_board;
  return b;
}

/// Board point (x, y) [squares] in the image.
Eigen::Vector2d projectBoard(const core::StereoRig& rig, const core::BoardTarget& b, double x, double y) {
  Eigen::Vector2d uv;
  rig.left.project(b.T_cam0_board * Eigen::Vector3d(x * b.square_m, y * b.square_m, 0.0), &uv);
  return uv;
}

/// Unit normal of the image of board line y = k (horizontal) or x = k at the board point (x, y).
Eigen::Vector2d lineNormal(const core::StereoRig& rig, const core::BoardTarget& b, bool horizontal, double x,
                           double y) {
  constexpr double h = 1e-4;
  const Eigen::Vector2d t = horizontal ? projectBoard(rig, b, x + h, y) - projectBoard(rig, b, x - h, y)
                                       : projectBoard(rig, b, x, y + h) - projectBoard(rig, b, x, y - h);
  return Eigen::Vector2d(-t.y(), t.x()).normalized();
}

/// Board coordinates [squares] of an image point.
bool toBoard(const core::StereoRig& rig, const core::BoardTarget& b, const Eigen::Vector2d& uv, Eigen::Vector2d* xy) {
  Eigen::Vector3d ray;
  if (!rig.left.backProject(uv, &ray)) return false;
  const Eigen::Isometry3d T = b.T_cam0_board.inverse();
  const Eigen::Vector3d o = T.translation(), d = T.linear() * ray;
  if (std::fabs(d.z()) < 1e-12) return false;
  const Eigen::Vector3d p = o - (o.z() / d.z()) * d;
  *xy = {p.x() / b.square_m, p.y() / b.square_m};
  return true;
}

/// Stage 2's edge points against the true edges: signed offset towards the bright side.
void measureEdgePoints(const core::StereoRig& rig, const core::BoardTarget& b, const cv::Mat& image,
                       const core::DetectorOptions& options, double square_px, Result* r) {
  const core::ImageGradients g = core::computeImageGradients(image, options.gaussian_sigma_px);
  const core::EdgePixels edges = core::extractEdgePixels(g, options.min_gradient);
  for (const core::EdgePixel& p : edges.pixels) {
    Eigen::Vector2d xy;
    const Eigen::Vector2d uv(p.point_px.x, p.point_px.y);
    if (!toBoard(rig, b, uv, &xy)) continue;
    // Board lines y = k (k = 0..rows-1) run along the board's x axis; x = k likewise.
    const bool along_x = std::fabs(xy.y() - std::round(xy.y())) < std::fabs(xy.x() - std::round(xy.x()));
    const double across = along_x ? xy.y() : xy.x(), along = along_x ? xy.x() : xy.y();
    const double k = std::round(across);
    const int n_lines = along_x ? kRows : kCols, n_along = along_x ? kCols : kRows;
    if (k < 0 || k > n_lines - 1 || along < 0.0 || along > n_along - 1) continue;  // inner edges only
    if (std::fabs(across - k) * square_px > 1.0) continue;
    const Eigen::Vector2d q = along_x ? projectBoard(rig, b, along, k) : projectBoard(rig, b, k, along);
    Eigen::Vector2d n = lineNormal(rig, b, along_x, along_x ? along : k, along_x ? k : along);
    if (n.dot(Eigen::Vector2d(p.gradient.x, p.gradient.y)) < 0) n = -n;
    const double junction_px = std::fabs(along - std::round(along)) * square_px;
    r->edge[bandOf(junction_px)].add((uv - q).dot(n));
  }
}

Result measure(const Setting& s, double square_px, int phases, const core::DetectorOptions& options) {
  const core::StereoRig rig = makeRig(s.distortion);
  const core::BoardDetector detector(options);
  Result r;
  for (int i = 0; i < phases; ++i)
    for (int j = 0; j < phases; ++j) {
      const double du = (i + 0.5) / phases - 0.5 + 0.013, dv = (j + 0.5) / phases - 0.5 + 0.029;
      core::Scene scene;
      scene.rig = rig;
      scene.boards.push_back(makeBoard(rig, s, square_px, du, dv));
      const core::BoardTarget& b = scene.boards[0];
      core::RenderOptions render;
      render.supersampling = s.supersampling;
      render.blur_sigma_px = s.blur_px;
      render.noise_sigma = 0.0;
      render.quantise = s.quantise;
      render.background.clutter = false;
      const cv::Mat image = core::renderView(scene, core::CameraId::kLeft, render);
      measureEdgePoints(rig, b, image, options, square_px, &r);
      r.expected += kRows * kCols;
      for (const core::Board& found : detector.detect(image)) {
        if (found.corners_px.size() != static_cast<size_t>(kRows * kCols)) continue;
        ++r.boards;
        for (const cv::Point2d& c : found.corners_px) {
          Eigen::Vector2d xy;
          if (!toBoard(rig, b, {c.x, c.y}, &xy)) continue;
          const double x = std::round(xy.x()), y = std::round(xy.y());
          const Eigen::Vector2d e = Eigen::Vector2d(c.x, c.y) - projectBoard(rig, b, x, y);
          if (e.norm() > 0.5) continue;
          ++r.corners;
          r.corner.add(e.x());
          r.corner.add(e.y());
          r.line.add(e.dot(lineNormal(rig, b, true, x, y)));
          r.line.add(e.dot(lineNormal(rig, b, false, x, y)));
        }
      }
    }
  return r;
}

std::vector<Setting> settings(const std::string& sweep, int supersampling) {
  std::vector<Setting> out;
  const auto want = [&](const char* name) { return sweep == "all" || sweep == name; };
  Setting base{"fronto-parallel, roll 0, no distortion, blur 0.7, " + std::to_string(supersampling) + "x" +
               std::to_string(supersampling) + ", 8 bits"};
  base.supersampling = supersampling;
  if (want("base")) out.push_back(base);
  if (want("roll"))
    for (double roll : {1.0, 3.0, 5.0, 7.0, 10.0, 15.0, 20.0, 25.0}) {
      Setting s = base;
      s.roll_deg = roll;
      s.name = "roll " + std::to_string(roll).substr(0, 4) + " deg";
      out.push_back(s);
    }
  if (want("tilt"))
    for (double yaw : {20.0, 40.0}) {
      Setting s = base;
      s.roll_deg = 3.0;
      s.yaw_deg = yaw;
      s.pitch_deg = 0.5 * yaw;
      s.name = "roll 3, yaw " + std::to_string(yaw).substr(0, 4) + ", pitch " + std::to_string(0.5 * yaw).substr(0, 4);
      out.push_back(s);
    }
  if (want("distortion"))
    for (double u : {696.0, 300.0, 120.0}) {
      Setting s = base;
      s.roll_deg = 3.0;
      s.distortion = true;
      s.centre_u_px = u;
      s.centre_v_px = u < 200 ? 120.0 : 256.0;
      s.name = "roll 3, KITTI distortion, centre at (" + std::to_string(static_cast<int>(u)) + ", " +
               std::to_string(static_cast<int>(s.centre_v_px)) + ")";
      out.push_back(s);
    }
  for (const bool rolled : {false, true}) {
    Setting b0 = base;
    b0.roll_deg = rolled ? 3.0 : 0.0;
    const std::string prefix = rolled ? "roll 3, " : "roll 0, ";
    if (want("blur"))
      for (double blur : {0.0, 0.5, 1.3}) {
        Setting s = b0;
        s.blur_px = blur;
        s.name = prefix + "blur " + std::to_string(blur).substr(0, 3);
        out.push_back(s);
      }
    if (want("supersampling"))
      for (int n : {4, 16, 32}) {
        Setting s = b0;
        s.supersampling = n;
        s.name = prefix + std::to_string(n) + "x" + std::to_string(n) + " samples";
        out.push_back(s);
      }
    if (want("quantisation")) {
      Setting s = b0;
      s.quantise = false;
      s.name = prefix + "float image (no 8-bit quantisation)";
      out.push_back(s);
    }
  }
  if (want("border")) {
    Setting s = base;
    s.roll_deg = 3.0;
    s.centre_u_px = 95.0;
    s.name = "roll 3, board 2 px from the image's left border";
    out.push_back(s);
  }
  if (out.empty()) throw core::InvalidInputError("--sweep: unknown effect " + sweep);
  return out;
}

int run(const tools::CommandLine& args) {
  const std::string sweep = args.valueOr("sweep", "all");
  const double square_px = args.number("square", 20.0);
  const int phases = args.integer("phases", 3, 1);
  core::DetectorOptions options;
  args.apply(&options);
  std::printf("Board %dx%d inner corners, %.1f px squares, noise-free, %d x %d sub-pixel shifts per setting; "
              "errors [px]: corner RMS per axis, line offset at the corner along the true normal; edge points: "
              "mean (bright side +) / RMS of stage 2's offset from the true edge by distance from the nearest "
              "junction along the edge.\n\n",
              kRows, kCols, square_px, phases, phases);
  std::printf("| setting | corners | corner RMS | line RMS |");
  for (int b = 0; b < kBands; ++b)
    std::printf(b + 1 < kBands ? " edge %.0f-%.0f px |" : " edge >= %.0f px |", kBandEdges[b],
                b + 1 < kBands ? kBandEdges[b + 1] : 0.0);
  std::printf("\n| --- | --- | --- | --- |");
  for (int b = 0; b < kBands; ++b) std::printf(" --- |");
  std::printf("\n");
  for (const Setting& s : settings(sweep, args.integer("supersampling", 8, 1))) {
    const Result r = measure(s, square_px, phases, options);
    std::printf("| %s | %d of %d | %.4f | %.4f |", s.name.c_str(), r.corners, r.expected, r.corner.rms(), r.line.rms());
    for (const Moments& m : r.edge) std::printf(" %+.4f / %.4f |", m.mean(), m.rms());
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
