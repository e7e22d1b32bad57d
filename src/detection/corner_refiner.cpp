#include "oneshot_calib/detection/corner_refiner.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

#include "oneshot_calib/detection/symmetric_corner_locator.h"

namespace oneshot_calib::core {
namespace {

constexpr double kMinResidualSigmaPx = 0.005;  ///< floor of an edge fit's residual sigma [px]
constexpr double kPriorEdgeSigmaPx = 0.05;     ///< edge point noise assumed for fits without redundancy [px]
/// Long over short side of the most foreshortened squares located along their long edge
/// (boards yawed up to about 80 deg).
constexpr double kMaxSquareAspect = 6.0;

/// Terms of the edge model d(s).
struct EdgeModel {
  bool quadratic = false;
  bool step = false;
  int terms() const { return 2 + quadratic + step; }
  void basis(double s, double* row) const {
    int k = 0;
    row[k++] = 1.0;
    row[k++] = s;
    if (quadratic) row[k++] = s * s;
    if (step) row[k++] = s < 0 ? -1.0 : 1.0;
  }
};

struct ModelFit {
  Eigen::Vector4d coeffs = Eigen::Vector4d::Zero();  ///< a, b, then c and/or e as the model has them
  double var_a = 0.0;
};

/// Matrices of at most 4x4 on the stack.
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1>;

/// Whether ldlt (of the symmetric k x k matrix A) has rcond() < min_rcond, without
/// Eigen's estimator where a bound settles it. The estimate of ||A^-1||_1 is a norm
/// ||A^-1 x||_1 / ||x||_1, so at most ||A^-1||_1 <= ||L^-T||_1 ||D^-1||_1 ||L^-1||_1 <=
/// (1 + max |L_ij|)^(2(k - 1)) / min |D_i| (L unit lower triangular): a bound on
/// ||A||_1 ||A^-1||_1 a hundred times below 1 / min_rcond means rcond() >= min_rcond.
/// Only the rest (about none in practice) runs the estimator: the same answer, cheaper.
bool illConditioned(const Eigen::LDLT<SmallMatrix>& ldlt, const SmallMatrix& A, double min_rcond) {
  const int k = static_cast<int>(A.rows());
  const SmallMatrix& ld = ldlt.matrixLDLT();
  double l_max = 0.0, d_min = std::fabs(ld(0, 0)), a_norm = 0.0;
  for (int j = 0; j < k; ++j) {
    d_min = std::min(d_min, std::fabs(ld(j, j)));
    double column = 0.0;
    for (int i = 0; i < k; ++i) {
      column += std::fabs(A(i, j));
      if (i > j) l_max = std::max(l_max, std::fabs(ld(i, j)));
    }
    a_norm = std::max(a_norm, column);
  }
  double l_inverse_norm = 1.0;  // (1 + l_max)^(k - 1)
  for (int i = 1; i < k; ++i) l_inverse_norm *= 1.0 + l_max;
  const double condition_bound = a_norm * l_inverse_norm * l_inverse_norm / d_min;
  if (condition_bound < 0.01 / min_rcond) return false;  // a NaN or infinite bound goes on to the estimate
  return ldlt.rcond() < min_rcond;
}

/// Eigen::LDLT's factorisation and solve of the symmetric K x K system A x = b (K = 2 or
/// 3), the same operations in the same order (pivot on the first largest |diagonal|, the
/// row swaps, L's column by division, the substitutions skipping zero entries), without
/// its dynamic-size overhead. Only for the clean case: false, with x untouched, where a
/// pivot is not positive and finite or the condition bound of illConditioned does not
/// settle the rcond test; the caller then takes Eigen's own path.
template <int K>
bool solveSmallLdlt(const SmallMatrix& A, const SmallVector& b, double min_rcond, double* x) {
  static_assert(K == 2 || K == 3, "the dot products below have at most two terms only for K <= 3");
  double m[K][K];  // lower triangle used: L below the diagonal, D on it
  double a_norm = 0.0;
  for (int j = 0; j < K; ++j) {
    double column = 0.0;
    for (int i = 0; i < K; ++i) {
      m[i][j] = A(i, j);
      column += std::fabs(A(i, j));
    }
    a_norm = std::max(a_norm, column);
  }
  int swaps[K];
  for (int k = 0; k < K; ++k) {
    int biggest = k;
    for (int i = k + 1; i < K; ++i)
      if (std::fabs(m[i][i]) > std::fabs(m[biggest][biggest])) biggest = i;
    swaps[k] = biggest;
    if (biggest != k) {
      for (int j = 0; j < k; ++j) std::swap(m[k][j], m[biggest][j]);
      for (int i = biggest + 1; i < K; ++i) std::swap(m[i][k], m[i][biggest]);
      std::swap(m[k][k], m[biggest][biggest]);
      for (int i = k + 1; i < biggest; ++i) std::swap(m[i][k], m[biggest][i]);
    }
    if (k > 0) {
      double temp[K];
      for (int j = 0; j < k; ++j) temp[j] = m[j][j] * m[k][j];
      double dot = m[k][0] * temp[0];
      for (int j = 1; j < k; ++j) dot += m[k][j] * temp[j];
      m[k][k] -= dot;
      for (int i = k + 1; i < K; ++i) {  // one row at most for K <= 3: Eigen's dot-product path
        double row_dot = m[i][0] * temp[0];
        for (int j = 1; j < k; ++j) row_dot += m[i][j] * temp[j];
        m[i][k] += -1.0 * row_dot;
      }
    }
    const double pivot = m[k][k];
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    for (int i = k + 1; i < K; ++i) m[i][k] /= pivot;
  }
  double l_max = 0.0, d_min = m[0][0];
  for (int j = 0; j < K; ++j) {
    d_min = std::min(d_min, m[j][j]);
    for (int i = j + 1; i < K; ++i) l_max = std::max(l_max, std::fabs(m[i][j]));
  }
  double l_inverse_norm = 1.0;
  for (int i = 1; i < K; ++i) l_inverse_norm *= 1.0 + l_max;
  if (!(a_norm * l_inverse_norm * l_inverse_norm / d_min < 0.01 / min_rcond)) return false;
  double y[K];
  for (int i = 0; i < K; ++i) y[i] = b(i);
  for (int k = 0; k < K; ++k) std::swap(y[k], y[swaps[k]]);
  for (int i = 0; i < K; ++i)
    if (y[i] != 0.0)
      for (int j = i + 1; j < K; ++j) y[j] -= y[i] * m[j][i];
  for (int i = 0; i < K; ++i) {
    if (std::fabs(m[i][i]) > std::numeric_limits<double>::min()) y[i] /= m[i][i];
    else y[i] = 0.0;
  }
  for (int i = K - 2; i >= 0; --i) {
    double dot = m[i + 1][i] * y[i + 1];
    for (int j = i + 2; j < K; ++j) dot += m[j][i] * y[j];
    y[i] -= dot;
  }
  for (int k = K - 1; k >= 0; --k) std::swap(y[k], y[swaps[k]]);
  for (int i = 0; i < K; ++i) x[i] = y[i];
  return true;
}

/// The normal equations of a model of K terms through the points: AtA (symmetric,
/// one sum per element of the lower triangle, mirrored) and Aty; returns the number of
/// points. Sums in plain arrays of the compile-time size, in the order of the points.
template <int K, typename Points>
int normalEquations(const Points& points, const EdgeModel& model, SmallMatrix* AtA, SmallVector* Aty) {
  double ata[K][K] = {}, aty[K] = {};
  int n = 0;
  double row[4];
  points([&](double s, double d) {
    model.basis(s, row);
    for (int i = 0; i < K; ++i) {
      aty[i] += row[i] * d;
      for (int j = 0; j <= i; ++j) ata[i][j] += row[i] * row[j];
    }
    ++n;
  });
  AtA->resize(K, K);
  Aty->resize(K);
  for (int i = 0; i < K; ++i) {
    (*Aty)(i) = aty[i];
    for (int j = 0; j <= i; ++j) (*AtA)(i, j) = (*AtA)(j, i) = ata[i][j];
  }
  return n;
}

/// Least squares of the model through the points that points(visit) passes to
/// visit(s, d), by its normal equations; the offset's variance only if with_variance.
template <typename Points>
bool leastSquares(const Points& points, const EdgeModel& model, bool with_variance, ModelFit* fit) {
  const int k = model.terms();
  SmallMatrix AtA;
  SmallVector Aty;
  const int n = k == 2   ? normalEquations<2>(points, model, &AtA, &Aty)
                : k == 3 ? normalEquations<3>(points, model, &AtA, &Aty)
                         : normalEquations<4>(points, model, &AtA, &Aty);
  double row[4];
  if (n < k) return false;
  if (!with_variance && k <= 3) {
    double x[3];
    if (k == 2 ? solveSmallLdlt<2>(AtA, Aty, 1e-12, x) : solveSmallLdlt<3>(AtA, Aty, 1e-12, x)) {
      fit->coeffs.setZero();
      for (int i = 0; i < k; ++i) fit->coeffs(i) = x[i];
      return true;
    }
  }
  const Eigen::LDLT<SmallMatrix> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || illConditioned(ldlt, AtA, 1e-12)) return false;
  const SmallVector x = ldlt.solve(Aty);
  fit->coeffs.setZero();
  fit->coeffs.head(k) = x;
  if (!with_variance) return true;
  double rss = 0.0;
  points([&](double s, double d) {
    model.basis(s, row);
    double predicted = 0.0;
    for (int j = 0; j < k; ++j) predicted += row[j] * x(j);
    rss += (predicted - d) * (predicted - d);
  });
  // With fewer than two degrees of freedom the residuals say little: assume the
  // prior edge noise instead.
  const double floor_px = n - k >= 2 ? kMinResidualSigmaPx : kPriorEdgeSigmaPx;
  const double sigma2 = std::max(n > k ? rss / (n - k) : 0.0, floor_px * floor_px);
  SmallVector e0 = SmallVector::Zero(k);
  e0(0) = 1.0;
  fit->var_a = sigma2 * ldlt.solve(e0)(0);
  return true;
}

/// The float image's value at q, bilinear: what cv::getRectSubPix gives for a 1x1 patch,
/// the same arithmetic in the same order where the four pixels lie inside the image
/// (its own test), OpenCV's border handling elsewhere (in *patch).
float sampleBilinear(const cv::Mat& image, const cv::Point2f& q, cv::Mat* patch) {
  const int x = cvFloor(q.x), y = cvFloor(q.y);
  if (x < 0 || x >= image.cols - 1 || y < 0 || y >= image.rows - 1) {
    cv::getRectSubPix(image, cv::Size(1, 1), q, *patch);
    return patch->at<float>(0, 0);
  }
  const float a = q.x - x, b = q.y - y;
  const float a11 = (1.f - a) * (1.f - b), a12 = a * (1.f - b), a21 = (1.f - a) * b, a22 = a * b;
  const float* top = image.ptr<float>(y) + x;
  const float* bottom = image.ptr<float>(y + 1) + x;
  return top[0] * a11 + top[1] * a12 + bottom[0] * a21 + bottom[1] * a22;
}

/// std::hypot(g.x, g.y) of a float gradient without the call: glibc's hypotf is the square
/// root of the sum of the squares in double, rounded to float (the same on 2e8 random finite
/// pairs); std::hypot itself for infinite or NaN components.
float gradientNorm(const cv::Point2f& g) {
  if (!std::isfinite(g.x) || !std::isfinite(g.y)) return std::hypot(g.x, g.y);
  return static_cast<float>(std::sqrt(static_cast<double>(g.x) * g.x + static_cast<double>(g.y) * g.y));
}

/// The (s, d) points of one RANSAC trial.
struct Trial {
  double s[3], d[3];
  int count = 0;
  void add(double s_, double d_) {
    s[count] = s_;
    d[count] = d_;
    ++count;
  }
  template <typename Visit>
  void operator()(Visit&& visit) const {
    for (int i = 0; i < count; ++i) visit(s[i], d[i]);
  }
};

}  // namespace

