#include "oneshot_calib/detection/junction_model_refiner.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace oneshot_calib::core {
namespace {

constexpr int kMaxRadius = 8;                              ///< largest window radius [px]
constexpr int kMaxPixels = (2 * kMaxRadius + 3) * (2 * kMaxRadius + 3);
constexpr int kParams = 7;                                 ///< c (2), two angles, sigma, mean, amplitude
constexpr int kMaxEvaluations = 30;
constexpr double kConvergedPx = 1e-3;
constexpr int kMaxRounds = 4;           ///< re-centrings of the taper
constexpr double kCentredPx = 1e-2;     ///< the taper's centre counts as the estimate within this
constexpr double kStartSigmaPx = 1.0;
constexpr double kMinSigmaPx = 0.25, kMaxSigmaPx = 4.0;
constexpr double kMaxCorrelation = 0.95;                   ///< |n1.n2|: edges within 18 deg of parallel fail
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;
constexpr double kPi = 3.14159265358979323846;
constexpr double kNegligible = 18.0;

/// 4-point Gauss-Legendre nodes and weights on [-1, 1]: Phi2 within 6e-7 of the amplitude
/// for |rho| <= 0.7 (edges 45 deg or more apart).
constexpr std::array<double, 4> kNodes = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                          0.8611363115940526};
constexpr std::array<double, 4> kWeights = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                            0.3478548451374538};

/// erf(x) from exp(-x^2) (Abramowitz and Stegun 7.1.26, absolute error below 1.5e-7,
/// 1.5e-5 grey levels at an amplitude of 100): the model's Gaussian densities and erfs
/// share their exponentials.
inline double erfWithGauss(double x, double gauss) {
  const double t = 1.0 / (1.0 + 0.3275911 * std::fabs(x));
  const double poly = t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429))));
  const double magnitude = 1.0 - poly * gauss;
  return x < 0.0 ? -magnitude : magnitude;
}
inline double erf(double x) { return erfWithGauss(x, std::exp(-x * x)); }

using Params = Eigen::Matrix<double, kParams, 1>;
using Matrix = Eigen::Matrix<double, kParams, kParams>;

struct Pixel {
  double du, dv;  ///< from the window's fixed origin [px]
  double value;
};

/// What one parameter set needs per pixel, computed once per evaluation.
struct Geometry {
  Eigen::Vector2d c, n1, n2, t1, t2;
  double sigma, mean, amplitude;
  double rho, s, inv_s;
  double half_alpha;                  ///< half of asin(rho), the quadrature's interval
  std::array<double, kNodes.size()> sin_phi, inv_two_cos2;
  bool valid = false;

  explicit Geometry(const Params& p) {
    c = p.head<2>();
    n1 = {std::cos(p(2)), std::sin(p(2))};
    n2 = {std::cos(p(3)), std::sin(p(3))};
    t1 = {-n1.y(), n1.x()};
    t2 = {-n2.y(), n2.x()};
    sigma = p(4), mean = p(5), amplitude = p(6);
    rho = n1.dot(n2);
    valid = std::fabs(rho) < kMaxCorrelation && sigma > kMinSigmaPx && sigma < kMaxSigmaPx;
    s = std::sqrt(std::max(1e-12, 1.0 - rho * rho));
    inv_s = 1.0 / s;
    half_alpha = 0.5 * std::asin(std::clamp(rho, -1.0, 1.0));
    for (size_t j = 0; j < kNodes.size(); ++j) {
      const double phi = half_alpha * (1.0 + kNodes[j]);
      sin_phi[j] = std::sin(phi);
      const double cos_phi = std::cos(phi);
      inv_two_cos2[j] = 0.5 / (cos_phi * cos_phi);
    }
  }

