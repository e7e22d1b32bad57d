// Stage 6 of the detector on the corner candidates of a rendered board: accuracy of
// the line intersections, the quadrant check, covariances that follow the noise, and
// the refined corners of a KITTI-like scene pinned to the values stored in test/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/detector_fixtures.h"
#include "support/detector_stages.h"
#include "oneshot_calib/detection/corner_refiner.h"
#include "oneshot_calib/simulation/scene_layout.h"

namespace oneshot_calib::core::test {
namespace {

/// Refined corners of every candidate that refines, with their distance to the
/// nearest true corner [px].
struct Refined {
  std::vector<RefinedCorner> corners;
  std::vector<double> errors_px;
  size_t candidates = 0;
};

Refined refineAll(const RenderedView& view) {
  const DetectorStages s(view.image);
  const CornerRefiner refiner(s.gradients, s.edges, s.segments, s.options);
  Refined out;
  out.candidates = s.candidates.size();
  for (const CornerCandidate& c : s.candidates) {
    RefinedCorner r;
    if (!refiner.refine(c, &r)) continue;
    double best = 1e30;
    for (const Board& b : view.truth)
      for (const cv::Point2d& p : b.corners_px) best = std::min(best, cv::norm(r.position_px - p));
    out.corners.push_back(r);
    out.errors_px.push_back(best);
  }
  return out;
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / v.size());
}

double medianSigmaPx(const std::vector<RefinedCorner>& corners) {
  std::vector<double> s;
  for (const RefinedCorner& c : corners) s.push_back(std::sqrt(0.5 * (c.covariance_px2[0] + c.covariance_px2[2])));
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

/// A tilted 9x7 board (63 inner corners) at 3.5 m in the small pinhole camera, plain
/// background.
RenderedView renderBoard(double noise_sigma, std::uint64_t seed) {
  Scene scene;
  scene.rig = smallPinholeRig();
  BoardTarget b = facingBoard(9, 7, {0.02, 0.01, 3.5}, 12.0, 1.0);
  b.T_cam0_board.linear() *= Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();  // turned 23 deg
  scene.boards = {b};
  RenderOptions render = kittiRender(seed, 8);
  render.noise_sigma = noise_sigma;
  render.background.clutter = false;  // its checker strips have true corners of their own
  return renderLeft(scene, render);
}

TEST(CornerRefiner, IntersectionsAreAccurate) {
  const RenderedView view = renderBoard(1.5, 3);
  const Refined r = refineAll(view);
  const double max_error = *std::max_element(r.errors_px.begin(), r.errors_px.end());
  std::printf("[ measured ] %zu of %zu candidates refined, rms %.4f px, max %.4f px, median sigma %.4f px\n",
              r.corners.size(), r.candidates, rms(r.errors_px), max_error, medianSigmaPx(r.corners));
  EXPECT_GE(r.corners.size(), 63u);
  EXPECT_LT(rms(r.errors_px), 0.04);
  EXPECT_LT(max_error, 0.15);
}

TEST(CornerRefiner, RejectsCandidatesWhoseQuadrantsContradictTheirSign) {
  const RenderedView view = renderBoard(1.5, 4);
  const DetectorStages s(view.image);
  const CornerRefiner refiner(s.gradients, s.edges, s.segments, s.options);
  int kept = 0, kept_flipped = 0;
  for (CornerCandidate c : s.candidates) {
    RefinedCorner r;
    kept += refiner.refine(c, &r) ? 1 : 0;
    c.positive = !c.positive;
    kept_flipped += refiner.refine(c, &r) ? 1 : 0;
  }
  std::printf("[ measured ] %d candidates refined, %d with the sign flipped\n", kept, kept_flipped);
  EXPECT_GE(kept, 63);
  EXPECT_EQ(kept_flipped, 0);
}

/// Median predicted sigma and per-axis rms error of a board rendered with this noise.
std::pair<double, double> sigmaAndAxisRms(double noise_sigma) {
  const Refined r = refineAll(renderBoard(noise_sigma, 5));
  const double sigma = medianSigmaPx(r.corners), axis_rms = rms(r.errors_px) / std::sqrt(2.0);
  std::printf("[ measured ] noise %.1f: median sigma %.4f px, per-axis rms error %.4f px (ratio %.2f)\n", noise_sigma,
              sigma, axis_rms, axis_rms / sigma);
  return {sigma, axis_rms};
}

TEST(CornerRefiner, CovariancesGrowWithTheNoise) {
  const auto [sigma_low, rms_low] = sigmaAndAxisRms(0.5);
  const auto [sigma_high, rms_high] = sigmaAndAxisRms(8.0);
  EXPECT_GT(sigma_high, 1.5 * sigma_low);
  // The predicted sigma is the error's order of magnitude.
  EXPECT_GT(rms_low, sigma_low / 3.0);
  EXPECT_LT(rms_low, sigma_low * 3.0);
  EXPECT_LT(rms_high, sigma_high * 4.0);
}

// The fits count neighbouring edge points as independent, but the 5x5 Gaussian and the
// Sobel filter correlate their noise over several pixels: without the covariance model's
// edge_noise_correlation the predicted sigma was 2.4x too small at noise 8 (issue 8).
TEST(CornerRefiner, CovariancesMatchTheErrorAtHighNoise) {
  for (const double noise : {4.0, 8.0}) {
    const auto [sigma, axis_rms] = sigmaAndAxisRms(noise);
    EXPECT_GT(axis_rms, sigma / 1.5);
    EXPECT_LT(axis_rms, sigma * 1.5);
  }
}

/// What the refiner makes of every candidate of one scene, folded into sums that change
/// when any refined corner moves by more than 1e-9 px (or its covariance by more than
/// 1e-9 of itself), or when another set of candidates refines; plus every
/// kSampleEvery-th refined corner in full, to show where a change is.
struct RefinementDigest {
  static constexpr int kSampleEvery = 40;
  std::map<std::string, double> sums;
  std::map<int, std::vector<double>> samples;  ///< candidate index -> u, v, sxx, sxy, syy
};

RefinementDigest digestRefinement(const cv::Mat& image) {
  const DetectorStages s(image);
  const CornerRefiner refiner(s.gradients, s.edges, s.segments, s.options);
  RefinementDigest digest;
  std::map<std::string, double>& sum = digest.sums;
  sum["candidates"] = static_cast<double>(s.candidates.size());
  for (size_t i = 0; i < s.candidates.size(); ++i) {
    RefinedCorner r;
    if (!refiner.refine(s.candidates[i], &r)) continue;
    const cv::Point2d& p = r.position_px;
    const cv::Vec3d& c = r.covariance_px2;
    if (static_cast<int>(sum["refined"]) % RefinementDigest::kSampleEvery == 0)
      digest.samples[static_cast<int>(i)] = {p.x, p.y, c[0], c[1], c[2]};
    sum["refined"] += 1.0;
    sum["index_sum"] += static_cast<double>(i);
    sum["u_sum_px"] += p.x;
    sum["v_sum_px"] += p.y;
    sum["weighted_sum_px"] += static_cast<double>(i % 97 + 1) * (p.x - 0.5 * p.y);
    sum["variance_sum_px2"] += c[0] + c[2];
    sum["covariance_sum_px2"] += c[1];
  }
  return digest;
}

/// The scene whose refined corners are pinned: KITTI-like layout of seed 3, left camera.
cv::Mat pinnedSceneImage() {
  LayoutOptions layout;
  layout.seed = 3;
  return renderView(makeKittiLikeScene(layout), CameraId::kLeft, kittiRender(3));
}

const char* const kPinnedFile = "test/data/corner_refiner_seed3_left.txt";

/// Writes the digest in the format readPinned reads: "name value" lines and
/// "corner index u v sxx sxy syy" lines, every number exact (17 digits).
void writePinned(const RefinementDigest& digest) {
  std::ofstream out(kPinnedFile);
  out << "# Refined corners of the KITTI-like scene of seed 3, left camera (test_corner_refiner.cpp,\n"
         "# RefinedCornersOfAKittiLikeSceneArePinned). Written by that test when\n"
         "# ONESHOT_CALIB_WRITE_PINNED=1 is set: only when the refiner is meant to change.\n";
  char line[256];
  for (const auto& [name, value] : digest.sums) {
    std::snprintf(line, sizeof(line), "%s %.17g\n", name.c_str(), value);
    out << line;
  }
  for (const auto& [index, v] : digest.samples) {
    std::snprintf(line, sizeof(line), "corner %d %.17g %.17g %.17g %.17g %.17g\n", index, v[0], v[1], v[2], v[3], v[4]);
    out << line;
  }
}

RefinementDigest readPinned() {
  std::ifstream in(kPinnedFile);
  RefinementDigest digest;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    fields >> name;
    if (name == "corner") {
      int index = 0;
      std::vector<double> v(5);
      fields >> index >> v[0] >> v[1] >> v[2] >> v[3] >> v[4];
      digest.samples[index] = v;
    } else {
      fields >> digest.sums[name];
    }
  }
  return digest;
}

/// Equal to 1e-9 px for positions (plus a few units in the last place of a large sum),
/// to 1e-9 of the value for (co)variances; counts exactly.
void expectPinned(const std::string& what, double actual, double pinned, bool relative) {
  const double ulps = 8.0 * std::numeric_limits<double>::epsilon() * std::fabs(pinned);
  const double tolerance = relative ? 1e-9 * std::fabs(pinned) : 1e-9 + ulps;
  EXPECT_NEAR(actual, pinned, tolerance) << what;
}

TEST(CornerRefiner, RefinedCornersOfAKittiLikeSceneArePinned) {
  const RefinementDigest actual = digestRefinement(pinnedSceneImage());
  if (std::getenv("ONESHOT_CALIB_WRITE_PINNED") != nullptr) writePinned(actual);
  const RefinementDigest pinned = readPinned();
  ASSERT_FALSE(pinned.sums.empty()) << kPinnedFile << " missing or empty";
  std::printf("[ measured ] %.0f of %.0f candidates refined\n", actual.sums.at("refined"),
              actual.sums.at("candidates"));
  for (const auto& [name, value] : pinned.sums) {
    ASSERT_EQ(actual.sums.count(name), 1u) << name;
    expectPinned(name, actual.sums.at(name), value, name.find("px2") != std::string::npos);
  }
  ASSERT_EQ(actual.samples.size(), pinned.samples.size());
  for (const auto& [index, v] : pinned.samples) {
    ASSERT_EQ(actual.samples.count(index), 1u) << "candidate " << index << " no longer sampled";
    const std::vector<double>& a = actual.samples.at(index);
    const std::string corner = "candidate " + std::to_string(index);
    for (int k = 0; k < 5; ++k) expectPinned(corner + " value " + std::to_string(k), a[k], v[k], k >= 2);
  }
}

}  // namespace
}  // namespace oneshot_calib::core::test
