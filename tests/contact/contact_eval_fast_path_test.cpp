// The shortcuts of the per-wheel contact evaluation (docs/contact.md §6) against the plain
// computations they replace: warm-started projection, the split projection, the overlap
// integral's root-free case, and warm caches against a cold workspace.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "quakerail/contact/contact_law.hpp"
#include "quakerail/contact/profile_curve.hpp"
#include "wheelset_fixture.hpp"

namespace quakerail::contact {
namespace {

using testing::WheelsetOnRails;

// The overlap integral with roots always searched (the code before the root-free shortcut for
// convex penetrations).
OverlapIntegral overlap_with_roots(double d0, double g1, double g2, double h) {
  OverlapIntegral out;
  const double a = -0.5 * g2;
  const double qa = d0 + g1 * h + a * h * h, qb = d0 - g1 * h + a * h * h;
  double qmax = std::max(qa, qb);
  if (g2 > 0.0) {
    const double tv = -g1 / g2;
    if (tv > -h && tv < h) qmax = std::max(qmax, d0 - 0.5 * g1 * tv);
  }
  out.max_penetration = qmax;
  if (!(qmax > 0.0)) return out;
  double cuts[4] = {-h, 0.0, 0.0, 0.0};
  int nc = 1;
  if (!(qa > 0.0 && qb > 0.0 && g2 >= 0.0)) {
    if (std::abs(g2) * h < 1e-9 * (std::abs(g1) + 1e-300)) {
      const double t = g1 != 0.0 ? d0 / g1 : 2.0 * h;
      if (t > -h && t < h) cuts[nc++] = t;
    } else {
      const double disc = g1 * g1 - 4.0 * a * d0;
      if (disc > 0.0) {
        const double qq = 0.5 * (g1 + std::copysign(std::sqrt(disc), g1));
        double r1 = qq / a, r2 = qq != 0.0 ? d0 / qq : r1;
        if (r1 > r2) std::swap(r1, r2);
        if (r1 > -h && r1 < h) cuts[nc++] = r1;
        if (r2 > -h && r2 < h && r2 != r1) cuts[nc++] = r2;
      }
    }
  }
  cuts[nc++] = h;
  static constexpr double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                   0.5384693101056831, 0.9061798459386640};
  static constexpr double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                   0.4786286704993665, 0.2369268850561891};
  for (int k = 0; k + 1 < nc; ++k) {
    const double lo = cuts[k], hi = cuts[k + 1];
    const double c = 0.5 * (lo + hi), w = 0.5 * (hi - lo);
    if (!(w > 0.0) || !(d0 + c * (a * c - g1) > 0.0)) continue;
    double I = 0.0, M = 0.0;
    for (int g = 0; g < 5; ++g) {
      const double t = c + w * xg[g];
      const double v = std::max(d0 + t * (a * t - g1), 0.0);
      const double p = wg[g] * v * std::sqrt(v);
      I += p;
      M += p * t;
    }
    out.I += w * I;
    out.M += w * M;
  }
  return out;
}

TEST(ContactFastPath, OverlapIntegralEqualsTheRootSearchingIntegral) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = 1e-3;
  int positive = 0;
  for (int i = 0; i < 200000; ++i) {
    const double d0 = 2e-4 * U(gen), g1 = 0.3 * U(gen) * std::pow(10.0, 2.0 * U(gen) - 1.0);
    const double g2 = 50.0 * U(gen) * std::pow(10.0, 2.0 * U(gen) - 1.0);
    const OverlapIntegral a = strip_overlap(d0, g1, g2, h), b = overlap_with_roots(d0, g1, g2, h);
    ASSERT_EQ(a.max_penetration, b.max_penetration);
    ASSERT_NEAR(a.I, b.I, 1e-13 * std::abs(b.I) + 1e-30) << d0 << " " << g1 << " " << g2;
    ASSERT_NEAR(a.M, b.M, 1e-13 * std::abs(b.M) + 1e-13 * h * std::abs(b.I) + 1e-33);
    positive += b.I > 0.0;
  }
  EXPECT_GT(positive, 50000);
}

