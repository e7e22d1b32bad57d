#include "oneshot_calib/detection/edge_pixels.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>

namespace oneshot_calib::core {
namespace {

/// Offset of the peak of a parabola through (-1, log a), (0, log b), (1, log c).
float logParabolaPeak(float a, float b, float c) {
  const float la = std::log(std::max(a, 1e-6f));
  const float lb = std::log(std::max(b, 1e-6f));
  const float lc = std::log(std::max(c, 1e-6f));
  const float denom = la - 2.0f * lb + lc;
  if (denom >= 0.0f) return 0.0f;
  const float offset = 0.5f * (la - lc) / denom;
  return std::max(-0.5f, std::min(0.5f, offset));
}

}  // namespace

EdgePixels extractEdgePixels(const ImageGradients& gradients, double min_gradient) {
  EdgePixels out;
  extractEdgePixels(gradients, min_gradient, &out);
  return out;
}

void extractEdgePixels(const ImageGradients& gradients, double min_gradient, EdgePixels* edges) {
  edges->index.create(gradients.magnitude.size(), CV_32SC1);
  extractEdgePixelRows(gradients, min_gradient, cv::Range(0, gradients.magnitude.rows), &edges->pixels, &edges->index);
}

void extractEdgePixelRows(const ImageGradients& gradients, double min_gradient, const cv::Range& rows,
                          std::vector<EdgePixel>* pixels, cv::Mat* index_image) {
  const cv::Mat& mag = gradients.magnitude;
  std::vector<EdgePixel>& out = *pixels;
  out.clear();
  index_image->rowRange(rows).setTo(cv::Scalar(-1));
  const float threshold = static_cast<float>(min_gradient);
  const cv::v_float32x4 threshold4 = cv::v_setall_f32(threshold);
  for (int y = std::max(rows.start, 1); y < std::min(rows.end, mag.rows - 1); ++y) {
    const float* m_prev = mag.ptr<float>(y - 1);
    const float* m = mag.ptr<float>(y);
    const float* m_next = mag.ptr<float>(y + 1);
    const float* gx = gradients.gx.ptr<float>(y);
    const float* gy = gradients.gy.ptr<float>(y);
    int* index = index_image->ptr<int>(y);
    // An edge pixel at x whose tests passed: the maximum along v (an H edge) or along u.
    const auto add = [&](int x, bool h_edge) {
      EdgePixel p;
      p.x = x;
      p.y = y;
      p.gradient = {gx[x], gy[x]};
      if (h_edge) {
        p.point_px = {static_cast<float>(x), y + logParabolaPeak(m_prev[x], m[x], m_next[x])};
        p.edge_class = gy[x] > 0.0f ? EdgeClass::HPos : EdgeClass::HNeg;
      } else {
        p.point_px = {x + logParabolaPeak(m[x - 1], m[x], m[x + 1]), static_cast<float>(y)};
        p.edge_class = gx[x] > 0.0f ? EdgeClass::VPos : EdgeClass::VNeg;
      }
      index[x] = static_cast<int>(out.size());
      out.push_back(p);
    };
    // The tests: the threshold, then a maximum along the axis nearest to the gradient.
    const auto consider = [&](int x) {
      const float m0 = m[x];
      if (m0 < threshold) return;
      const bool h_edge = std::fabs(gy[x]) >= std::fabs(gx[x]);
      if (h_edge ? m0 >= m_prev[x] && m0 > m_next[x] : m0 >= m[x - 1] && m0 > m[x + 1]) add(x, h_edge);
    };
    // Four pixels at a time, the same comparisons as consider() in vectors: only the
    // pixels that pass them go to add(). Most pixels lie below the threshold: four that
    // all do need no other load.
    int x = 1;
    for (; x + 4 <= mag.cols - 1; x += 4) {
      const cv::v_float32x4 m0 = cv::v_load(m + x);
      const cv::v_float32x4 strong = m0 >= threshold4;
      if (cv::v_signmask(strong) == 0) continue;
      const cv::v_float32x4 along_v = cv::v_abs(cv::v_load(gy + x)) >= cv::v_abs(cv::v_load(gx + x));
      const cv::v_float32x4 max_v = (m0 >= cv::v_load(m_prev + x)) & (m0 > cv::v_load(m_next + x));
      const cv::v_float32x4 max_u = (m0 >= cv::v_load(m + x - 1)) & (m0 > cv::v_load(m + x + 1));
      const int h_edges = cv::v_signmask(along_v);
      for (int passing = cv::v_signmask(strong & cv::v_select(along_v, max_v, max_u)); passing != 0; passing &= passing - 1) {
        const int k = __builtin_ctz(static_cast<unsigned>(passing));
        add(x + k, ((h_edges >> k) & 1) != 0);
      }
    }
    for (; x < mag.cols - 1; ++x) consider(x);
  }
}

void placeEdgePixelRows(const std::vector<EdgePixel>& band, size_t offset, EdgePixels* edges) {
  std::copy(band.begin(), band.end(), edges->pixels.begin() + static_cast<std::ptrdiff_t>(offset));
  for (const EdgePixel& p : band) edges->index.at<int>(p.y, p.x) += static_cast<int>(offset);
}

}  // namespace oneshot_calib::core