CornerRefiner::CornerRefiner(const ImageGradients& gradients, const EdgePixels& edges,
                             const std::vector<EdgeSegment>& segments, const DetectorOptions& options)
    : gradients_(gradients), edges_(edges), segments_(segments), options_(options) {}

void CornerRefiner::collectSamples(int segment, bool before, const cv::Point2d& origin, const cv::Point2d& t,
                                   const cv::Point2d& n, Workspace* ws) const {
  if (segment < 0) return;
  std::vector<Sample>& samples = ws->samples.all;
  const size_t first = samples.size();
  const EdgeSegment& seg = segments_[segment];
  const double far = (before ? seg.start_px - origin : seg.end_px - origin).dot(t);
  const double exclusion = std::clamp(0.3 * seg.length_px, 1.0, options_.corner_exclusion_px);
  // Distance of a point from the nearer end of the usable span: from the corner
  // itself and from the segment's far end (the next corner).
  const auto centrality = [&](double s) { return before ? std::min(-s, s - far) : std::min(s, far - s); };
  const auto sample = [&](const EdgePixel& p, const cv::Point2d& q, double s) {
    const double g = gradientNorm(p.gradient);
    return Sample{s, q.dot(n), cv::Point2d(p.gradient.x / g, p.gradient.y / g)};
  };
  for (int i : seg.pixels) {
    const EdgePixel& p = edges_.pixels[i];
    const cv::Point2d q = cv::Point2d(p.point_px) - origin;
    const double s = q.dot(t);
    if (centrality(s) >= exclusion) samples.push_back(sample(p, q, s));
  }
  // A short segment keeps at least its two most central points.
  constexpr size_t kMinSamples = 2;
  if (samples.size() - first >= kMinSamples) return;
  samples.resize(first);
  std::vector<std::pair<double, Sample>>& scored = ws->scored;
  scored.clear();
  for (int i : seg.pixels) {
    const EdgePixel& p = edges_.pixels[i];
    const cv::Point2d q = cv::Point2d(p.point_px) - origin;
    const double s = q.dot(t);
    scored.push_back({centrality(s), sample(p, q, s)});
  }
  const size_t keep = std::min(kMinSamples, scored.size());
  std::partial_sort(scored.begin(), scored.begin() + keep, scored.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t k = 0; k < keep; ++k)
    if (scored[k].first > 0.0) samples.push_back(scored[k].second);
}

