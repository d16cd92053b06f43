// Piecewise cubic profile curves: spline construction, evaluation, closest-point projection.
#include "quakerail/contact/profile_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace quakerail::contact {

Mat2 rotation2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat2 r;
  r << c, -s, s, c;
  return r;
}

// Slopes of a C2 cubic spline through (s_i, y_i) with clamped end slopes (Thomas algorithm on the
// standard tridiagonal slope system).
static std::vector<double> spline_slopes(const std::vector<double>& s, const std::vector<double>& y) {
  const std::size_t n = s.size();
  std::vector<double> m(n, 0.0);
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = s[i + 1] - s[i];
    delta[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) {
    m[0] = m[1] = delta[0];
    return m;
  }
  // End slopes from the parabola through the three end points.
  m[0] = delta[0] - h[0] * (delta[1] - delta[0]) / (h[0] + h[1]);
  m[n - 1] = delta[n - 2] + h[n - 2] * (delta[n - 2] - delta[n - 3]) / (h[n - 3] + h[n - 2]);
  if (n == 3) {
    // One interior equation.
    m[1] = (3.0 * (h[1] * delta[0] + h[0] * delta[1]) - h[1] * m[0] - h[0] * m[2]) /
           (2.0 * (h[0] + h[1]));
    return m;
  }
  // Interior rows: h_i m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_{i-1} m_{i+1} = 3 (h_i Δ_{i-1} + h_{i-1} Δ_i).
  const std::size_t k = n - 2;
  std::vector<double> diag(k), upper(k), rhs(k);
  std::vector<double> lower(k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = j + 1;
    lower[j] = h[i];
    diag[j] = 2.0 * (h[i - 1] + h[i]);
    upper[j] = h[i - 1];
    rhs[j] = 3.0 * (h[i] * delta[i - 1] + h[i - 1] * delta[i]);
  }
  rhs[0] -= lower[0] * m[0];
  rhs[k - 1] -= upper[k - 1] * m[n - 1];
  for (std::size_t j = 1; j < k; ++j) {
    const double w = lower[j] / diag[j - 1];
    diag[j] -= w * upper[j - 1];
    rhs[j] -= w * rhs[j - 1];
  }
  m[k] = rhs[k - 1] / diag[k - 1];
  for (std::size_t j = k - 1; j-- > 0;) m[j + 1] = (rhs[j] - upper[j] * m[j + 2]) / diag[j];
  return m;
}

ProfileCurve ProfileCurve::interpolate(std::span<const Vec2> points) {
  if (points.size() < 2) throw std::invalid_argument("ProfileCurve::interpolate: fewer than 2 points");
  // Chord-length parameter.
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double d = (points[i] - points[i - 1]).norm();
    if (!(d > 0.0)) throw std::invalid_argument("ProfileCurve::interpolate: coincident points");
    s[i] = s[i - 1] + d;
  }
  // Slopes per coordinate, then Hermite segments.
  std::vector<double> yu(points.size()), yv(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    yu[i] = points[i].x();
    yv[i] = points[i].y();
  }
  const auto mu = spline_slopes(s, yu);
  const auto mv = spline_slopes(s, yv);
  std::vector<Vec2> dp(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) dp[i] = Vec2(mu[i], mv[i]);
  return hermite(s, points, dp);
}

ProfileCurve ProfileCurve::hermite(std::span<const double> s, std::span<const Vec2> p,
                                   std::span<const Vec2> dp) {
  if (s.size() < 2 || p.size() != s.size() || dp.size() != s.size())
    throw std::invalid_argument("ProfileCurve::hermite: need >= 2 samples of equal count");
  ProfileCurve c;
  c.knots_.assign(s.begin(), s.end());
  c.cubic_.resize(s.size() - 1);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double h = s[i + 1] - s[i];
    if (!(h > 0.0)) throw std::invalid_argument("ProfileCurve::hermite: parameters not increasing");
    const Vec2 delta = (p[i + 1] - p[i]) / h;
    Cubic& q = c.cubic_[i];
    q.a = p[i];
    q.b = dp[i];
    q.c = (3.0 * delta - 2.0 * dp[i] - dp[i + 1]) / h;
    q.d = (dp[i] + dp[i + 1] - 2.0 * delta) / (h * h);
  }
  return c;
}

