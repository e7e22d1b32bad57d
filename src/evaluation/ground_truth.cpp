#include "oneshot_calib/evaluation/ground_truth.h"

#include <opencv2/core/eigen.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/structured_text.h"

namespace oneshot_calib::core {
namespace {

constexpr const char* kFormat = "oneshot_calib synthetic scene ground truth";
constexpr int kVersion = 1;
const char* const kCornerKeys[2] = {"corners_left_px", "corners_right_px"};
const char* const kInImageKeys[2] = {"in_left", "in_right"};

void writeCamera(cv::FileStorage& fs, const char* key, const CameraModel& c) {
  fs << key << "{"
     << "width" << c.width_px << "height" << c.height_px << "fx" << c.fx << "fy" << c.fy << "cx"
     << c.cx << "cy" << c.cy << "k1" << c.k1 << "k2" << c.k2 << "p1" << c.p1 << "p2" << c.p2 << "k3"
     << c.k3 << "}";
}

cv::Mat toMat(const Eigen::MatrixXd& m) {
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

void writeBoard(cv::FileStorage& fs, const BoardTarget& b,
                const std::array<std::vector<ProjectedCorner>, 2>& corners) {
  fs << "{"
     << "rows" << b.rows << "cols" << b.cols << "square_m" << b.square_m << "margin_squares"
     << b.margin_squares << "R_cam0_board" << toMat(b.T_cam0_board.linear()) << "t_cam0_board_m"
     << toMat(b.T_cam0_board.translation());
  for (int cam = 0; cam < 2; ++cam) {
    cv::Mat uv(static_cast<int>(corners[cam].size()), 2, CV_64F);
    cv::Mat inside(static_cast<int>(corners[cam].size()), 1, CV_8U);
    for (int i = 0; i < uv.rows; ++i) {
      uv.at<double>(i, 0) = corners[cam][i].uv_px.x();
      uv.at<double>(i, 1) = corners[cam][i].uv_px.y();
      inside.at<unsigned char>(i) = corners[cam][i].in_image ? 1 : 0;
    }
    fs << kCornerKeys[cam] << uv << kInImageKeys[cam] << inside;
  }
  fs << "}";
}

/// Reading with errors that name the file and the entry.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  cv::FileNode child(const cv::FileNode& node, const std::string& key) const {
    cv::FileNode n = node[key];
    if (n.empty()) fail("missing entry '" + key + "'");
    return n;
  }
  double real(const cv::FileNode& node, const std::string& key) const {
    cv::FileNode n = child(node, key);
    if (!n.isReal() && !n.isInt()) fail("entry '" + key + "' is not a number");
    return static_cast<double>(n);
  }
  int integer(const cv::FileNode& node, const std::string& key) const {
    cv::FileNode n = child(node, key);
    if (!n.isInt()) fail("entry '" + key + "' is not an integer");
    return static_cast<int>(n);
  }
  cv::Mat matrix(const cv::FileNode& node, const std::string& key, int rows, int cols, int type) const {
    cv::Mat m;
    child(node, key) >> m;
    if (m.rows != rows || m.cols != cols || m.type() != type)
      fail("entry '" + key + "' is not a " + std::to_string(rows) + "x" + std::to_string(cols) +
           " matrix of the expected type");
    return m;
  }
  CameraModel camera(const cv::FileNode& node) const {
    CameraModel c;
    c.width_px = integer(node, "width");
    c.height_px = integer(node, "height");
    c.fx = real(node, "fx");
    c.fy = real(node, "fy");
    c.cx = real(node, "cx");
    c.cy = real(node, "cy");
    c.k1 = real(node, "k1");
    c.k2 = real(node, "k2");
    c.p1 = real(node, "p1");
    c.p2 = real(node, "p2");
    c.k3 = real(node, "k3");
    return c;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError("ground truth file " + path_ + ": " + what);
  }

 private:
  std::string path_;
};

RenderOptions readRender(const Reader& r, const cv::FileNode& node) {
  RenderOptions o;
  o.supersampling = r.integer(node, "supersampling");
  o.blur_sigma_px = r.real(node, "blur_sigma_px");
  o.noise_sigma = r.real(node, "noise_sigma");
  o.gain = r.real(node, "gain");
  o.black_level = r.real(node, "black_level");
  o.white_level = r.real(node, "white_level");
  const cv::FileNode seed = r.child(node, "seed");
  if (!seed.isString()) r.fail("entry 'seed' is not a string");
  try {
    o.seed = std::stoull(static_cast<std::string>(seed));
  } catch (const std::exception&) {
    r.fail("entry 'seed' is not an unsigned integer");
  }
  const cv::FileNode bg = r.child(node, "background");
  o.background.clutter = r.integer(bg, "clutter") != 0;
  o.background.level = r.real(bg, "level");
  o.background.gradient = r.real(bg, "gradient");
  o.background.rectangles = r.integer(bg, "rectangles");
  o.background.lines = r.integer(bg, "lines");
  o.background.ceiling_bars = r.integer(bg, "ceiling_bars");
  o.background.checker_strips = r.integer(bg, "checker_strips");
  o.background.distance_m = r.real(bg, "distance_m");
  return o;
}

}  // namespace

int GroundTruth::cornersInImage(CameraId camera) const {
  rigCamera(scene.rig, camera);
  int count = 0;
  for (const auto& board : corners)
    for (const ProjectedCorner& c : board[cameraIndex(camera)]) count += c.in_image ? 1 : 0;
  return count;
}