TEST(ContactFastPath, WarmStartedAndSplitProjectionsEqualThePlainProjection) {
  WheelsetOnRails f;
  const ProfileCurve& c = f.target_left->profile;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const double s0 = c.length() * U(gen);
    const Vec2 q = c.point(s0) + Vec2(2e-3 * (U(gen) - 0.5), 2e-3 * (U(gen) - 0.5));
    const double s_start = std::clamp(s0 + 1e-3 * (U(gen) - 0.5), 0.0, c.length());
    std::size_t hint = c.locate(s_start);
    const ProfileCurve::Projection plain = c.project(q, s_start, hint);
    ProfileCurve::Sample S = c.eval(s_start, hint);
    ProfileCurve::Sample S2 = S;
    const ProfileCurve::Projection warm = c.project(q, s_start, hint, S);
    std::size_t h2 = hint;
    const double s = c.foot_point(q, s_start, h2, S2);
    const ProfileCurve::Projection split = c.projection_at(q, s, h2, S2);
    for (const auto* p : {&warm, &split}) {
      EXPECT_EQ(p->s, plain.s);
      EXPECT_EQ(p->segment, plain.segment);
      EXPECT_EQ(p->signed_distance, plain.signed_distance);
      EXPECT_EQ(p->n, plain.n);
      EXPECT_EQ(p->curvature, plain.curvature);
      EXPECT_EQ(p->at_end, plain.at_end);
    }
    // The returned sample is the curve at the foot point.
    std::size_t h3 = plain.segment;
    const ProfileCurve::Sample E = c.eval(plain.s, h3);
    EXPECT_EQ(S.p, E.p);
    EXPECT_EQ(S.dp, E.dp);
    EXPECT_EQ(S.ddp, E.ddp);
  }
}

TEST(ContactFastPath, WarmCachesGiveTheColdWorkspaceResult) {
  // A yawed, rolled, swaying wheel: each state evaluated with the workspace carried along the
  // sequence (cached foot points, samples, skipped strips) and with a fresh workspace.
  WheelsetOnRails f;
  const WheelContactModel& model = f.model_left;
  auto warm = make_workspace(model);
  auto rw = make_result(model), rc = make_result(model);
  const std::vector<double> zb(model.bristle_state_count(), 1e-6);
  int flange = 0;
  for (int i = 0; i < 600; ++i) {
    const double y = 9e-3 * std::sin(0.011 * i);
    TargetMotion m = f.motion(Side::Left, y, f.z_touch - 0.1e-3 - 0.05e-3 * std::sin(0.07 * i));
    m.X_TW.R = (Eigen::AngleAxisd(4e-3 * std::cos(0.03 * i), Vec3::UnitZ()) *
                Eigen::AngleAxisd(2e-3 * std::sin(0.05 * i), Vec3::UnitX()))
                   .toRotationMatrix() *
               m.X_TW.R;
    m.V_TW.v = Vec3(0.1, 0.05 * std::cos(0.011 * i), 0.01);
    m.V_TW.w = Vec3(0.0, -0.2, 0.01);
    evaluate_wheel(model, &m, zb.data(), warm, rw);
    auto cold = make_workspace(model);
    evaluate_wheel(model, &m, zb.data(), cold, rc);
    const double F = rc.wrench[0].force.norm();
    ASSERT_LT((rw.wrench[0].force - rc.wrench[0].force).norm(), 1e-9 * F + 1e-9) << i;
    ASSERT_LT((rw.wrench[0].torque - rc.wrench[0].torque).norm(), 1e-9 * F + 1e-9) << i;
    for (std::size_t z = 0; z < rc.zone.size(); ++z) {
      EXPECT_EQ(rw.zone[z].strips_in_contact, rc.zone[z].strips_in_contact) << i;
      EXPECT_NEAR(rw.zone[z].normal_force, rc.zone[z].normal_force, 1e-9 * F + 1e-9) << i;
    }
    flange += rc.zone[1].normal_force > 0.0;
  }
  EXPECT_GT(flange, 20);
  EXPECT_GT(warm.broad_phase_queries, 3);
}

}  // namespace
}  // namespace quakerail::contact
