#include "oneshot_calib/detection/corner_refiner.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>

namespace oneshot_calib::core {
namespace {

constexpr double kMinResidualSigmaPx = 0.005;  ///< floor of an edge fit's residual sigma [px]
constexpr double kPriorEdgeSigmaPx = 0.05;     ///< edge point noise assumed for fits without redundancy [px]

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

bool leastSquares(const std::vector<double>& s, const std::vector<double>& d, const EdgeModel& model, ModelFit* fit) {
  const int k = model.terms();
  const int n = static_cast<int>(s.size());
  if (n < k) return false;
  Eigen::MatrixXd A(n, k);
  Eigen::VectorXd y(n);
  double row[4];
  for (int i = 0; i < n; ++i) {
    model.basis(s[i], row);
    for (int j = 0; j < k; ++j) A(i, j) = row[j];
    y(i) = d[i];
  }
  const Eigen::MatrixXd AtA = A.transpose() * A;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-12) return false;
  const Eigen::VectorXd x = ldlt.solve(A.transpose() * y);
  const double rss = (A * x - y).squaredNorm();
  // With fewer than two degrees of freedom the residuals say little: assume the
  // prior edge noise instead.
  const double floor_px = n - k >= 2 ? kMinResidualSigmaPx : kPriorEdgeSigmaPx;
  const double sigma2 = std::max(n > k ? rss / (n - k) : 0.0, floor_px * floor_px);
  const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(k, k));
  fit->coeffs.setZero();
  fit->coeffs.head(k) = x;
  fit->var_a = sigma2 * cov(0, 0);
  return true;
}

double evaluate(const ModelFit& fit, const EdgeModel& model, double s) {
  double row[4];
  model.basis(s, row);
  double v = 0;
  for (int j = 0; j < model.terms(); ++j) v += fit.coeffs(j) * row[j];
  return v;
}

}  // namespace

CornerRefiner::CornerRefiner(const ImageGradients& gradients, const EdgePixels& edges,
                             const std::vector<EdgeSegment>& segments, const DetectorOptions& options)
    : gradients_(gradients), edges_(edges), segments_(segments), options_(options) {}

