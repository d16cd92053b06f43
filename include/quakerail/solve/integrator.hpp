// Time integrators behind one interface, all driving the same Model and right-hand side:
//   imex  ARKODE ARKStep, additive Runge-Kutta (implicit part with sparse Jacobian + KLU)
//   dirk  ARKODE ARKStep, everything implicit (diagonally implicit RK)
//   erk   ARKODE ERKStep, adaptive explicit Runge-Kutta
//   cd    fixed-step explicit central difference (LS-DYNA style) with its stable-step estimate
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "quakerail/model/dynamics.hpp"

namespace quakerail::solve {

enum class Scheme { Imex, Dirk, Erk, CentralDifference };
Scheme scheme_from_name(const std::string& name);  // "imex" | "dirk" | "erk" | "cd"
std::string scheme_name(Scheme s);

struct SolverOptions {
  Scheme scheme = Scheme::Imex;
  double rtol = 1e-6;                 // relative tolerance [-]
  double atol_position_m = 1e-7;      // absolute tolerance of positions [m] and angles [rad]
  double atol_velocity_mps = 1e-5;    // absolute tolerance of velocities [m/s], rates [rad/s]
  double atol_internal = 1e-8;        // absolute tolerance of internal (z) states
  double max_step_s = 0;              // 0 = no limit [s]
  double initial_step_s = 0;          // 0 = ARKODE's estimate [s]
  long max_steps = 50'000'000;        // per run
  std::string imex_table = "ARK436L2SA";  // ARK324L2SA | ARK436L2SA | ARK437L2SA | ARK548L2SA
  std::string dirk_table = "ARK436L2SA";  // DIRK half of an ARK pair, or SDIRK_5_3_4
  std::string erk_table = "DORMAND_PRINCE_7_4_5";  // ARKODE ERK table name without ARKODE_
  int jacobian_max_age_steps = 20;    // ARKODE msbj: steps between Jacobian re-evaluations
  // After a Newton failure with a fresh Jacobian ARKODE cuts the step and asks for another one,
  // at nearly the same point (same step start, smaller stage times): keep the one just evaluated,
  // once per step (a second failure gets a new one).
  bool jacobian_reuse_on_retry = true;
  // A new Jacobian rewrites only the columns of the blocks (cars of a train, Body::block) whose
  // discrete modes or contact regimes changed since their last refresh, or that are older than
  // jacobian_max_age_steps, and of the bodies joined to them (docs/solvers.md).
  bool jacobian_partial_refresh = true;
  // Error-test failures allowed in one step before the run fails (ARKODE's default is 7). A train
  // at rest has its coupler buffers at their kink (zero stroke); there 7 step reductions after a
  // mode switch were not always enough (5-mm runs of cases/studies/fig13_three_car.yaml failed).
  int max_error_test_failures = 20;
  // Newton iteration (imex, dirk). Not ARKODE's defaults (3 iterations, trivial predictor): with
  // 6 iterations, the cutoff-order predictor (3) and the Jacobian re-use above, ImEx reaches the
  // same accuracy in 1.2-1.7x less time on the single car and the three-car train
  // (work-precision comparisons in docs/solvers.md).
  int max_nonlinear_iters = 6;        // per stage solve; 0 = ARKODE default (3)
  int predictor = 3;                  // ARKODE predictor method 0-5; -1 = ARKODE default (0, trivial)
  // imex, dirk: take each implicit stage derivative from the Newton solution instead of a new
  // evaluation of the implicit part (ARKStepSetDeduceImplicitRhs; docs/solvers.md).
  bool deduce_implicit_rhs = false;
  double cd_step_s = 0;               // central difference step; 0 = safety * stable step [s]
  double cd_safety = 0.9;             // fraction of the stable step (LS-DYNA TSSFAC) [-]
};

/// Counters reported for every run.
struct SolverStats {
  long steps = 0;
  long failed_steps = 0;        // error-test and nonlinear-solver failures
  long convergence_failures = 0;  // of those, nonlinear-solve failures (imex, dirk): Newton not
                                  // converged, or a recoverable non-finite RHS or Jacobian
  long rhs_explicit = 0;        // fe evaluations (explicit part)
  long rhs_implicit = 0;        // fi evaluations (implicit part), incl. those for Jacobians
  long jacobian_evals = 0;
  long partial_jacobian_evals = 0;     // of those, partial refreshes (jacobian_partial_refresh)
  long jacobian_blocks_refreshed = 0;  // blocks rewritten by the partial refreshes
  long linear_setups = 0;
  long nonlinear_iters = 0;
  long roots = 0;               // events handled
  long restarts = 0;            // integrator resets (events and motion breakpoints)
  double stable_step_s = 0;     // central difference only: estimate at the start [s]
  double stable_step_min_s = 0; // smallest estimate during the run [s]
  long stable_step_estimates = 0;  // re-estimates during the run
  double wall_time_s = 0;
  double simulated_time_s = 0;
  double real_time_factor() const { return wall_time_s > 0 ? simulated_time_s / wall_time_s : 0; }
};

/// The ODE seen by an integrator: the model's RHS with the current modes, event roots, and the
/// implicit-part Jacobian. One per run; not thread-safe (owns its Workspace).
class OdeSystem {
 public:
  explicit OdeSystem(const model::Model& model);
  const model::Model& model() const { return model_; }
  model::Modes& modes() { return modes_; }
  model::Workspace& workspace() { return ws_; }
  int size() const { return model_.n_state(); }
  int n_roots() const { return model_.n_roots; }
  /// dy/dt of a part; returns false if the result is not finite.
  bool rhs(model::Part part, double t, const double* y, double* ydot);
  /// The same with the masked-out elements skipped (model::ElementMask); counted as an
  /// evaluation of `part`. Only the rows it computes are checked (and meaningful).
  bool rhs_masked(const model::ElementMask& mask, model::Part part, double t, const double* y, double* ydot);
  bool roots(double t, const double* y, double* g);
  long rhs_count(model::Part part) const;
  /// Which state's rate was non-finite in the last failed evaluation (empty if none).
  std::string non_finite_description() const;
  int non_finite_state() const { return non_finite_state_; }  // -1 if none