  /// The blurred junction E at offset d from the corner, and its derivatives by h, k, rho.
  double junction(double h, double k, double* e_h, double* e_k, double* e_rho) const {
    // Terms below exp(-kNegligible) (1e-8 of the amplitude) are left out: far from an
    // edge its erf is +-1 and its density 0.
    const double hh = h * h, kk = k * k, hk = h * k;
    double q = 0.0;
    // Q's integrand is below exp(-(h^2 + k^2 - 2 |h k rho|) / 2), below exp(-(h^2 + k^2) / 2)
    // where h k and rho differ in sign.
    if (hh + kk - (hk * rho > 0.0 ? 2.0 * std::fabs(hk * rho) : 0.0) < 2.0 * kNegligible) {
      for (size_t j = 0; j < kNodes.size(); ++j)
        q += kWeights[j] * std::exp(-(hh + kk - 2.0 * hk * sin_phi[j]) * inv_two_cos2[j]);
      q *= half_alpha / (2.0 * kPi);
    }
    // The density of (h, k) is exp(-h^2 / 2) exp(-z_k^2) with z_k = (k - rho h) / (s sqrt 2),
    // the argument of the erf in dE/dh: one exponential each.
    const bool near_h = hh < 2.0 * kNegligible, near_k = kk < 2.0 * kNegligible;
    const double gauss_h = near_h ? std::exp(-0.5 * hh) : 0.0, gauss_k = near_k ? std::exp(-0.5 * kk) : 0.0;
    const double z_k = (k - rho * h) * inv_s * kInvSqrt2, z_h = (h - rho * k) * inv_s * kInvSqrt2;
    const double gauss_z_k = near_h ? std::exp(-z_k * z_k) : 0.0;
    *e_h = near_h ? 2.0 * kInvSqrt2Pi * gauss_h * erfWithGauss(z_k, gauss_z_k) : 0.0;
    *e_k = near_k ? 2.0 * kInvSqrt2Pi * gauss_k * erf(z_h) : 0.0;
    *e_rho = 2.0 / (kPi * s) * gauss_h * gauss_z_k;
    return erfWithGauss(h * kInvSqrt2, gauss_h) * erfWithGauss(k * kInvSqrt2, gauss_k) + 4.0 * q;
  }

  /// Model value at d = x - c and its gradient by the parameters.
  double model(const Eigen::Vector2d& d, Params* jac) const {
    const double a = n1.dot(d), b = n2.dot(d);
    const double h = a / sigma, k = b / sigma;
    double e_h, e_k, e_rho;
    const double e = junction(h, k, &e_h, &e_k, &e_rho);
    const double inv_sigma = 1.0 / sigma;
    const Eigen::Vector2d de_dc = -(e_h * n1 + e_k * n2) * inv_sigma;
    (*jac)(0) = amplitude * de_dc.x();
    (*jac)(1) = amplitude * de_dc.y();
    (*jac)(2) = amplitude * (e_h * t1.dot(d) * inv_sigma + e_rho * t1.dot(n2));
    (*jac)(3) = amplitude * (e_k * t2.dot(d) * inv_sigma + e_rho * n1.dot(t2));
    (*jac)(4) = amplitude * -(e_h * h + e_k * k) * inv_sigma;
    (*jac)(5) = 1.0;
    (*jac)(6) = e;
    return mean + amplitude * e;
  }
};

/// The window's pixels and the fit's sums.
struct Window {
  std::array<Pixel, kMaxPixels> pixels;
  int count = 0;
  Eigen::Vector2d origin;
  double radius = 0.0;
  double clip = std::numeric_limits<double>::infinity();

  /// Taper of a pixel for a window centred at c: (1 - r^2 / R^2)^2 inside R.
  double weight(const Pixel& px, const Eigen::Vector2d& c) const {
    const double du = origin.x() + px.du - c.x(), dv = origin.y() + px.dv - c.y();
    const double q = 1.0 - (du * du + dv * dv) / (radius * radius);
    return q > 0.0 ? q * q : 0.0;
  }
};

struct Sums {
  Matrix h = Matrix::Zero();       ///< sum w J J^T
  Matrix b = Matrix::Zero();       ///< sum w^2 J J^T (the sandwich's middle)
  Params g = Params::Zero();       ///< sum w J r
  double cost = 0.0;               ///< sum w r^2
  double weight = 0.0;             ///< sum w
  int used = 0;                    ///< pixels of positive weight
};

/// m += w j j^T, upper triangle only.
inline void addOuterProduct(const Params& j, double w, Matrix* m) {
  for (int c = 0; c < kParams; ++c) {
    const double wj = w * j(c);
    for (int r = 0; r <= c; ++r) (*m)(r, c) += wj * j(r);
  }
}