bool CornerRefiner::fitEdge(int before, int after, const cv::Point2d& origin, const cv::Point2d& t, EdgeFit* fit,
                            Workspace* ws) const {
  const cv::Point2d n(-t.y, t.x);
  if (!sampleEdge(before, after, origin, t, n, ws)) return false;
  cv::RNG rng(0x5eed + before * 7919 + after);
  if (!findInliers(t, n, rng, ws) || !refitInliers(*ws, fit)) return false;
  fit->origin = origin;
  fit->t = t;
  fit->n = n;
  return true;
}

bool CornerRefiner::sampleEdge(int before, int after, const cv::Point2d& origin, const cv::Point2d& t,
                               const cv::Point2d& n, Workspace* ws) const {
  EdgeSamples& samples = ws->samples;
  samples.all.clear();
  collectSamples(before, true, origin, t, n, ws);
  samples.lo_count = samples.all.size();
  collectSamples(after, false, origin, t, n, ws);
  samples.one_sided = before < 0 || after < 0;
  const size_t lo = samples.lo_count, hi = samples.hiCount();
  return !((!samples.one_sided && (lo == 0 || hi == 0)) || lo + hi < 2);
}

bool CornerRefiner::findInliers(const cv::Point2d& t, const cv::Point2d& n, cv::RNG& rng, Workspace* ws) const {
  const EdgeSamples& samples = ws->samples;
  const std::vector<Sample>& all = samples.all;
  const size_t lo = samples.lo_count, hi = samples.hiCount();
  // Two points from one side, one from the other (a straight line through two
  // points of one side when one-sided).
  EdgeModel minimal;
  minimal.step = !samples.one_sided && std::min(lo, hi) >= 2;
  const size_t minimal_size = minimal.terms();
  const bool two_from_one_side = minimal.step || samples.one_sided;
  const double cos_max = std::cos(options_.max_gradient_angle_deg * CV_PI / 180.0);
  size_t best_count = 0;
  ws->inliers.assign(all.size(), 0);
  ws->trial_inliers.resize(all.size());
  for (int it = 0; it < options_.ransac_iterations; ++it) {
    // A point of each side and, if two_from_one_side, a second point of one of them
    // (of the only side when one-sided).
    Trial trial_points;
    const bool two_low = samples.one_sided ? lo != 0 : rng.uniform(0, 2) == 0;
    const bool a_is_lo = (two_low && lo >= 2) || hi < 2;
    const size_t a_first = a_is_lo ? 0 : lo, a_size = a_is_lo ? lo : hi;
    const size_t b_first = a_is_lo ? lo : 0, b_size = a_is_lo ? hi : lo;
    const int i0 = rng.uniform(0, static_cast<int>(a_size));
    trial_points.add(all[a_first + i0].s, all[a_first + i0].d);
    if (two_from_one_side) {
      int i1 = rng.uniform(0, static_cast<int>(a_size) - 1);
      if (i1 >= i0) ++i1;
      trial_points.add(all[a_first + i1].s, all[a_first + i1].d);
    }
    if (!samples.one_sided) {
      const int j = rng.uniform(0, static_cast<int>(b_size));
      trial_points.add(all[b_first + j].s, all[b_first + j].d);
    }
    ModelFit trial;
    if (!leastSquares(trial_points, minimal, false, &trial)) continue;
    const cv::Point2d normal = n - trial.coeffs(1) * t;
    const double norm = std::hypot(normal.x, normal.y);
    char* const inliers = ws->trial_inliers.data();
    size_t count = 0;
    size_t k = 0;
    // The minimal model a + b s [+ e sign(s)], summed term by term from 0 as a fit's basis
    // orders them.
    const double a = trial.coeffs(0), b = trial.coeffs(1), e = minimal.step ? trial.coeffs(2) : 0.0;
    const auto predicted = [&](double s) { return minimal.step ? (0.0 + a + b * s) + e * (s < 0 ? -1.0 : 1.0) : 0.0 + a + b * s; };
    // Stops as soon as the trial cannot beat the best one any more.
    for (; k < all.size() && count + (all.size() - k) > best_count; ++k) {
      const double r = std::fabs(all[k].d - predicted(all[k].s));
      const double alignment = std::fabs(all[k].gradient_dir.dot(normal)) / norm;
      inliers[k] = r < options_.ransac_inlier_px && alignment >= cos_max;
      count += inliers[k];
    }
    if (k == all.size() && count > best_count) {
      best_count = count;
      ws->inliers.swap(ws->trial_inliers);
    }
    if (best_count == all.size()) break;
  }
  return best_count >= minimal_size;
}

