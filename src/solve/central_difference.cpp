// Fixed-step explicit central difference in the LS-DYNA style, with its stable-step estimate.
//
//   a_n       = a(t_n, q_n, v_{n-1/2})            (velocity-dependent forces lag half a step)
//   v_{n+1/2} = v_{n-1/2} + (h_{n-1} + h_n)/2 a_n
//   q_{n+1}   = q_n + h_n map(q_n) v_{n+1/2}
// Internal states advance by forward Euler. Events are found by a sign change of the root
// functions between steps and located by linear interpolation; the mode flips at the step end.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "quakerail/solve/integrator.hpp"
#include "quakerail/solve/jacobian.hpp"

namespace quakerail::solve {

using model::Part;

class CentralDifference final : public Integrator {
 public:
  CentralDifference(OdeSystem& sys, const SolverOptions& opt, double t0, const double* y0)
      : sys_(sys), n_(sys.size()), y_(y0, y0 + n_), ydot_(n_), qdot_(n_), g_old_(sys.n_roots()),
        g_new_(sys.n_roots()) {
    stable_ = central_difference_stable_step(sys, t0, y0);
    h_ = opt.cd_step_s > 0 ? opt.cd_step_s : opt.cd_safety * stable_;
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
      const double h = std::min(h_, target - t_);
      // a_n from the state with the lagging half-step velocity.
      if (!sys_.rhs(Part::All, t_, y_.data(), ydot_.data())) {
        r.status = Advance::Status::Failed;
        r.message = "non-finite right-hand side at t = " + std::to_string(t_) + " s (" + sys_.non_finite_description() + ")";
        r.failure_state = sys_.non_finite_state();
        r.t = t_;
        std::copy(y_.begin(), y_.end(), y);
        return r;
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
    s.rhs_explicit = sys_.rhs_count(Part::All);
    s.stable_step_s = stable_;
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

  OdeSystem& sys_;
  int n_;
  std::vector<double> y_, ydot_, qdot_, g_old_, g_new_;
  double t_ = 0, h_ = 0, h_prev_ = 0, stable_ = 0;
  long steps_ = 0, restarts_ = 0;
};

std::unique_ptr<Integrator> make_central_difference(OdeSystem& sys, const SolverOptions& opt,
                                                    double t0, const double* y0) {
  return std::make_unique<CentralDifference>(sys, opt, t0, y0);
}

// Spectral radius of a square matrix with (nearly) real, non-negative dominant eigenvalue.
static double spectral_radius(const Eigen::MatrixXd& A) {
  if (A.rows() == 0) return 0;
  Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows()) + Eigen::VectorXd::LinSpaced(A.rows(), 0, 1);
  double lambda = 0;
  for (int it = 0; it < 500; ++it) {
    const Eigen::VectorXd z = A * x;
    const double nz = z.norm();
    if (nz == 0) return 0;
    lambda = nz / x.norm();
    x = z / nz;
  }
  return lambda;
}

double central_difference_stable_step(OdeSystem& sys, double t, const double* y) {
  const auto& m = sys.model();
  ColouredJacobian jac(m, Part::All);
  const SparsePattern& p = jac.pattern();
  std::vector<double> f0(m.n_state()), values(p.nnz());
  sys.rhs(Part::All, t, y, f0.data());
  jac.evaluate(sys, t, y, f0.data(), values.data());

  // Blocks of J = [[0, G], [Dq, Dv]]: stiffness K = -Dq G and damping C = -Dv.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m.nq, m.nv), Dq = Eigen::MatrixXd::Zero(m.nv, m.nq),
                  Dv = Eigen::MatrixXd::Zero(m.nv, m.nv);
  for (int r = 0; r < p.n; ++r)
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) {
      const long c = p.col[k];
      if (r < m.nq && c >= m.nq && c < m.nq + m.nv) G(r, c - m.nq) = values[k];
      if (r >= m.nq && r < m.nq + m.nv && c < m.nq) Dq(r - m.nq, c) = values[k];
      if (r >= m.nq && r < m.nq + m.nv && c >= m.nq && c < m.nq + m.nv) Dv(r - m.nq, c - m.nq) = values[k];
    }
  const double w2 = spectral_radius(-Dq * G);
  const double c = spectral_radius(-Dv);
  if (w2 <= 0) return c > 0 ? 2.0 / c : 1e-3;
  const double w = std::sqrt(w2);
  const double xi = c / (2.0 * w);
  return 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi);
}

}  // namespace quakerail::solve