/// The weighted sums of the model `p` over the window tapered about `centre`, h and g
/// (upper triangle of h only); with `sandwich` also b, and h in full.
bool accumulate(const Window& w, const Params& p, const Eigen::Vector2d& centre, bool sandwich, Sums* out) {
  const Geometry geo(p);
  if (!geo.valid) return false;
  *out = Sums();
  Params jac;
  for (int i = 0; i < w.count; ++i) {
    const Pixel& px = w.pixels[i];
    const double wt = w.weight(px, centre);
    if (wt <= 0.0) continue;
    const Eigen::Vector2d d(w.origin.x() + px.du - geo.c.x(), w.origin.y() + px.dv - geo.c.y());
    double m = geo.model(d, &jac);
    if (m > w.clip) {
      m = w.clip;
      jac.setZero();
    }
    const double r = px.value - m;
    out->cost += wt * r * r;
    out->weight += wt;
    ++out->used;
    addOuterProduct(jac, wt, &out->h);
    out->g.noalias() += (wt * r) * jac;
    if (sandwich) addOuterProduct(jac, wt * wt, &out->b);
  }
  if (sandwich) {
    out->h = out->h.selfadjointView<Eigen::Upper>();
    out->b = out->b.selfadjointView<Eigen::Upper>();
  }
  return out->used > 2 * kParams;
}

template <typename T>
void readWindow(const cv::Mat& grey, int u0, int v0, int half, double radius, Window* w) {
  const double reach = (radius + 1.0) * (radius + 1.0);
  for (int dv = -half; dv <= half; ++dv) {
    const T* row = grey.ptr<T>(v0 + dv);
    for (int du = -half; du <= half; ++du) {
      if (du * du + dv * dv > reach) continue;
      w->pixels[w->count++] = {static_cast<double>(du), static_cast<double>(dv), static_cast<double>(row[u0 + du])};
    }
  }
}

double clipLevel(int depth) {
  if (depth == CV_8U) return 255.0;
  if (depth == CV_16U) return 65535.0;
  return std::numeric_limits<double>::infinity();
}

}  // namespace

JunctionModelRefiner::JunctionModelRefiner(const cv::Mat& grey, const JunctionModelOptions& options)
    : grey_(grey), options_(options) {}