bool CornerRefiner::refitInliers(const Workspace& ws, EdgeFit* fit) const {
  const std::vector<Sample>& all = ws.samples.all;
  const std::vector<char>& inliers = ws.inliers;
  size_t inliers_lo = 0, inliers_total = 0;
  for (size_t k = 0; k < all.size(); ++k) {
    if (!inliers[k]) continue;
    ++inliers_total;
    inliers_lo += all[k].s < 0;
  }
  const size_t inliers_min_side = std::min(inliers_lo, inliers_total - inliers_lo);
  if (inliers_min_side == 0 && !ws.samples.one_sided) return false;
  // A step needs two inliers on each side, a bend curvature_min_points.
  EdgeModel model;
  model.step = !ws.samples.one_sided && inliers_min_side >= 2;
  model.quadratic = !ws.samples.one_sided && options_.fit_curvature &&
                    inliers_min_side >= static_cast<size_t>(options_.curvature_min_points);
  const auto inlier_points = [&](auto&& visit) {
    for (size_t k = 0; k < all.size(); ++k)
      if (inliers[k]) visit(all[k].s, all[k].d);
  };
  ModelFit result;
  if (!leastSquares(inlier_points, model, true, &result)) return false;
  fit->a = result.coeffs(0);
  fit->b = result.coeffs(1);
  fit->c = model.quadratic ? result.coeffs(2) : 0.0;
  // The covariance model (DetectorOptions::edge_noise_correlation, edge_model_error_px).
  fit->var_a = options_.edge_noise_correlation * result.var_a +
               options_.edge_model_error_px * options_.edge_model_error_px;
  return true;
}

