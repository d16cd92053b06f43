// Static equilibrium under gravity: Newton on the generalized forces with velocities held at zero.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "quakerail/solve/jacobian.hpp"
#include "quakerail/solve/simulation.hpp"

namespace quakerail::solve {

using model::Body;
using model::Model;

// Scale of each velocity row: the mass for a translational row [kg], the mean moment of inertia
// for a rotational one [kg m^2].
static Eigen::VectorXd row_scales(const Model& m) {
  Eigen::VectorXd s = Eigen::VectorXd::Ones(m.nv);
  for (const Body& b : m.bodies) {
    if (b.q_offset < 0) continue;
    const double inertia = b.inertia_B.trace() / 3.0;
    for (int k = 0; k < b.ndof; ++k) s[b.v_offset - m.nq + k] = k < 3 ? b.mass_kg : inertia;
  }
  return s;
}

// Unbalanced generalized forces at positions q (velocities zero): mass times acceleration per
// translational row [N], mean inertia times angular acceleration per rotational row [N m].
static Eigen::VectorXd residual(OdeSystem& sys, const Eigen::VectorXd& scale, double t, std::vector<double>& y,
                                std::vector<double>& ydot) {
  const Model& m = sys.model();
  sys.rhs(model::Part::All, t, y.data(), ydot.data());
  return scale.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(ydot.data() + m.nq, m.nv));
}

EquilibriumResult solve_static_equilibrium(const Model& m, double t, std::vector<double>& y) {
  EquilibriumResult res;
  OdeSystem sys(m);
  std::vector<double> ydot(m.n_state());
  const Eigen::VectorXd scale = row_scales(m);
  // dr/dq from the sparse coloured finite-difference Jacobian of the whole right-hand side (its q
  // and v columns; the q columns of the velocity rows are read).
  ColouredJacobian jacobian(m, model::Part::All, /*reduce_wheels=*/true, /*internal_columns=*/false);
  const SparsePattern& pattern = jacobian.pattern();
  std::vector<double> values(pattern.nnz(), 0.0);
  Eigen::MatrixXd J(m.nv, m.nq);
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition;
  for (int i = m.nq; i < m.n_state(); ++i) y[i] = 0.0;

  // Force scale for the convergence test: the total weight (or 1 N).
  double weight = 0;
  for (const Body& b : m.bodies)
    if (b.q_offset >= 0) weight += b.mass_kg * m.gravity_W.norm();
  const double tol = 1e-11 * std::max(weight, 1.0);

  for (int pass = 0; pass < 20; ++pass) {
    sys.modes() = model::modes_from_state(m, t, y.data(), sys.workspace());
    sys.modes().motion_phase_t_s = -1e300;  // settled before any excitation starts
    Eigen::VectorXd r = residual(sys, scale, t, y, ydot);
    bool refresh = true;
    for (int it = 0; it < 50 && r.lpNorm<Eigen::Infinity>() > tol; ++it) {
      if (refresh) {
        jacobian.evaluate(sys, t, y.data(), ydot.data(), values.data());
        J.setZero();
        for (int row = m.nq; row < m.nq + m.nv; ++row)
          for (long k = pattern.row_ptr[row]; k < pattern.row_ptr[row + 1]; ++k)
            if (pattern.col[k] < m.nq) J(row - m.nq, pattern.col[k]) = scale[row - m.nq] * values[k];
        decomposition.compute(J);
        ++res.jacobians;
      }
      // Minimum-norm Newton step (free directions such as an unconstrained yaw stay put).
      const Eigen::VectorXd dq = -decomposition.solve(r);
      double step = 1.0;
      const std::vector<double> y_old = y;
      const double r_old = r.norm();
      for (int ls = 0; ls < 30; ++ls) {
        for (int j = 0; j < m.nq; ++j) y[j] = y_old[j] + step * dq[j];
        r = residual(sys, scale, t, y, ydot);
        if (r.norm() < r_old) break;
        step *= 0.5;
      }
      // The factorised matrix is kept while full steps at least halve the residual (chord steps).
      refresh = !(step == 1.0 && r.norm() < 0.5 * r_old);
      ++res.iterations;
    }
    res.residual_N = r.lpNorm<Eigen::Infinity>();
    // The settled strokes must lie on the segments that were assumed.
    const model::Modes settled = model::modes_from_state(m, t, y.data(), sys.workspace());
    if (settled.ml_segment == sys.modes().ml_segment && settled.wd_active == sys.modes().wd_active) {
      res.converged = res.residual_N <= tol * 10;
      break;
    }
  }
  if (!res.converged)
    res.message = "static equilibrium did not converge: residual " + std::to_string(res.residual_N) +
                  " N after " + std::to_string(res.iterations) + " Newton iterations";
  return res;
}

}  // namespace quakerail::solve
