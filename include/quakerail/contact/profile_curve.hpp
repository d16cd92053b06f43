// Smooth planar curves for wheel, rail and track-side profiles.
//
// Every profile in quakerail::contact is a ProfileCurve: a piecewise cubic p(s) = (u(s), v(s)) [m]
// in the profile's own 2-D frame, parametrised by cumulative chord length s [m] (within O(h²κ²) of
// arc length). The curve is C2 when built by interpolate() (cubic spline through measured points)
// and C1 when built by hermite() (samples of an analytic profile with exact tangents).
//
// Orientation convention (used by every caller): the material lies to the RIGHT of the direction of
// increasing s, so the outward normal is the unit tangent rotated by +90°:
//   n = (-t_v, t_u).
// For a rail (u lateral, v up) the points therefore run from the gauge side over the crown to the
// field side; for a wheel (u lateral, f = radius increase) from the flange back to the outer face.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "quakerail/common/math.hpp"

namespace quakerail::contact {

using Mat2 = Eigen::Matrix2d;

/// A smooth open planar curve, piecewise cubic in the chord-length parameter s.
class ProfileCurve {
 public:
  /// Position and its first two derivatives with respect to s at one parameter value.
  struct Sample {
    Vec2 p;    ///< point [m]
    Vec2 dp;   ///< dp/ds [-] (|dp| ≈ 1)
    Vec2 ddp;  ///< d²p/ds² [1/m]
  };

  /// Result of a closest-point projection of a query point q onto the curve.
  struct Projection {
    double s = 0.0;            ///< parameter of the foot point [m]
    Vec2 p = Vec2::Zero();     ///< foot point [m]
    Vec2 n = Vec2::Zero();     ///< outward unit normal at the foot point [-]
    double signed_distance = 0.0;  ///< (q - p)·n [m]: positive outside the material
    double curvature = 0.0;    ///< signed curvature at the foot point [1/m]: positive = convex
    std::size_t segment = 0;   ///< segment of the foot point (a hint for the next call)
    bool at_end = false;       ///< the foot point is clamped to an end of the curve
  };

  ProfileCurve() = default;

  /// C2 cubic spline through `points` (chord-length parameter; end slopes from a parabola through
  /// the first/last three points). Throws std::invalid_argument for fewer than 2 points or
  /// coincident consecutive points.
  static ProfileCurve interpolate(std::span<const Vec2> points);

  /// C1 cubic Hermite curve through samples p[i] with tangents dp[i] (d p / d s) at parameters
  /// s[i] (strictly increasing). Used for analytic profiles.
  static ProfileCurve hermite(std::span<const double> s, std::span<const Vec2> p,
                              std::span<const Vec2> dp);

  bool empty() const { return knots_.size() < 2; }
  std::size_t segment_count() const { return knots_.empty() ? 0 : knots_.size() - 1; }
  double length() const { return knots_.empty() ? 0.0 : knots_.back(); }
  /// Parameter of knot i [m].
  double knot(std::size_t i) const { return knots_[i]; }
  /// Curve point at knot i [m].
  Vec2 node(std::size_t i) const;

  /// Segment index containing s, searched from `hint` (clamped to the curve's range).
  std::size_t locate(double s, std::size_t hint = 0) const;
  /// Point and derivatives at s; `hint` is updated to the segment used.
  Sample eval(double s, std::size_t& hint) const;
  Sample eval(double s) const {
    std::size_t h = 0;
    return eval(s, h);
  }
  Vec2 point(double s) const { return eval(s).p; }
  /// Outward unit normal at s (tangent rotated by +90°).
  Vec2 normal(double s) const;
  /// Unit tangent at s.
  Vec2 tangent(double s) const;

  /// Local closest point of q, by Newton iteration from s0 (segment hint `hint`). Converges to the
  /// nearest local minimum of the distance; allocation-free.
  Projection project(const Vec2& q, double s0, std::size_t hint = 0) const;
  /// The same projection warm-started from S = eval(s0, hint) already at hand (s0 in
  /// [0, length()], hint its segment): saves that evaluation. On return S is the sample at the
  /// foot point (and the result's segment its segment), ready for the next call.
  Projection project(const Vec2& q, double s0, std::size_t hint, Sample& S) const;
  /// The two halves of that projection. foot_point(): the Newton iteration alone, returns the
  /// foot-point parameter; S and hint become the sample and segment there.
  double foot_point(const Vec2& q, double s0, std::size_t& hint, Sample& S) const;
  /// projection_at(): the projection of q with its foot point at s (S = eval(s), hint its segment).
  Projection projection_at(const Vec2& q, double s, std::size_t hint, const Sample& S) const;
  /// Global closest point of q (scans all segments, then refines). For setup and tests.
  Projection project_global(const Vec2& q) const;

  /// The curve mapped by x -> A x + b with A orthogonal. If det A < 0 the parameter direction is
  /// reversed so that the material stays on the right; reversed() reports it.
  ProfileCurve transformed(const Mat2& A, const Vec2& b) const;
  /// True if this curve runs opposite to the original (untransformed) curve it derives from.
  bool reversed() const { return reversed_; }
  /// Parameter on the original curve (before any transformed()) of parameter s on this curve.
  double source_s(double s) const { return reversed_ ? length() - s : s; }

  /// Points sampled at (at most) `step` [m] spacing along s, including both ends.
  std::vector<Vec2> sample(double step) const;

 private:
  // Segment i: p(t) = a + t (b + t (c + t d)), t = s - knots_[i] in [0, knots_[i+1] - knots_[i]].
  struct Cubic {
    Vec2 a, b, c, d;
  };
  // eval() with the segment search inlined (the projection's inner loop).
  inline Sample sample_at(double s, std::size_t& hint) const;
  std::vector<double> knots_;  // parameters of the knots [m]
  std::vector<Cubic> cubic_;   // one cubic per segment
  bool reversed_ = false;
};

/// Rotation by angle a [rad] (counter-clockwise) in the plane.
Mat2 rotation2(double a);

}  // namespace quakerail::contact