bool CornerRefiner::intersect(const EdgeFit& h, const EdgeFit& v, const cv::Point2d& start, RefinedCorner* out) {
  Eigen::Vector2d p(start.x, start.y);
  Eigen::Matrix2d J;
  for (int iter = 0; iter < 8; ++iter) {
    Eigen::Vector2d F;
    for (int k = 0; k < 2; ++k) {
      const EdgeFit& f = k == 0 ? h : v;
      const Eigen::Vector2d q(p.x() - f.origin.x, p.y() - f.origin.y);
      const double s = q.x() * f.t.x + q.y() * f.t.y;
      const double d = q.x() * f.n.x + q.y() * f.n.y;
      F(k) = d - (f.a + f.b * s + f.c * s * s);
      const double slope = f.b + 2.0 * f.c * s;
      J.row(k) << f.n.x - slope * f.t.x, f.n.y - slope * f.t.y;
    }
    const Eigen::Vector2d step = J.partialPivLu().solve(F);
    if (!step.allFinite()) return false;
    p -= step;
    if (step.squaredNorm() < 1e-20) break;
  }
  const Eigen::Matrix2d Jinv = J.inverse();
  const Eigen::Matrix2d cov = Jinv * Eigen::Vector2d(h.var_a, v.var_a).asDiagonal() * Jinv.transpose();
  out->position_px = {p.x(), p.y()};
  out->covariance_px2 = {cov(0, 0), cov(0, 1), cov(1, 1)};
  return p.allFinite();
}