bool JunctionModelRefiner::fit(const cv::Point2d& start, const cv::Point2d edge_dir[2], double window_radius_px,
                               JunctionFit* out) const {
  const double radius =
      std::min({window_radius_px, options_.junction_max_window_px, static_cast<double>(kMaxRadius)});
  if (!(radius > 1.0) || !std::isfinite(start.x) || !std::isfinite(start.y)) return false;
  const int u0 = static_cast<int>(std::lround(start.x)), v0 = static_cast<int>(std::lround(start.y));
  const int half = static_cast<int>(std::ceil(radius)) + 1;
  if (u0 - half < 0 || v0 - half < 0 || u0 + half >= grey_.cols || v0 + half >= grey_.rows) return false;
  Window w;
  w.origin = {static_cast<double>(u0), static_cast<double>(v0)};
  w.radius = radius;
  switch (grey_.depth()) {
    case CV_8U: readWindow<unsigned char>(grey_, u0, v0, half, radius, &w); break;
    case CV_16U: readWindow<unsigned short>(grey_, u0, v0, half, radius, &w); break;
    case CV_32F: readWindow<float>(grey_, u0, v0, half, radius, &w); break;
    default: return false;
  }
  const double clip = clipLevel(grey_.depth());
  bool clipped = false;
  for (int i = 0; i < w.count; ++i) clipped = clipped || w.pixels[i].value >= clip;
  if (clipped) w.clip = clip;

  // Start: the given corner and edges, sigma kStartSigmaPx, levels by linear least squares.
  Params p;
  p(0) = start.x, p(1) = start.y;
  for (int k = 0; k < 2; ++k) p(2 + k) = std::atan2(edge_dir[k].x, -edge_dir[k].y);  // normal = edge turned by -90 deg
  p(4) = kStartSigmaPx, p(5) = 0.0, p(6) = 1.0;
  {
    const Geometry geo(p);
    if (!geo.valid) return false;
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    Params jac;
    for (int i = 0; i < w.count; ++i) {
      const Pixel& px = w.pixels[i];
      const double wt = w.weight(px, p.head<2>());
      if (wt <= 0.0 || px.value >= w.clip) continue;
      const double e = geo.model({w.origin.x() + px.du - p(0), w.origin.y() + px.dv - p(1)}, &jac) - geo.mean;
      const Eigen::Vector2d row(1.0, e);
      a.noalias() += wt * row * row.transpose();
      rhs += wt * px.value * row;
    }
    const Eigen::Vector2d levels = a.ldlt().solve(rhs);
    if (!levels.allFinite() || std::fabs(levels(1)) < 1e-6) return false;
    p(5) = levels(0), p(6) = levels(1);
  }

  // Levenberg-Marquardt with the taper about a fixed centre, one pass over the window
  // per evaluation (an accepted trial's sums are the next step's); then the taper is
  // re-centred on the estimate and the fit repeated until the centre stays.
  Sums sums, trial;
  bool centred = false;
  int evaluations = 0;
  for (int round = 0; round < kMaxRounds && !centred; ++round) {
    const Eigen::Vector2d centre = p.head<2>();
    if (!accumulate(w, p, centre, false, &sums)) return false;
    double lambda = 1e-3;
    bool converged = false;
    while (!converged && evaluations++ < kMaxEvaluations) {
      Matrix damped = sums.h.selfadjointView<Eigen::Upper>();
      damped.diagonal() += lambda * sums.h.diagonal().cwiseMax(1e-12);
      const Params step = damped.ldlt().solve(sums.g);
      if (!step.allFinite()) return false;
      const Params candidate = p + step;
      if (accumulate(w, candidate, centre, false, &trial) && trial.cost <= sums.cost) {
        converged = step.head<2>().norm() < kConvergedPx && std::fabs(step(4)) < 1e-3;
        p = candidate;
        lambda = std::max(1e-7, lambda / 3.0);
        std::swap(sums, trial);
      } else {
        lambda *= 4.0;
        if (lambda > 1e6) return false;
      }
    }
    if (!converged) return false;
    centred = (p.head<2>() - centre).norm() < kCentredPx;
  }
  if (!centred) return false;
  const cv::Point2d position(p(0), p(1));
  const cv::Point2d moved = position - start;
  if (std::hypot(moved.x, moved.y) > options_.junction_max_shift_px) return false;

  // Sandwich covariance from the residuals at the solution.
  if (!accumulate(w, p, p.head<2>(), true, &sums)) return false;
  const Eigen::LDLT<Matrix> ldlt(sums.h);
  if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-12) return false;
  const Matrix h_inv = ldlt.solve(Matrix::Identity());
  const double n = sums.used;
  const double var_residual = sums.cost / sums.weight * n / (n - kParams);
  const Matrix cov = var_residual * h_inv * sums.b * h_inv;
  const double model2 = options_.junction_model_error_px * options_.junction_model_error_px;
  out->position_px = position;
  out->covariance_px2 = {cov(0, 0) + model2, cov(0, 1), cov(1, 1) + model2};
  out->normal_angle_rad[0] = p(2);
  out->normal_angle_rad[1] = p(3);
  out->blur_sigma_px = p(4);
  out->mean = p(5);
  out->amplitude = std::fabs(p(6));
  out->residual_rms = std::sqrt(sums.cost / sums.weight);
  out->clipped = clipped;
  return out->covariance_px2[0] > 0.0 && out->covariance_px2[2] > 0.0;
}

bool JunctionModelRefiner::refineCorner(const Board& board, int index, JunctionFit* out) const {
  if (options_.junction_max_square_px <= 0.0) return false;
  const int r = index / board.cols, c = index % board.cols;
  // Direction and mean distance to the neighbours of (r, c) along one grid axis.
  const auto axis = [&](int dr, int dc, cv::Point2d* dir, double* side) {
    const int r0 = std::max(0, r - dr), c0 = std::max(0, c - dc);
    const int r1 = std::min(board.rows - 1, r + dr), c1 = std::min(board.cols - 1, c + dc);
    const cv::Point2d span = board.corner(r1, c1) - board.corner(r0, c0);
    const double length = std::hypot(span.x, span.y);
    *side = length / ((r1 - r0) + (c1 - c0));
    *dir = span * (1.0 / length);
  };
  cv::Point2d dirs[2];
  double row_side = 0.0, col_side = 0.0;
  axis(0, 1, &dirs[0], &row_side);
  axis(1, 0, &dirs[1], &col_side);
  const double side = std::min(row_side, col_side);
  if (!(side < options_.junction_max_square_px)) return false;
  return fit(board.corner(r, c), dirs, options_.junction_window_ratio * side, out);
}

}  // namespace oneshot_calib::core