GroundTruth makeGroundTruth(const Scene& scene, const RenderOptions& render) {
  GroundTruth truth{scene, render, {}};
  for (const BoardTarget& board : scene.boards)
    truth.corners.push_back({projectCorners(scene.rig, board, CameraId::kLeft),
                             projectCorners(scene.rig, board, CameraId::kRight)});
  return truth;
}

void writeGroundTruth(const std::string& path, const GroundTruth& truth) {
  if (truth.corners.size() != truth.scene.boards.size())
    throw InvalidInputError("writeGroundTruth: corners and boards differ in number");
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::WRITE)) throw IoError("cannot write ground truth file " + path);
    const RenderOptions& o = truth.render;
    const BackgroundOptions& bg = o.background;
    fs << "format" << kFormat << "version" << kVersion;
    fs << "rig" << "{";
    writeCamera(fs, "left", truth.scene.rig.left);
    writeCamera(fs, "right", truth.scene.rig.right);
    fs << "R_01" << toMat(truth.scene.rig.R_right_left) << "T_01_m" << toMat(truth.scene.rig.t_right_left_m) << "}";
    fs << "render" << "{"
       << "supersampling" << o.supersampling << "blur_sigma_px" << o.blur_sigma_px << "noise_sigma"
       << o.noise_sigma << "gain" << o.gain << "black_level" << o.black_level << "white_level"
       << o.white_level << "seed" << std::to_string(o.seed) << "background" << "{"
       << "clutter" << (bg.clutter ? 1 : 0) << "level" << bg.level << "gradient" << bg.gradient
       << "rectangles" << bg.rectangles << "lines" << bg.lines << "ceiling_bars" << bg.ceiling_bars
       << "checker_strips" << bg.checker_strips << "distance_m" << bg.distance_m << "}"
       << "}";
    fs << "boards" << "[";
    for (size_t b = 0; b < truth.scene.boards.size(); ++b)
      writeBoard(fs, truth.scene.boards[b], truth.corners[b]);
    fs << "]";
    fs.release();
  } catch (const cv::Exception& e) {
    throw IoError("cannot write ground truth file " + path + ": " + e.what());
  }
}

GroundTruth readGroundTruth(const std::string& path) {
  const Reader r(path);
  const cv::FileStorage fs = openStructuredFile(path, StructuredFormat::kYaml);
  const cv::FileNode root = fs.root();
  if (static_cast<std::string>(r.child(root, "format")) != kFormat ||
      r.integer(root, "version") != kVersion)
    r.fail("not a version " + std::to_string(kVersion) + " ground truth file");

  GroundTruth truth;
  const cv::FileNode rig = r.child(root, "rig");
  truth.scene.rig.left = r.camera(r.child(rig, "left"));
  truth.scene.rig.right = r.camera(r.child(rig, "right"));
  cv::cv2eigen(r.matrix(rig, "R_01", 3, 3, CV_64F), truth.scene.rig.R_right_left);
  cv::cv2eigen(r.matrix(rig, "T_01_m", 3, 1, CV_64F), truth.scene.rig.t_right_left_m);
  truth.render = readRender(r, r.child(root, "render"));

  const cv::FileNode boards = r.child(root, "boards");
  if (!boards.isSeq()) r.fail("entry 'boards' is not a list");
  for (const cv::FileNode& node : boards) {
    BoardTarget b;
    b.rows = r.integer(node, "rows");
    b.cols = r.integer(node, "cols");
    if (b.rows < 1 || b.cols < 1) r.fail("a board has no corners");
    b.square_m = r.real(node, "square_m");
    b.margin_squares = r.real(node, "margin_squares");
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    cv::cv2eigen(r.matrix(node, "R_cam0_board", 3, 3, CV_64F), R);
    cv::cv2eigen(r.matrix(node, "t_cam0_board_m", 3, 1, CV_64F), t);
    b.T_cam0_board.linear() = R;
    b.T_cam0_board.translation() = t;
    std::array<std::vector<ProjectedCorner>, 2> corners;
    for (int cam = 0; cam < 2; ++cam) {
      const cv::Mat uv = r.matrix(node, kCornerKeys[cam], b.cornerCount(), 2, CV_64F);
      const cv::Mat inside = r.matrix(node, kInImageKeys[cam], b.cornerCount(), 1, CV_8U);
      for (int i = 0; i < b.cornerCount(); ++i)
        corners[cam].push_back({{uv.at<double>(i, 0), uv.at<double>(i, 1)}, inside.at<unsigned char>(i) != 0});
    }
    truth.scene.boards.push_back(b);
    truth.corners.push_back(std::move(corners));
  }
  return truth;
}

std::vector<Board> trueBoardsInImage(const GroundTruth& truth, CameraId camera) {
  std::vector<Board> boards;
  for (size_t b = 0; b < truth.scene.boards.size(); ++b) {
    const BoardTarget& target = truth.scene.boards[b];
    Board board;
    board.id = static_cast<int>(b);
    board.rows = target.rows;
    board.cols = target.cols;
    bool inside = true;
    for (const ProjectedCorner& corner : truth.corners[b][cameraIndex(camera)]) {
      inside = inside && corner.in_image;
      board.corners_px.emplace_back(corner.uv_px.x(), corner.uv_px.y());
    }
    if (inside) boards.push_back(std::move(board));
  }
  return boards;
}

}  // namespace oneshot_calib::core