bool CornerRefiner::refine(const CornerCandidate& candidate, RefinedCorner* out) const {
  Workspace workspace;
  return refine(candidate, out, &workspace);
}

bool CornerRefiner::refine(const CornerCandidate& c, RefinedCorner* out, Workspace* ws) const {
  // Short-side corners along their long edge; so are, first, corners across a short
  // side whose short edge has one segment only (often a stray one); and corners across
  // a short side whose edge fits fail.
  if ((c.left < 0 && c.right < 0) || (c.up < 0 && c.down < 0)) return refineAlongLongEdge(c, out, ws);
  const bool long_edge_first = c.short_side_px > 0.0 && ((c.left < 0) != (c.right < 0) || (c.up < 0) != (c.down < 0));
  if (long_edge_first && refineAlongLongEdge(c, out, ws)) return true;
  cv::Point2d position = c.position_px;
  cv::Point2d t_h = direction(c.left) + direction(c.right);
  cv::Point2d t_v = direction(c.up) + direction(c.down);
  t_h *= 1.0 / std::hypot(t_h.x, t_h.y);
  t_v *= 1.0 / std::hypot(t_v.x, t_v.y);
  // Candidates whose quadrants contradict their sign already at the start (most
  // candidates that are no corner) are dropped before any fit.
  const auto along_long_edge = [&] { return !long_edge_first && c.short_side_px > 0.0 && refineAlongLongEdge(c, out, ws); };
  if (!quadrantsAlternate(c, position, t_h, t_v, false, &ws->patch)) return along_long_edge();
  // Two passes: the second re-centres the local frames on the first estimate.
  for (int pass = 0; pass < 2; ++pass) {
    EdgeFit h, v;
    if (!fitEdge(c.left, c.right, position, t_h, &h, ws) || !fitEdge(c.up, c.down, position, t_v, &v, ws))
      return along_long_edge();
    if (!intersect(h, v, position, out)) return false;
    position = out->position_px;
    t_h = h.t + h.b * h.n;
    t_v = v.t + v.b * v.n;
    t_h *= 1.0 / std::hypot(t_h.x, t_h.y);
    t_v *= 1.0 / std::hypot(t_v.x, t_v.y);
  }
  double min_length = 1e9;
  for (int s : {c.left, c.right, c.up, c.down})
    if (s >= 0) min_length = std::min(min_length, segments_[s].length_px);
  const cv::Point2d moved = out->position_px - c.position_px;
  return (std::hypot(moved.x, moved.y) <= std::max(2.0, 0.5 * min_length) &&
          quadrantsAlternate(c, out->position_px, t_h, t_v, true, &ws->patch)) ||
         along_long_edge();
}

bool CornerRefiner::quadrantsAlternate(const CornerCandidate& c, const cv::Point2d& p, const cv::Point2d& t_h,
                                       const cv::Point2d& t_v, bool with_margin, cv::Mat* patch,
                                       double min_reach_px) const {
  // Half a square side along each edge: the mean length of the edge's segments.
  const auto reach = [&](int a, int b) {
    double sum = 0;
    int n = 0;
    for (int s : {a, b})
      if (s >= 0) {
        sum += segments_[s].length_px;
        ++n;
      }
    return std::max(n > 0 ? 0.5 * sum / n : 0.0, min_reach_px);
  };
  const cv::Point2d dh = reach(c.left, c.right) * t_h, dv = reach(c.up, c.down) * t_v;
  const auto at = [&](const cv::Point2d& q) { return static_cast<double>(sampleBilinear(gradients_.smoothed, cv::Point2f(q), patch)); };
  const double tl = at(p - dh - dv), tr = at(p + dh - dv), bl = at(p - dh + dv), br = at(p + dh + dv);
  // positive: the top-left quadrant is dark, so TL and BR are dark, TR and BL bright.
  const double dark = c.positive ? std::max(tl, br) : std::max(tr, bl);
  const double bright = c.positive ? std::min(tr, bl) : std::min(tl, br);
  const double range = std::max({tl, tr, bl, br}) - std::min({tl, tr, bl, br});
  return bright - dark > (with_margin ? std::max(options_.min_gradient, 0.25 * range) : 0.0);
}