Vec2 ProfileCurve::node(std::size_t i) const {
  if (i < cubic_.size()) return cubic_[i].a;
  std::size_t h = cubic_.size() - 1;
  return eval(knots_.back(), h).p;
}

std::size_t ProfileCurve::locate(double s, std::size_t hint) const {
  const std::size_t nseg = cubic_.size();
  if (hint >= nseg) hint = nseg - 1;
  // Fast path: still in the hinted segment.
  if (s >= knots_[hint] && s < knots_[hint + 1]) return hint;
  // Walk a few segments from the hint, else bisect.
  for (int step = 0; step < 4; ++step) {
    if (s < knots_[hint]) {
      if (hint == 0) return 0;
      --hint;
    } else if (s >= knots_[hint + 1]) {
      if (hint + 1 >= nseg) return nseg - 1;
      ++hint;
    } else {
      return hint;
    }
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - knots_.begin() - 1, 0));
  return std::min(i, nseg - 1);
}

inline ProfileCurve::Sample ProfileCurve::sample_at(double s, std::size_t& hint) const {
  // Fast path of locate(): s still in the hinted segment.
  if (!(hint < cubic_.size() && s >= knots_[hint] && s < knots_[hint + 1])) hint = locate(s, hint);
  const Cubic& q = cubic_[hint];
  const double t = s - knots_[hint];
  Sample r;
  r.p = q.a + t * (q.b + t * (q.c + t * q.d));
  r.dp = q.b + t * (2.0 * q.c + 3.0 * t * q.d);
  r.ddp = 2.0 * q.c + 6.0 * t * q.d;
  return r;
}

ProfileCurve::Sample ProfileCurve::eval(double s, std::size_t& hint) const { return sample_at(s, hint); }

Vec2 ProfileCurve::tangent(double s) const { return eval(s).dp.normalized(); }

Vec2 ProfileCurve::normal(double s) const {
  const Vec2 t = tangent(s);
  return Vec2(-t.y(), t.x());
}

ProfileCurve::Projection ProfileCurve::project(const Vec2& q, double s0, std::size_t hint) const {
  const double s = std::clamp(s0, 0.0, length());
  Sample S = sample_at(s, hint);
  return project(q, s, hint, S);
}

ProfileCurve::Projection ProfileCurve::project(const Vec2& q, double s0, std::size_t hint,
                                               Sample& S) const {
  const double s = foot_point(q, s0, hint, S);
  return projection_at(q, s, hint, S);
}

double ProfileCurve::foot_point(const Vec2& q, double s0, std::size_t& hint, Sample& S) const {
  const double L = length();
  double s = s0;
  // Newton on g(s) = (p - q)·p' = 0, with a gradient fallback where the Hessian is not positive.
  // Convergence is quadratic: once a step is below 1e-7 m the next one is at round-off level, so
  // that step is taken and the iteration ends.
  for (int it = 0; it < 40; ++it) {
    const double rx = S.p.x() - q.x(), ry = S.p.y() - q.y();
    const double g = rx * S.dp.x() + ry * S.dp.y();
    const double dp2 = S.dp.x() * S.dp.x() + S.dp.y() * S.dp.y();
    double H = dp2 + (rx * S.ddp.x() + ry * S.ddp.y());
    if (H < 0.1 * dp2) H = dp2;
    double step = -g / H;
    // Step limited to 2 |r| + 1e-6 (the square root only where the limit may bind).
    const double r2 = rx * rx + ry * ry;
    if (step * step > 4.0 * r2) {
      const double limit = 2.0 * std::sqrt(r2) + 1e-6;
      step = std::clamp(step, -limit, limit);
    }
    const double s_new = std::clamp(s + step, 0.0, L);
    if (s_new == s) break;
    s = s_new;
    S = sample_at(s, hint);
    if (std::abs(step) < 1e-7) break;
  }
  return s;
}

