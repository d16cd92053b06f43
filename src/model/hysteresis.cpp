// Linear, bilinear and Clough peak-oriented restoring-force laws as branches and events.
#include "quakerail/model/hysteresis.hpp"

#include <cmath>
#include <limits>

namespace quakerail::model {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using B = HystereticBranch;

// Reloading line of a Clough branch through (u0, 0) and the peak (u_p, F_p); the elastic slope if
// the line would be steeper (or degenerate).
RestoringForce reload_line(const HystereticLaw& law, double u0, double u_peak, double u) {
  const double f_peak = backbone_force(law, u_peak);
  const double du = u_peak - u0;
  double slope = du != 0 ? f_peak / du : law.stiffness_N_per_m;
  if (!(slope > 0) || slope > law.stiffness_N_per_m) slope = law.stiffness_N_per_m;
  return {slope * (u - u0), slope};
}

}  // namespace

const char* branch_name(HystereticBranch b) {
  switch (b) {
    case B::Elastic: return "elastic";
    case B::YieldPos: return "yield+";
    case B::YieldNeg: return "yield-";
    case B::ReloadPos: return "reload+";
    case B::ReloadNeg: return "reload-";
  }
  return "?";
}

HystereticState initial_hysteretic_state(const HystereticLaw& law) {
  HystereticState s;
  if (law.kind == HystereticKind::Linear) return s;
  const double uy = law.yield_displacement_m();
  s.peak_pos_m = uy;
  s.peak_neg_m = -uy;
  return s;
}

double backbone_force(const HystereticLaw& law, double u) {
  const double k = law.stiffness_N_per_m;
  if (law.kind == HystereticKind::Linear) return k * u;
  const double uy = law.yield_displacement_m();
  if (std::abs(u) <= uy) return k * u;
  const double sign = u > 0 ? 1.0 : -1.0;
  return sign * law.yield_force_N + law.post_yield_ratio * k * (u - sign * uy);
}

RestoringForce restoring_force(const HystereticLaw& law, const HystereticState& s, double u) {
  const double k = law.stiffness_N_per_m;
  const double a = law.post_yield_ratio;
  switch (s.branch) {
    case B::Elastic: return {k * (u - s.offset_m), k};
    case B::YieldPos: return {a * k * u + (1 - a) * law.yield_force_N, a * k};
    case B::YieldNeg: return {a * k * u - (1 - a) * law.yield_force_N, a * k};
    case B::ReloadPos: return reload_line(law, s.reload_origin_m, s.peak_pos_m, u);
    case B::ReloadNeg: return reload_line(law, s.reload_origin_m, s.peak_neg_m, u);
  }
  return {};
}

BranchEnds branch_ends(const HystereticLaw& law, const HystereticState& s) {
  if (law.kind == HystereticKind::Linear) return {kInf, -kInf, false, 0};
  const double uy = law.yield_displacement_m();
  const double a = law.post_yield_ratio;
  switch (s.branch) {
    case B::Elastic:
      // Bilinear and the virgin Clough line: k (u - u_p) meets the yield lines a k u +- (1 - a) F_y.
      if (law.kind == HystereticKind::Bilinear || s.return_sign == 0)
        return {s.offset_m / (1 - a) + uy, s.offset_m / (1 - a) - uy, false, 0};
      // Clough: back to the loading branch it left, or through zero force to reload the other way.
      if (s.return_sign > 0) return {s.return_m, s.offset_m, false, 0};
      return {s.offset_m, s.return_m, false, 0};
    case B::YieldPos: return {kInf, -kInf, true, +1};
    case B::YieldNeg: return {kInf, -kInf, true, -1};
    case B::ReloadPos: return {s.peak_pos_m, s.reload_origin_m, true, +1};
    case B::ReloadNeg: return {s.reload_origin_m, s.peak_neg_m, true, -1};
  }
  return {kInf, -kInf, false, 0};
}

HystereticState next_hysteretic_state(const HystereticLaw& law, const HystereticState& s, HystereticEvent event,
                                      double u) {
  HystereticState n = s;
  const double k = law.stiffness_N_per_m;
  const double force = restoring_force(law, s, u).force_N;
  if (event == HystereticEvent::Reversal) {
    // Unloading elastically from the point reached; on the backbone that point is the new peak.
    if (s.branch == B::YieldPos) n.peak_pos_m = std::max(s.peak_pos_m, u);
    if (s.branch == B::YieldNeg) n.peak_neg_m = std::min(s.peak_neg_m, u);
    n.branch = B::Elastic;
    n.offset_m = u - force / k;
    n.return_m = u;
    n.return_branch = s.branch;
    n.return_sign = s.branch == B::YieldPos || s.branch == B::ReloadPos ? 1 : -1;
    return n;
  }
  const bool up = event == HystereticEvent::Upper;
  switch (s.branch) {
    case B::Elastic:
      if (law.kind == HystereticKind::Bilinear || s.return_sign == 0) {
        n.branch = up ? B::YieldPos : B::YieldNeg;
      } else if ((s.return_sign > 0) == up) {
        n.branch = s.return_branch;  // the loading branch it left (its line passes through here)
      } else {
        n.branch = up ? B::ReloadPos : B::ReloadNeg;  // through zero force: aim at the other peak
        n.reload_origin_m = s.offset_m;
      }
      break;
    case B::ReloadPos: n.branch = up ? B::YieldPos : B::ReloadNeg; break;
    case B::ReloadNeg: n.branch = up ? B::ReloadPos : B::YieldNeg; break;
    case B::YieldPos:
    case B::YieldNeg: break;
  }
  return n;
}

}  // namespace quakerail::model