bool CornerRefiner::refineAlongLongEdge(const CornerCandidate& c, RefinedCorner* out, Workspace* ws) const {
  if (!options_.short_side_corners || c.short_side_px <= 0.0) return false;
  // An edge whose segments are far longer than a square's long side can be for this
  // short side is no side of its squares: a stray edge's junction (a board's rim, the
  // background) the candidate was matched with.
  const double max_long_px = kMaxSquareAspect * c.short_side_px;
  const auto mean_length = [&](int a, int b) {
    const double length = a >= 0 && b >= 0 ? 0.5 * (segments_[a].length_px + segments_[b].length_px) : 0.0;
    return length <= max_long_px ? length : 0.0;
  };
  const double h_length = mean_length(c.left, c.right), v_length = mean_length(c.up, c.down);
  if (h_length == 0.0 && v_length == 0.0) return false;
  const bool long_is_v = v_length >= h_length;
  const int before = long_is_v ? c.up : c.left, after = long_is_v ? c.down : c.right;
  const double long_length = std::max(h_length, v_length);
  cv::Point2d t = direction(before) + direction(after);
  t *= 1.0 / std::hypot(t.x, t.y);
  // The quadrants half the short side across the long edge (whatever segments the
  // short edge has), the short edge taken perpendicular to the long one.
  CornerCandidate long_only = c;
  (long_is_v ? long_only.left : long_only.up) = -1;
  (long_is_v ? long_only.right : long_only.down) = -1;
  const auto across = [&](const cv::Point2d& d) { return long_is_v ? cv::Point2d(d.y, -d.x) : cv::Point2d(-d.y, d.x); };
  const auto alternate = [&](const cv::Point2d& p, const cv::Point2d& d, bool with_margin) {
    const double reach_px = 0.5 * c.short_side_px;
    return long_is_v ? quadrantsAlternate(long_only, p, across(d), d, with_margin, &ws->patch, reach_px)
                     : quadrantsAlternate(long_only, p, d, across(d), with_margin, &ws->patch, reach_px);
  };
  // From the long edge's junction: a stray short segment may have moved the candidate.
  const cv::Point2d start = 0.5 * (segments_[before].end_px + segments_[after].start_px);
  cv::Point2d position = start;
  if (!alternate(position, t, false)) return false;
  // D sampled inside the squares beside the long edge, clear of the next long edge;
  // the search along it within a quarter of the long square.
  const double lateral_px = std::clamp(0.4 * c.short_side_px, 1.0, 3.0);
  const double window_px = std::clamp(0.25 * long_length, 1.5, 3.0);
  const SymmetricCornerLocator locator(gradients_.smoothed, options_);
  // A cheap look along the segments' own line first: most candidates that are no
  // corner show no zero crossing there, and need no edge fit.
  const LongEdge rough{start, t, cv::Point2d(-t.y, t.x)};
  if (!locator.locate(rough, lateral_px, window_px, out)) return false;
  for (int pass = 0; pass < 2; ++pass) {
    EdgeFit fit;
    if (!fitEdge(before, after, position, t, &fit, ws)) return false;
    const LongEdge edge{fit.origin, fit.t, fit.n, fit.a, fit.b, fit.c, fit.var_a};
    if (!locator.locate(edge, lateral_px, window_px, out)) return false;
    position = out->position_px;
    t = fit.t + fit.b * fit.n;
    t *= 1.0 / std::hypot(t.x, t.y);
  }
  const cv::Point2d moved = out->position_px - start;
  return std::hypot(moved.x, moved.y) <= std::max(2.0, 0.5 * c.short_side_px) && alternate(position, t, true);
}

cv::Point2d CornerRefiner::direction(int segment) const {
  return segment >= 0 ? segments_[segment].direction : cv::Point2d(0, 0);
}

}  // namespace oneshot_calib::core