ProfileCurve::Projection ProfileCurve::projection_at(const Vec2& q, double s, std::size_t hint,
                                                     const Sample& S) const {
  const double L = length();
  Projection out;
  out.s = s;
  out.p = S.p;
  const double inv_speed = 1.0 / std::sqrt(S.dp.x() * S.dp.x() + S.dp.y() * S.dp.y());
  const double tx = S.dp.x() * inv_speed, ty = S.dp.y() * inv_speed;
  out.n = Vec2(-ty, tx);
  const double qx = q.x() - S.p.x(), qy = q.y() - S.p.y();
  out.signed_distance = qx * (-ty) + qy * tx;
  out.curvature = -(S.dp.x() * S.ddp.y() - S.dp.y() * S.ddp.x()) * (inv_speed * inv_speed * inv_speed);
  out.segment = hint;
  const double g = -(qx * S.dp.x() + qy * S.dp.y());
  out.at_end = (s <= 0.0 && g > 0.0) || (s >= L && g < 0.0);
  return out;
}

ProfileCurve::Projection ProfileCurve::project_global(const Vec2& q) const {
  // Coarse scan of every segment, then Newton from the best sample.
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_s = 0.0;
  std::size_t best_seg = 0;
  for (std::size_t i = 0; i < cubic_.size(); ++i) {
    const double h = knots_[i + 1] - knots_[i];
    for (int k = 0; k <= 8; ++k) {
      const double s = knots_[i] + h * k / 8.0;
      std::size_t hint = i;
      const double d2 = (eval(s, hint).p - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best_s = s;
        best_seg = i;
      }
    }
  }
  return project(q, best_s, best_seg);
}

ProfileCurve ProfileCurve::transformed(const Mat2& A, const Vec2& b) const {
  ProfileCurve c;
  const bool flip = A.determinant() < 0.0;
  c.reversed_ = flip != reversed_;
  const std::size_t nseg = cubic_.size();
  c.knots_.resize(knots_.size());
  c.cubic_.resize(nseg);
  for (std::size_t i = 0; i < nseg; ++i) {
    const Cubic& q = cubic_[i];
    Cubic m{A * q.a + b, A * q.b, A * q.c, A * q.d};
    if (!flip) {
      c.cubic_[i] = m;
      continue;
    }
    // Reverse the segment: t' = h - t.
    const double h = knots_[i + 1] - knots_[i];
    Cubic r;
    r.a = m.a + h * (m.b + h * (m.c + h * m.d));
    r.b = -(m.b + 2.0 * h * m.c + 3.0 * h * h * m.d);
    r.c = m.c + 3.0 * h * m.d;
    r.d = -m.d;
    c.cubic_[nseg - 1 - i] = r;
  }
  const double L = length();
  for (std::size_t k = 0; k < knots_.size(); ++k)
    c.knots_[k] = flip ? L - knots_[knots_.size() - 1 - k] : knots_[k];
  c.knots_.front() = 0.0;
  return c;
}

std::vector<Vec2> ProfileCurve::sample(double step) const {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < cubic_.size(); ++i) {
    const double h = knots_[i + 1] - knots_[i];
    const int n = std::max(1, static_cast<int>(std::ceil(h / step)));
    for (int k = 0; k < n; ++k) {
      std::size_t hint = i;
      out.push_back(eval(knots_[i] + h * k / n, hint).p);
    }
  }
  out.push_back(node(knots_.size() - 1));
  return out;
}

}  // namespace quakerail::contact
