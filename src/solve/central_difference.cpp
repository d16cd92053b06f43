// Explicit central difference in the LS-DYNA style, with its stable-step estimate.
//
//   a_n       = a(t_n, q_n, v_{n-1/2})            (velocity-dependent forces lag half a step)
//   v_{n+1/2} = v_{n-1/2} + (h_{n-1} + h_n)/2 a_n
//   q_{n+1}   = q_n + h_n map(q_n) v_{n+1/2}
// Internal states advance by forward Euler. Events are found by a sign change of the root
// functions between steps and located by linear interpolation; the mode flips at the step end.
// The stable step depends on the contact state (flange contact under load stiffens the system:
// on the single car at 2 Hz / 125 mm it fell from 0.156 to 0.096 ms), so unless a fixed step is
// given it is estimated again when a contact zone's normal force grows by a quarter (plus 2 kN)
// since the last estimate, and every 2000 steps, and the step follows safety x the estimate.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "quakerail/solve/integrator.hpp"
#include "quakerail/solve/jacobian.hpp"

namespace quakerail::solve {

using model::Part;

namespace {

// Re-estimation of the stable step: a contact zone's normal force above kForceGrowth times its
// value at the last estimate plus kForceFloor_N, or kRecheckSteps steps since then.
constexpr double kForceGrowth = 1.25;
constexpr double kForceFloor_N = 2000.0;
constexpr long kRecheckSteps = 2000;

// Dominant eigenvalue magnitude of a linear map (nearly real, non-negative dominant eigenvalue)
// by power iteration from x (kept between calls as the next start); stops when the estimate has
// changed by less than 1e-7 relative over three iterations.
template <class Apply>
double spectral_radius(Apply&& apply, Eigen::VectorXd& x, Eigen::VectorXd& z) {
  if (x.size() == 0) return 0;
  if (!(x.norm() > 0)) x.setLinSpaced(x.size(), 1.0, 2.0);
  x /= x.norm();
  double lambda = 0;
  int settled = 0;
  for (int it = 0; it < 500 && settled < 3; ++it) {
    apply(x, z);
    const double nz = z.norm();
    if (nz == 0) return 0;
    settled = std::abs(nz - lambda) < 1e-7 * nz ? settled + 1 : 0;
    lambda = nz;
    x = z / nz;
  }
  return lambda;
}

// Stable-step estimate with its Jacobians and vectors allocated once. J = [[0, G], [Dq, Dv]] is
// the sum of the implicit part's coloured Jacobian, with the reduced wheel evaluations, and the
// explicit part's (gravity and gyroscopic terms, and whatever the solver split moved there); both
// perturb only the q and v columns, all that the estimate reads (three cars: 624 wheel
// evaluations, against 2424 for one Jacobian of the whole RHS). G comes from the part holding
// the kinematics; Dq and Dv are the sums of both parts' v rows. Stiffness K = -Dq G, damping
// C = -Dv, applied from the three blocks gathered into their own CSR arrays.
class StableStepEstimator {
 public:
  explicit StableStepEstimator(const model::Model& m)
      : imp_(m, Part::Implicit, true, false), exp_(m, Part::Explicit, false, false), f0i_(m.n_state()),
        f0e_(m.n_state()), vi_(imp_.pattern().nnz()), ve_(exp_.pattern().nnz()),
        xk_(Eigen::VectorXd::Zero(m.nv)), xc_(Eigen::VectorXd::Zero(m.nv)), z_(m.nv), gx_(m.nq) {
    const int nq = m.nq, nv = m.nv;
    const SparsePattern& pi = imp_.pattern();
    const SparsePattern& pe = exp_.pattern();
    // G: q rows, v columns, from the part holding the kinematics.
    const bool kin_imp = m.split.kinematics_implicit;
    const SparsePattern& pk = kin_imp ? pi : pe;
    g_.row_ptr.assign(nq + 1, 0);
    for (int r = 0; r < nq; ++r) {
      for (long k = pk.row_ptr[r]; k < pk.row_ptr[r + 1]; ++k)
        if (pk.col[k] >= nq && pk.col[k] < nq + nv) g_.add(pk.col[k] - nq, kin_imp ? k : -1, kin_imp ? -1 : k);
      g_.row_ptr[r + 1] = g_.nnz();
    }
    // Dq, Dv: v rows of both parts, the union of their (sorted) columns.
    dq_.row_ptr.assign(nv + 1, 0);
    dv_.row_ptr.assign(nv + 1, 0);
    for (int r = 0; r < nv; ++r) {
      long a = pi.row_ptr[nq + r], a1 = pi.row_ptr[nq + r + 1];
      long b = pe.row_ptr[nq + r], b1 = pe.row_ptr[nq + r + 1];
      while (a < a1 || b < b1) {
        const long ca = a < a1 ? pi.col[a] : std::numeric_limits<long>::max();
        const long cb = b < b1 ? pe.col[b] : std::numeric_limits<long>::max();
        const long c = std::min(ca, cb);
        const long ka = ca == c ? a++ : -1, kb = cb == c ? b++ : -1;
        if (c < nq) dq_.add(c, ka, kb);
        else if (c < nq + nv) dv_.add(c - nq, ka, kb);
      }
      dq_.row_ptr[r + 1] = dq_.nnz();
      dv_.row_ptr[r + 1] = dv_.nnz();
    }
  }

