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

/// Sub-sample offsets from the pixel centre [px] for N x N supersampling, row-major
/// over the N x N cells: sample (i, j) at ((i N + j + 0.5) / N^2, (j N + i + 0.5) / N^2)
/// - 0.5, a sheared grid whose N^2 samples all have distinct u and distinct v offsets
/// (edges along the pixel grid resolve to 1/N^2 px). n >= 1.
std::vector<Eigen::Vector2d> subSampleOffsets(int n);

/// The sensor's response to a radiance image (CV_32FC1, grey levels before gain):
/// Gaussian blur of blur_sigma_px (kernel +-4 sigma, reflected border; 0 = none), times
/// gain, plus Gaussian noise of noise_sigma grey levels drawn row-major from
/// DeterministicRng(noise_seed), clipped to [0, 255] and rounded: CV_8UC1; with
/// quantise false, clipped but not rounded: CV_32FC1.
cv::Mat exposeRadiance(cv::Mat1f radiance, double blur_sigma_px, double gain, double noise_sigma,
                       std::uint64_t noise_seed, bool quantise = true);

}  // namespace oneshot_calib::core