std::vector<CornerRefiner::Sample> CornerRefiner::collectSamples(int segment, bool before, const cv::Point2d& origin,
                                                                 const cv::Point2d& t, const cv::Point2d& n) const {
  std::vector<Sample> samples;
  if (segment < 0) return samples;
  const EdgeSegment& seg = segments_[segment];
  const double far = (before ? seg.start_px - origin : seg.end_px - origin).dot(t);
  const double exclusion = std::clamp(0.3 * seg.length_px, 1.0, options_.corner_exclusion_px);
  // Distance of a point from the nearer end of the usable span: from the corner
  // itself and from the segment's far end (the next corner).
  std::vector<std::pair<double, Sample>> scored;
  for (int i : seg.pixels) {
    const EdgePixel& p = edges_.pixels[i];
    const cv::Point2d q = cv::Point2d(p.point_px) - origin;
    const double s = q.dot(t);
    const double g = std::hypot(p.gradient.x, p.gradient.y);
    const double centrality = before ? std::min(-s, s - far) : std::min(s, far - s);
    scored.push_back({centrality, {s, q.dot(n), cv::Point2d(p.gradient.x / g, p.gradient.y / g)}});
  }
  for (const auto& [centrality, sample] : scored)
    if (centrality >= exclusion) samples.push_back(sample);
  // A short segment keeps at least its two most central points.
  constexpr size_t kMinSamples = 2;
  if (samples.size() < kMinSamples) {
    const size_t keep = std::min(kMinSamples, scored.size());
    std::partial_sort(scored.begin(), scored.begin() + keep, scored.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    samples.clear();
    for (size_t k = 0; k < keep; ++k)
      if (scored[k].first > 0.0) samples.push_back(scored[k].second);
  }
  return samples;
}

bool CornerRefiner::fitEdge(int before, int after, const cv::Point2d& origin, const cv::Point2d& t,
                            EdgeFit* fit) const {
  const cv::Point2d n(-t.y, t.x);
  EdgeSamples samples;
  if (!sampleEdge(before, after, origin, t, n, &samples)) return false;
  cv::RNG rng(0x5eed + before * 7919 + after);
  std::vector<bool> inliers;
  if (!findInliers(samples, t, n, rng, &inliers) || !refitInliers(samples, inliers, fit)) return false;
  fit->origin = origin;
  fit->t = t;
  fit->n = n;
  return true;
}

bool CornerRefiner::sampleEdge(int before, int after, const cv::Point2d& origin, const cv::Point2d& t,
                               const cv::Point2d& n, EdgeSamples* samples) const {
  samples->lo = collectSamples(before, true, origin, t, n);
  samples->hi = collectSamples(after, false, origin, t, n);
  samples->one_sided = before < 0 || after < 0;
  const std::vector<Sample>& lo = samples->lo;
  const std::vector<Sample>& hi = samples->hi;
  if ((!samples->one_sided && (lo.empty() || hi.empty())) || lo.size() + hi.size() < 2) return false;
  samples->all = lo;
  samples->all.insert(samples->all.end(), hi.begin(), hi.end());
  return true;
}

void CornerRefiner::drawTrial(const EdgeSamples& samples, bool two_from_one_side, cv::RNG& rng, std::vector<double>* ss,
                              std::vector<double>* dd) {
  const std::vector<Sample>& lo = samples.lo;
  const std::vector<Sample>& hi = samples.hi;
  ss->clear();
  dd->clear();
  const bool two_low = samples.one_sided ? !lo.empty() : rng.uniform(0, 2) == 0;
  const std::vector<Sample>& a = (two_low && lo.size() >= 2) || hi.size() < 2 ? lo : hi;
  const std::vector<Sample>& b = &a == &lo ? hi : lo;
  const int i0 = rng.uniform(0, static_cast<int>(a.size()));
  ss->push_back(a[i0].s);
  dd->push_back(a[i0].d);
  if (two_from_one_side) {
    int i1 = rng.uniform(0, static_cast<int>(a.size()) - 1);
    if (i1 >= i0) ++i1;
    ss->push_back(a[i1].s);
    dd->push_back(a[i1].d);
  }
  if (!samples.one_sided) {
    const int j = rng.uniform(0, static_cast<int>(b.size()));
    ss->push_back(b[j].s);
    dd->push_back(b[j].d);
  }
}

bool CornerRefiner::findInliers(const EdgeSamples& samples, const cv::Point2d& t, const cv::Point2d& n, cv::RNG& rng,
                                std::vector<bool>* best_inliers) const {
  const std::vector<Sample>& all = samples.all;
  // Two points from one side, one from the other (a straight line through two
  // points of one side when one-sided).
  EdgeModel minimal;
  minimal.step = !samples.one_sided && std::min(samples.lo.size(), samples.hi.size()) >= 2;
  const size_t minimal_size = minimal.terms();
  const bool sample_two_first = minimal.step || samples.one_sided;
  const double cos_max = std::cos(options_.max_gradient_angle_deg * CV_PI / 180.0);
  size_t best_count = 0;
  std::vector<double> ss, dd;
  for (int it = 0; it < options_.ransac_iterations; ++it) {
    drawTrial(samples, sample_two_first, rng, &ss, &dd);
    ModelFit trial;
    if (!leastSquares(ss, dd, minimal, &trial)) continue;
    const cv::Point2d normal = n - trial.coeffs(1) * t;
    const double norm = std::hypot(normal.x, normal.y);
    std::vector<bool> inliers(all.size());
    size_t count = 0;
    for (size_t k = 0; k < all.size(); ++k) {
      const double r = std::fabs(all[k].d - evaluate(trial, minimal, all[k].s));
      const double alignment = std::fabs(all[k].gradient_dir.dot(normal)) / norm;
      inliers[k] = r < options_.ransac_inlier_px && alignment >= cos_max;
      count += inliers[k];
    }
    if (count > best_count) {
      best_count = count;
      best_inliers->swap(inliers);
    }
    if (best_count == all.size()) break;
  }
  return best_count >= minimal_size;
}

bool CornerRefiner::refitInliers(const EdgeSamples& samples, const std::vector<bool>& inliers, EdgeFit* fit) const {
  std::vector<double> ss, dd;
  size_t inliers_lo = 0;
  for (size_t k = 0; k < samples.all.size(); ++k) {
    if (!inliers[k]) continue;
    ss.push_back(samples.all[k].s);
    dd.push_back(samples.all[k].d);
    inliers_lo += samples.all[k].s < 0;
  }
  const size_t inliers_min_side = std::min(inliers_lo, ss.size() - inliers_lo);
  if (inliers_min_side == 0 && !samples.one_sided) return false;
  // A step needs two inliers on each side, a bend curvature_min_points.
  EdgeModel model;
  model.step = !samples.one_sided && inliers_min_side >= 2;
  model.quadratic = !samples.one_sided && options_.fit_curvature &&
                    inliers_min_side >= static_cast<size_t>(options_.curvature_min_points);
  ModelFit result;
  if (!leastSquares(ss, dd, model, &result)) return false;
  fit->a = result.coeffs(0);
  fit->b = result.coeffs(1);
  fit->c = model.quadratic ? result.coeffs(2) : 0.0;
  fit->var_a = result.var_a;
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

bool CornerRefiner::refine(const CornerCandidate& c, RefinedCorner* out) const {
  cv::Point2d position = c.position_px;
  cv::Point2d t_h = direction(c.left) + direction(c.right);
  cv::Point2d t_v = direction(c.up) + direction(c.down);
  t_h *= 1.0 / std::hypot(t_h.x, t_h.y);
  t_v *= 1.0 / std::hypot(t_v.x, t_v.y);
  // Two passes: the second re-centres the local frames on the first estimate.
  for (int pass = 0; pass < 2; ++pass) {
    EdgeFit h, v;
    if (!fitEdge(c.left, c.right, position, t_h, &h) || !fitEdge(c.up, c.down, position, t_v, &v)) return false;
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
  return std::hypot(moved.x, moved.y) <= std::max(2.0, 0.5 * min_length) &&
         quadrantsAlternate(c, out->position_px, t_h, t_v);
}

bool CornerRefiner::quadrantsAlternate(const CornerCandidate& c, const cv::Point2d& p, const cv::Point2d& t_h,
                                       const cv::Point2d& t_v) const {
  // Half a square side along each edge: the mean length of the edge's segments.
  const auto reach = [&](int a, int b) {
    double sum = 0;
    int n = 0;
    for (int s : {a, b})
      if (s >= 0) {
        sum += segments_[s].length_px;
        ++n;
      }
    return 0.5 * sum / n;
  };
  const cv::Point2d dh = reach(c.left, c.right) * t_h, dv = reach(c.up, c.down) * t_v;
  const auto at = [&](const cv::Point2d& q) {
    cv::Mat patch;
    cv::getRectSubPix(gradients_.smoothed, cv::Size(1, 1), cv::Point2f(q), patch);
    return static_cast<double>(patch.at<float>(0, 0));
  };
  const double tl = at(p - dh - dv), tr = at(p + dh - dv), bl = at(p - dh + dv), br = at(p + dh + dv);
  // positive: the top-left quadrant is dark, so TL and BR are dark, TR and BL bright.
  const double dark = c.positive ? std::max(tl, br) : std::max(tr, bl);
  const double bright = c.positive ? std::min(tr, bl) : std::min(tl, br);
  const double range = std::max({tl, tr, bl, br}) - std::min({tl, tr, bl, br});
  return bright - dark > std::max(options_.min_gradient, 0.25 * range);
}

cv::Point2d CornerRefiner::direction(int segment) const {
  return segment >= 0 ? segments_[segment].direction : cv::Point2d(0, 0);
}

}  // namespace oneshot_calib::core