 private:
  const model::Model& model_;
  model::Modes modes_;
  model::Workspace ws_;
  long n_all_ = 0, n_imp_ = 0, n_exp_ = 0;
  int non_finite_state_ = -1;
};

/// Result of one advance() call.
struct Advance {
  enum class Status { Reached, Root, Failed } status = Status::Reached;
  double t = 0;                     // time reached [s]
  double event_t = 0;               // located event time (Status::Root) [s]
  std::vector<int> root_dirs;       // per root: 0, +1 rising, -1 falling (Status::Root)
  std::string message;              // cause of failure
  int failure_state = -1;           // state most involved in a failure: the non-finite one, else
                                    // the largest weighted local error estimate (-1: unknown)
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Restarts from (t, y) after a mode change or a motion breakpoint.
  virtual void restart(double t, const double* y) = 0;
  /// Integrates towards t_out without stepping past t_stop; writes y(t) of the returned time.
  virtual Advance advance(double t_out, double t_stop, double* y) = 0;
  virtual SolverStats stats() const = 0;
};

/// Creates the integrator chosen in the options, initialised at (t0, y0).
std::unique_ptr<Integrator> make_integrator(OdeSystem& sys, const SolverOptions& opt, double t0,
                                            const double* y0);

/// Largest stable step of the explicit central difference at (t, y): 2/w_max (sqrt(1+xi^2) - xi)
/// with w_max^2 and the damping from power iteration on the RHS Jacobian [s].
double central_difference_stable_step(OdeSystem& sys, double t, const double* y);

}  // namespace quakerail::solve