  double estimate(OdeSystem& sys, double t, const double* y) {
    sys.rhs(Part::Implicit, t, y, f0i_.data());
    sys.rhs(Part::Explicit, t, y, f0e_.data());
    imp_.evaluate(sys, t, y, f0i_.data(), vi_.data());
    exp_.evaluate(sys, t, y, f0e_.data(), ve_.data());
    g_.gather(vi_, ve_);
    dq_.gather(vi_, ve_);
    dv_.gather(vi_, ve_);
    auto stiffness = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
      g_.times(x.data(), gx_.data(), 1.0);
      dq_.times(gx_.data(), out.data(), -1.0);
    };
    auto damping = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) { dv_.times(x.data(), out.data(), -1.0); };
    const double w2 = spectral_radius(stiffness, xk_, z_);
    const double c = spectral_radius(damping, xc_, z_);
    if (w2 <= 0) return c > 0 ? 2.0 / c : 1e-3;
    const double w = std::sqrt(w2);
    const double xi = c / (2.0 * w);
    return 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi);
  }

 private:
  // One block of J in CSR, each entry the sum of an implicit-part and an explicit-part entry
  // (positions in their value arrays, -1 = not in that part's pattern).
  struct Block {
    std::vector<long> row_ptr, col, from_imp, from_exp;
    std::vector<double> value;
    long nnz() const { return static_cast<long>(col.size()); }
    void add(long c, long ki, long ke) {
      col.push_back(c);
      from_imp.push_back(ki);
      from_exp.push_back(ke);
      value.push_back(0.0);
    }
    void gather(const std::vector<double>& vi, const std::vector<double>& ve) {
      for (long k = 0; k < nnz(); ++k)
        value[k] = (from_imp[k] >= 0 ? vi[from_imp[k]] : 0.0) + (from_exp[k] >= 0 ? ve[from_exp[k]] : 0.0);
    }
    // out = scale * B in
    void times(const double* in, double* out, double scale) const {
      const long rows = static_cast<long>(row_ptr.size()) - 1;
      for (long r = 0; r < rows; ++r) {
        double sum = 0;
        for (long k = row_ptr[r]; k < row_ptr[r + 1]; ++k) sum += value[k] * in[col[k]];
        out[r] = scale * sum;
      }
    }
  };

  ColouredJacobian imp_, exp_;
  std::vector<double> f0i_, f0e_, vi_, ve_;
  Block g_, dq_, dv_;
  Eigen::VectorXd xk_, xc_, z_, gx_;
};

}  // namespace

class CentralDifference final : public Integrator {
 public:
  CentralDifference(OdeSystem& sys, const SolverOptions& opt, double t0, const double* y0)
      : sys_(sys), n_(sys.size()), y_(y0, y0 + n_), ydot_(n_), qdot_(n_), g_old_(sys.n_roots()),
        g_new_(sys.n_roots()), estimator_(sys.model()), safety_(opt.cd_safety),
        follow_stable_step_(opt.cd_step_s <= 0) {
    stable_ = stable_min_ = estimator_.estimate(sys, t0, y0);
    h_ = follow_stable_step_ ? safety_ * stable_ : opt.cd_step_s;
    for (const auto& r : sys.workspace().wc_result) zone_force_ref_.resize(zone_force_ref_.size() + r.zone.size(), -1.0);
    zone_force_ref_.resize(zone_force_ref_.size() + sys.workspace().pc_result.size(), -1.0);
    t_ = t0;
    sys_.roots(t_, y_.data(), g_old_.data());
  }

  void restart(double t, const double* y) override {
    // A central-difference run carries on through mode changes; only an external state change
    // (a different y) restarts the half-step velocity.
    if (t != t_ || !std::equal(y, y + n_, y_.begin())) {
      t_ = t;
      std::copy(y, y + n_, y_.begin());
      h_prev_ = 0;
    }
    sys_.roots(t_, y_.data(), g_old_.data());
    ++restarts_;
  }

