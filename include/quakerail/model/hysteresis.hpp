// Restoring-force laws of a one-dimensional structural spring (the viaduct's equivalent SDOF):
// linear, bilinear (kinematic hardening) and Clough's peak-oriented degrading law.
//
// Between events every branch is a straight line R(u) = slope (u - u_a) + R_a, so the right-hand
// side stays smooth; the branch and its anchors change only at events (docs/viaduct_response.md):
// the displacement reaching a branch end (`upper_m` rising, `lower_m` falling) or the velocity
// reversing on a loading branch. Backbone (both nonlinear laws): R = k u for |u| <= u_y, then
// +-F_y + alpha k (u -+ u_y), u_y = F_y / k.
#pragma once

namespace quakerail::model {

enum class HystereticKind { Linear, Bilinear, Clough };

struct HystereticLaw {
  HystereticKind kind = HystereticKind::Linear;
  double stiffness_N_per_m = 0;   // initial (elastic) stiffness k [N/m]
  double yield_force_N = 0;       // F_y [N] (nonlinear laws)
  double post_yield_ratio = 0;    // alpha: post-yield stiffness / k, 0 <= alpha < 1 [-]
  double yield_displacement_m() const { return yield_force_N / stiffness_N_per_m; }
};

/// Branches. Elastic: R = k (u - offset_m). YieldPos/YieldNeg: on the backbone beyond yield.
/// ReloadPos/ReloadNeg (Clough): the straight line from (reload_origin_m, 0) to the peak reached
/// so far on that side (peak_pos_m / peak_neg_m on the backbone).
enum class HystereticBranch { Elastic, YieldPos, YieldNeg, ReloadPos, ReloadNeg };

struct HystereticState {
  HystereticBranch branch = HystereticBranch::Elastic;
  double offset_m = 0;          // zero-force point of the elastic line [m]
  double reload_origin_m = 0;   // zero-force point of the reloading line (Clough) [m]
  double return_m = 0;          // Clough: where the elastic line left a loading branch [m]
  HystereticBranch return_branch = HystereticBranch::Elastic;  // that loading branch
  int return_sign = 0;          // Clough: +1 / -1 the side of that branch; 0 never left the virgin line
  double peak_pos_m = 0;        // largest displacement on the backbone, at least +u_y [m]
  double peak_neg_m = 0;        // smallest displacement on the backbone, at most -u_y [m]
};

/// The virgin state: the elastic line through the origin (every law starts there).
HystereticState initial_hysteretic_state(const HystereticLaw& law);

/// Backbone force at u [N].
double backbone_force(const HystereticLaw& law, double u_m);

/// Restoring force R [N] and its slope dR/du [N/m] on the current branch.
struct RestoringForce {
  double force_N = 0;
  double slope_N_per_m = 0;
};
RestoringForce restoring_force(const HystereticLaw& law, const HystereticState& s, double u_m);

/// Where the current branch ends: rising through `upper_m` or falling through `lower_m`
/// (+-infinity: no end that way); `reversal` tells whether a velocity reversal ends it, and
/// `loading_sign` which sign of the velocity loads it (+1 for *Pos branches, -1 for *Neg).
struct BranchEnds {
  double upper_m, lower_m;
  bool reversal = false;
  int loading_sign = 0;
};
BranchEnds branch_ends(const HystereticLaw& law, const HystereticState& s);

/// What ended the branch.
enum class HystereticEvent { Upper, Lower, Reversal };

/// The state after `event` at displacement u (the force is continuous across it).
HystereticState next_hysteretic_state(const HystereticLaw& law, const HystereticState& s, HystereticEvent event,
                                      double u_m);

/// Readable name of a branch ("elastic", "yield+", ...).
const char* branch_name(HystereticBranch b);

}  // namespace quakerail::model
