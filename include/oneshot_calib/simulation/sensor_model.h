#pragma once
/// The image formation shared by the synthetic renderers (scene_renderer.h for board
/// scenes, street_renderer.h for drives): the sub-sample pattern of supersampled ray
/// casting, and the sensor chain applied to the supersampled radiance (optical blur,
/// exposure gain, Gaussian noise, clipping, 8-bit quantisation).
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace oneshot_calib::core {

/// Sub-sample offsets from the pixel centre [px] for N x N supersampling: the rank-1
/// lattice of M = N^2 points, sample k at ((k + 0.5) / M, ((k a mod M) + 0.5) / M) - 0.5
/// with a = subSampleGenerator(M). All samples have distinct u and distinct v offsets
/// (edges along the pixel grid resolve to 1/M px). n >= 1.
std::vector<Eigen::Vector2d> subSampleOffsets(int n);
/// The lattice generator a (coprime with m) whose lattice's shortest vector within 30 deg
/// of the image axes is longest, among those whose shortest vector overall is at least
/// 0.7 sqrt(m) (a square grid's is sqrt(m)); the smallest such a. Edges parallel to a
/// short lattice vector see the samples in few rows, so their sub-pixel position is
/// resolved coarsely and depends on their phase: the former sheared grid, (i N + j,
/// j N + i), had rows along slope 1 / N (7.1 deg at N = 8), where checkerboard edges of
/// slightly rolled boards lie (8x8: 0.023 px RMS per edge point against 0.003 px at other
/// angles; docs/detector.md, "Corner bias"). m = 16, 64, 256 give 7, 15, 25; at 64 the
/// coarsest rows within 30 deg of an axis lie 0.08 px apart (12 rows), the former grid's
/// 0.12 px (8 rows).
int subSampleGenerator(int m);

/// The sub-sample values of the pixels a renderer resolved sample by sample (those not
/// uniform), row by row: row v's pixels u[v][k], their values samples[v][k * N^2 + s] in
/// subSampleOffsets(n)'s order [grey levels].
struct SubSampledRows {
  int n = 1;
  std::vector<std::vector<int>> u;
  std::vector<std::vector<float>> samples;
};

/// Optical blur before pixel integration: each pixel the integral over its area of the
/// scene convolved with an isotropic Gaussian of sigma_px (kernel +-4 sigma, reflected
/// border), the scene given by its sub-samples: those of the resolved pixels, elsewhere
/// N^2 samples of the pixel's mean (pixel_means). Each sample's weight to a pixel is the
/// Gaussian's integral over that pixel, exact (Phi differences); a Gaussian applied to
/// the pixel values instead is a sum of five shifted pixel boxes at 0.7 px, whose edge
/// profiles change shape with the edge's sub-pixel phase (docs/detector.md, "Corner
/// bias"). sigma_px > 0; deterministic (resolved pixels added in row order).
cv::Mat1f blurBeforePixelIntegration(const cv::Mat1f& pixel_means, const SubSampledRows& resolved, double sigma_px);

/// The sensor's response to a radiance image (CV_32FC1, grey levels before gain):
/// Gaussian blur of blur_sigma_px (kernel +-4 sigma, reflected border; 0 = none), times
/// gain, plus Gaussian noise of noise_sigma grey levels drawn row-major from
/// DeterministicRng(noise_seed), clipped to [0, 255] and rounded: CV_8UC1; with
/// quantise false, clipped but not rounded: CV_32FC1.
cv::Mat exposeRadiance(cv::Mat1f radiance, double blur_sigma_px, double gain, double noise_sigma,
                       std::uint64_t noise_seed, bool quantise = true);

}  // namespace oneshot_calib::core