  Advance advance(double t_out, double t_stop, double* y) override {
    Advance r;
    const double target = std::min(t_out, t_stop);
    const auto& m = sys_.model();
    while (t_ < target) {
      double h = std::min(h_, target - t_);
      // a_n from the state with the lagging half-step velocity.
      if (!sys_.rhs(Part::All, t_, y_.data(), ydot_.data())) {
        r.status = Advance::Status::Failed;
        r.message = "non-finite right-hand side at t = " + std::to_string(t_) + " s (" + sys_.non_finite_description() + ")";
        r.failure_state = sys_.non_finite_state();
        r.t = t_;
        std::copy(y_.begin(), y_.end(), y);
        return r;
      }
      if (follow_stable_step_ && contact_stiffened()) {
        remember_zone_forces();
        const double stable = estimator_.estimate(sys_, t_, y_.data());  // a_n stays in ydot_
        stable_min_ = std::min(stable_min_, stable);
        h_ = safety_ * stable;
        h = std::min(h_, target - t_);
        ++estimates_;
        last_estimate_step_ = steps_;
      }
      const double hv = h_prev_ == 0 ? 0.5 * h : 0.5 * (h_prev_ + h);
      for (int i = m.nq; i < m.nq + m.nv; ++i) y_[i] += hv * ydot_[i];
      model::kinematic_rates(m, y_.data(), qdot_.data());
      for (int i = 0; i < m.nq; ++i) y_[i] += h * qdot_[i];
      for (int i = m.nq + m.nv; i < n_; ++i) y_[i] += h * ydot_[i];
      h_prev_ = h;
      t_ = (target - (t_ + h) < 1e-12 * h_) ? target : t_ + h;
      ++steps_;

      // Events: sign change of a root function since the previous step.
      if (sys_.n_roots() > 0) {
        sys_.roots(t_, y_.data(), g_new_.data());
        bool any = false;
        r.root_dirs.assign(sys_.n_roots(), 0);
        double t_event = t_;
        for (int k = 0; k < sys_.n_roots(); ++k) {
          if ((g_old_[k] < 0) != (g_new_[k] < 0)) {
            r.root_dirs[k] = g_new_[k] > g_old_[k] ? 1 : -1;
            const double theta = g_old_[k] / (g_old_[k] - g_new_[k]);
            t_event = std::min(t_event, t_ - h + theta * h);
            any = true;
          }
        }
        g_old_ = g_new_;
        if (any) {
          r.status = Advance::Status::Root;
          r.t = t_;
          r.event_t = t_event;
          output(y);
          return r;
        }
      }
    }
    r.t = t_;
    output(y);
    return r;
  }

  SolverStats stats() const override {
    SolverStats s;
    s.steps = steps_;
    // fe: full right-hand sides (one per step) and the explicit part's for the stable-step
    // Jacobians; fi: the implicit part's for them (most with only the perturbed wheels).
    s.rhs_explicit = sys_.rhs_count(Part::All) + sys_.rhs_count(Part::Explicit);
    s.rhs_implicit = sys_.rhs_count(Part::Implicit);
    s.stable_step_s = stable_;
    s.stable_step_min_s = stable_min_;
    s.stable_step_estimates = estimates_;
    s.restarts = restarts_;
    return s;
  }

 private:
  // y at t_n for output: q_n and v_n ~ v_{n-1/2} + h/2 a (a from the last step).
  void output(double* y) const {
    const auto& m = sys_.model();
    std::copy(y_.begin(), y_.end(), y);
    for (int i = m.nq; i < m.nq + m.nv; ++i) y[i] += 0.5 * h_prev_ * ydot_[i];
  }

  // True when a contact zone's normal force (from the RHS just evaluated) grew past its reference
  // or the last estimate is kRecheckSteps old; the first call only records the forces.
  bool contact_stiffened() {
    if (!have_zone_forces_) {
      remember_zone_forces();
      have_zone_forces_ = true;
      return false;
    }
    if (steps_ - last_estimate_step_ >= kRecheckSteps) return true;
    std::size_t i = 0;
    for (const auto& r : sys_.workspace().wc_result)
      for (const auto& z : r.zone)
        if (z.normal_force > kForceGrowth * zone_force_ref_[i++] + kForceFloor_N) return true;
    for (const auto& r : sys_.workspace().pc_result)
      if (r.normal_force > kForceGrowth * zone_force_ref_[i++] + kForceFloor_N) return true;
    return false;
  }
  void remember_zone_forces() {
    std::size_t i = 0;
    for (const auto& r : sys_.workspace().wc_result)
      for (const auto& z : r.zone) zone_force_ref_[i++] = z.normal_force;
    for (const auto& r : sys_.workspace().pc_result) zone_force_ref_[i++] = r.normal_force;
  }

  OdeSystem& sys_;
  int n_;
  std::vector<double> y_, ydot_, qdot_, g_old_, g_new_;
  StableStepEstimator estimator_;
  double safety_ = 0.9;
  bool follow_stable_step_ = true;    // false: the fixed step cd_step_s
  std::vector<double> zone_force_ref_;  // zone normal forces at the last estimate [N]
  bool have_zone_forces_ = false;
  double t_ = 0, h_ = 0, h_prev_ = 0, stable_ = 0, stable_min_ = 0;
  long steps_ = 0, restarts_ = 0, estimates_ = 0, last_estimate_step_ = 0;
};

std::unique_ptr<Integrator> make_central_difference(OdeSystem& sys, const SolverOptions& opt,
                                                    double t0, const double* y0) {
  return std::make_unique<CentralDifference>(sys, opt, t0, y0);
}

double central_difference_stable_step(OdeSystem& sys, double t, const double* y) {
  StableStepEstimator e(sys.model());
  return e.estimate(sys, t, y);
}

}  // namespace quakerail::solve
