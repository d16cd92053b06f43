// ARKODE drivers: ARKStep ImEx and DIRK (sparse Jacobian + KLU), ERKStep explicit RK.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>

#include "arkode_integrator.hpp"
#include "quakerail/solve/jacobian.hpp"

namespace quakerail::solve {

using model::Part;

// Throws with the name of the failing SUNDIALS call.
static void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string(call) + " failed with flag " + std::to_string(flag));
}
static void check_ptr(const void* p, const char* call) {
  if (p == nullptr) throw std::runtime_error(std::string(call) + " returned NULL");
}

// Full ARKODE names of the ARK pairs offered in case files.
static std::pair<std::string, std::string> ark_pair_names(const std::string& name) {
  static const std::map<std::string, std::string> suffix = {{"ARK324L2SA", "_4_2_3"},
                                                            {"ARK436L2SA", "_6_3_4"},
                                                            {"ARK437L2SA", "_7_3_4"},
                                                            {"ARK548L2SA", "_8_4_5"},
                                                            {"ARK548L2SAb", "_8_4_5"}};
  const auto it = suffix.find(name);
  if (it == suffix.end())
    throw std::invalid_argument("unknown ARK table '" + name +
                                "' (allowed: ARK324L2SA, ARK436L2SA, ARK437L2SA, ARK548L2SA, ARK548L2SAb)");
  return {"ARKODE_" + name + "_DIRK" + it->second, "ARKODE_" + name + "_ERK" + it->second};
}

ArkodeIntegrator::ArkodeIntegrator(OdeSystem& sys, const SolverOptions& opt, double t0,
                                   const double* y0)
    : sys_(sys), opt_(opt), t_(t0) {
  const int n = sys.size();
  check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
  y_ = N_VNew_Serial(n, ctx_);
  weights_ = N_VClone(y_);
  check_ptr(y_, "N_VNew_Serial");
  std::copy(y0, y0 + n, N_VGetArrayPointer(y_));

  // Absolute tolerances per state block: positions/angles, velocities/rates, internal states.
  atol_ = N_VNew_Serial(n, ctx_);
  check_ptr(atol_, "N_VNew_Serial");
  double* a = N_VGetArrayPointer(atol_);
  const auto& m = sys.model();
  for (int i = 0; i < n; ++i)
    a[i] = i < m.nq ? opt.atol_position_m : i < m.nq + m.nv ? opt.atol_velocity_mps : opt.atol_internal;

  erk_ = opt.scheme == Scheme::Erk;
  if (erk_) {
    mem_ = ERKStepCreate(&ArkodeIntegrator::f_all, t0, y_, ctx_);
    check_ptr(mem_, "ERKStepCreate");
    check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
    check(ERKStepSVtolerances(mem_, opt.rtol, atol_), "ERKStepSVtolerances");
    check(ERKStepSetTableName(mem_, ("ARKODE_" + opt.erk_table).c_str()), "ERKStepSetTableName");
    check(ERKStepSetMaxNumSteps(mem_, 1'000'000), "ERKStepSetMaxNumSteps");
    check(ERKStepSetMaxErrTestFails(mem_, opt.max_error_test_failures), "ERKStepSetMaxErrTestFails");
    check(ERKStepSetErrHandlerFn(mem_, &ArkodeIntegrator::error_handler, this), "ERKStepSetErrHandlerFn");
    if (opt.max_step_s > 0) check(ERKStepSetMaxStep(mem_, opt.max_step_s), "ERKStepSetMaxStep");
    if (opt.initial_step_s > 0) check(ERKStepSetInitStep(mem_, opt.initial_step_s), "ERKStepSetInitStep");
    if (sys.n_roots() > 0) check(ERKStepRootInit(mem_, sys.n_roots(), &ArkodeIntegrator::g), "ERKStepRootInit");
    return;
  }

  // ARKStep: ImEx (fe + fi) or fully implicit (fi only).
  const bool imex = opt.scheme == Scheme::Imex;
  implicit_part_ = imex ? Part::Implicit : Part::All;
  mem_ = ARKStepCreate(imex ? &ArkodeIntegrator::f_explicit : nullptr,
                       imex ? &ArkodeIntegrator::f_implicit : &ArkodeIntegrator::f_all, t0, y_, ctx_);
  check_ptr(mem_, "ARKStepCreate");
  check(ARKStepSetUserData(mem_, this), "ARKStepSetUserData");
  check(ARKStepSVtolerances(mem_, opt.rtol, atol_), "ARKStepSVtolerances");
  if (imex) {
    const auto [dirk, erk] = ark_pair_names(opt.imex_table);
    check(ARKStepSetTableName(mem_, dirk.c_str(), erk.c_str()), "ARKStepSetTableName");
  } else {
    const std::string dirk = opt.dirk_table.rfind("ARK", 0) == 0 ? ark_pair_names(opt.dirk_table).first
                                                                 : "ARKODE_" + opt.dirk_table;
    check(ARKStepSetTableName(mem_, dirk.c_str(), "ARKODE_ERK_NONE"), "ARKStepSetTableName");
  }
  check(ARKStepSetMaxNumSteps(mem_, 1'000'000), "ARKStepSetMaxNumSteps");
  check(ARKStepSetMaxErrTestFails(mem_, opt.max_error_test_failures), "ARKStepSetMaxErrTestFails");
  check(ARKStepSetErrHandlerFn(mem_, &ArkodeIntegrator::error_handler, this), "ARKStepSetErrHandlerFn");
  if (opt.max_step_s > 0) check(ARKStepSetMaxStep(mem_, opt.max_step_s), "ARKStepSetMaxStep");
  if (opt.initial_step_s > 0) check(ARKStepSetInitStep(mem_, opt.initial_step_s), "ARKStepSetInitStep");
  if (sys.n_roots() > 0) check(ARKStepRootInit(mem_, sys.n_roots(), &ArkodeIntegrator::g), "ARKStepRootInit");

  // Sparse Newton matrix on the model's fixed pattern, factorised by KLU.
  jacobian_ = std::make_unique<ColouredJacobian>(m, implicit_part_);
  const SparsePattern& p = jacobian_->pattern();
  A_ = SUNSparseMatrix(n, n, p.nnz(), CSR_MAT, ctx_);
  check_ptr(A_, "SUNSparseMatrix");
  write_pattern(A_);
  LS_ = SUNLinSol_KLU(y_, A_, ctx_);
  check_ptr(LS_, "SUNLinSol_KLU");
  // AMD ordering: on the single-car Newton matrix (220 states, 7.6k non-zeros) the factors hold
  // 8.0k non-zeros against 12.8k with KLU's default COLAMD (docs/solvers.md).
  check(SUNLinSol_KLUSetOrdering(LS_, 0), "SUNLinSol_KLUSetOrdering");
  check(ARKStepSetLinearSolver(mem_, LS_, A_), "ARKStepSetLinearSolver");
  // The Newton matrix I - gamma J is formed here from our own copy of J (ARKODE's default would
  // zero, copy and scale-add the saved Jacobian on every setup: ~5 % of a single-car run).
  jac_values_.assign(p.nnz(), 0.0);
  diagonal_.assign(n, -1);
  for (int r = 0; r < n; ++r)
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k)
      if (p.col[k] == r) diagonal_[r] = k;
  check(ARKStepSetLinSysFn(mem_, &ArkodeIntegrator::linsys), "ARKStepSetLinSysFn");
  check(ARKStepSetJacEvalFrequency(mem_, opt.jacobian_max_age_steps), "ARKStepSetJacEvalFrequency");
  // ARKODE scales the Newton correction by 2/(1 + gamma ratio) when the Newton matrix is older
  // than the current step; for our systems this left stage errors ~1e4 x rtol (measured on the
  // base-excited oscillator, tests/solve/test_oscillator.cpp), so the scaling is off.
  check(ARKStepSetLinearSolutionScaling(mem_, SUNFALSE), "ARKStepSetLinearSolutionScaling");
  if (opt.max_nonlinear_iters > 0)
    check(ARKStepSetMaxNonlinIters(mem_, opt.max_nonlinear_iters), "ARKStepSetMaxNonlinIters");
  if (opt.deduce_implicit_rhs) check(ARKStepSetDeduceImplicitRhs(mem_, SUNTRUE), "ARKStepSetDeduceImplicitRhs");
  if (opt.predictor >= 0) check(ARKStepSetPredictorMethod(mem_, opt.predictor), "ARKStepSetPredictorMethod");
}

ArkodeIntegrator::~ArkodeIntegrator() {
  if (erk_) ERKStepFree(&mem_);
  else if (mem_) ARKStepFree(&mem_);
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (atol_) N_VDestroy(atol_);
  if (weights_) N_VDestroy(weights_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

void ArkodeIntegrator::write_pattern(SUNMatrix M) const {
  const SparsePattern& p = jacobian_->pattern();
  std::copy(p.row_ptr.begin(), p.row_ptr.end(), SUNSparseMatrix_IndexPointers(M));
  std::copy(p.col.begin(), p.col.end(), SUNSparseMatrix_IndexValues(M));
}

// ---- callbacks: never let an exception cross ARKODE's C frames --------------------------------

int ArkodeIntegrator::evaluate(Part part, double t, N_Vector y, N_Vector ydot) {
  try {
    const bool ok = sys_.rhs(part, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    if (!ok) {
      failure_ = "non-finite right-hand side at t = " + std::to_string(t) + " s (" + sys_.non_finite_description() + ")";
      return 1;  // recoverable: ARKODE retries with a smaller step
    }
    return 0;
  } catch (...) {
    pending_ = std::current_exception();
    return -1;
  }
}

int ArkodeIntegrator::f_explicit(double t, N_Vector y, N_Vector ydot, void* ud) {
  return static_cast<ArkodeIntegrator*>(ud)->evaluate(Part::Explicit, t, y, ydot);
}
int ArkodeIntegrator::f_implicit(double t, N_Vector y, N_Vector ydot, void* ud) {
  return static_cast<ArkodeIntegrator*>(ud)->evaluate(Part::Implicit, t, y, ydot);
}
int ArkodeIntegrator::f_all(double t, N_Vector y, N_Vector ydot, void* ud) {
  return static_cast<ArkodeIntegrator*>(ud)->evaluate(Part::All, t, y, ydot);
}

int ArkodeIntegrator::g(double t, N_Vector y, double* gout, void* ud) {
  auto* self = static_cast<ArkodeIntegrator*>(ud);
  try {
    if (!self->sys_.roots(t, N_VGetArrayPointer(y), gout)) {
      self->failure_ = "NaN in an event (root) function at t = " + std::to_string(t) + " s";
      return 1;
    }
    return 0;
  } catch (...) {
    self->pending_ = std::current_exception();
    return -1;
  }
}

int ArkodeIntegrator::linsys(double t, N_Vector y, N_Vector, SUNMatrix A, SUNMatrix, int jok,
                             int* jcur, double gamma, void* ud, N_Vector tmp1, N_Vector, N_Vector) {
  auto* self = static_cast<ArkodeIntegrator*>(ud);
  try {
    long step = 0;
    ARKStepGetNumSteps(self->mem_, &step);
    // A retry of the step whose failed attempt evaluated the last Jacobian asks for a new one at an
    // earlier stage time of the same step: re-use it once (claimed current, so that a failure cuts
    // the step rather than asking again).
    const bool retry = !jok && self->have_jac_ && self->opt_.jacobian_reuse_on_retry &&
                       step == self->jacobian_step_ && t < self->jacobian_t_ && !self->jacobian_reused_;
    if (retry) {
      self->jacobian_reused_ = true;
      *jcur = SUNTRUE;
    } else if (!jok || !self->have_jac_) {
      // New Jacobian of the implicit part at (t, y).
      self->jacobian_step_ = step;
      self->jacobian_t_ = t;
      self->jacobian_reused_ = false;
      double* f0 = N_VGetArrayPointer(tmp1);
      self->sys_.rhs(self->implicit_part_, t, N_VGetArrayPointer(y), f0);
      const bool ok = self->refresh_jacobian(step, t, N_VGetArrayPointer(y), f0);
      ++self->jacobian_evals_;
      if (!ok) {
        self->failure_ = "non-finite Jacobian at t = " + std::to_string(t) + " s";
        return 1;
      }
      self->have_jac_ = true;
      *jcur = SUNTRUE;
    } else {
      *jcur = SUNFALSE;
    }
    // A = I - gamma J on the fixed pattern (the same arithmetic as SUNMatScaleAddI).
    self->write_pattern(A);
    double* a = SUNSparseMatrix_Data(A);
    const double* j = self->jac_values_.data();
    const long nnz = static_cast<long>(self->jac_values_.size());
    for (long k = 0; k < nnz; ++k) a[k] = -gamma * j[k];
    for (long d : self->diagonal_) a[d] += 1.0;
    return 0;
  } catch (...) {
    self->pending_ = std::current_exception();
    return -1;
  }
}

bool ArkodeIntegrator::refresh_jacobian(long step, double t, const double* y, const double* f0) {
  ColouredJacobian& J = *jacobian_;
  const int nb = J.n_blocks();
  step = total_.steps + (step >= base_.steps ? step - base_.steps : step);  // across restarts
  const int n = sys_.size();
  const std::vector<int>& block_of = J.state_blocks();
  auto full = [&] {
    block_signature_ = signature_now_;
    block_step_.assign(nb, step);
    y_refreshed_.assign(y, y + n);
    return J.evaluate(sys_, t, y, f0, jac_values_.data());
  };
  if (!opt_.jacobian_partial_refresh || nb < 2) return J.evaluate(sys_, t, y, f0, jac_values_.data());
  // The workspace holds the contacts at y (f0 was just evaluated there).
  J.mode_signatures(sys_.modes(), sys_.workspace(), signature_now_);
  // A second request in the step of a partial refresh: the partial one did not do.
  if (!have_jac_ || step == partial_step_) return full();
  // Blocks whose modes or contact regimes changed, or that are too old.
  refresh_.assign(nb, 0);
  int n_refresh = 0;
  for (int b = 0; b < nb; ++b) {
    refresh_[b] = signature_now_[b] != block_signature_[b] || step - block_step_[b] >= opt_.jacobian_max_age_steps;
    n_refresh += refresh_[b];
  }
  if (n_refresh == 0) {
    // No regime changed: the blocks whose states moved most since their refresh (weighted by the
    // error weights, so in units of the tolerance), those within a factor 4 of the largest.
    ARKStepGetErrWeights(mem_, weights_);
    const double* w = N_VGetArrayPointer(weights_);
    moved_.assign(nb, 0.0);
    for (int i = 0; i < n; ++i)
      moved_[block_of[i]] = std::max(moved_[block_of[i]], std::abs(y[i] - y_refreshed_[i]) * w[i]);
    const double largest = *std::max_element(moved_.begin(), moved_.end());
    for (int b = 0; b < nb; ++b) {
      refresh_[b] = moved_[b] >= 0.25 * largest;
      n_refresh += refresh_[b];
    }
  }
  if (n_refresh == nb) return full();
  for (int b = 0; b < nb; ++b)
    if (refresh_[b]) {
      block_signature_[b] = signature_now_[b];
      block_step_[b] = step;
    }
  for (int i = 0; i < n; ++i)
    if (refresh_[block_of[i]]) y_refreshed_[i] = y[i];
  partial_step_ = step;
  ++partial_jacobian_evals_;
  blocks_refreshed_ += n_refresh;
  return J.evaluate_blocks(sys_, t, y, f0, jac_values_.data(), refresh_);
}

void ArkodeIntegrator::error_handler(int code, const char* module, const char* function, char* msg,
                                     void* ud) {
  auto* self = static_cast<ArkodeIntegrator*>(ud);
  self->last_error_ = std::string(function) + ": " + msg;
}

// ---- stepping ---------------------------------------------------------------------------------

void ArkodeIntegrator::restart(double t, const double* y) {
  accumulate_counters();
  std::copy(y, y + sys_.size(), N_VGetArrayPointer(y_));
  if (erk_) check(ERKStepReset(mem_, t, y_), "ERKStepReset");
  else check(ARKStepReset(mem_, t, y_), "ARKStepReset");
  base_ = read_counters();
  armed_stop_ = -1e300;
  t_ = t;
  ++restarts_;
}

Advance ArkodeIntegrator::advance(double t_out, double t_stop, double* y) {
  Advance r;
  // The stop time is one-shot and cleared by Reset: arm it on every call.
  if (t_stop != armed_stop_) {
    if (erk_) check(ERKStepSetStopTime(mem_, t_stop), "ERKStepSetStopTime");
    else check(ARKStepSetStopTime(mem_, t_stop), "ARKStepSetStopTime");
    armed_stop_ = t_stop;
  }
  double t_ret = t_;
  const int flag = erk_ ? ERKStepEvolve(mem_, t_out, y_, &t_ret, ARK_NORMAL)
                        : ARKStepEvolve(mem_, t_out, y_, &t_ret, ARK_NORMAL);
  if (pending_) {
    auto e = pending_;
    pending_ = nullptr;
    std::rethrow_exception(e);
  }
  std::copy(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + sys_.size(), y);
  r.t = t_ret;
  t_ = t_ret;
  if (flag == ARK_ROOT_RETURN) {
    r.status = Advance::Status::Root;
    r.event_t = t_ret;
    r.root_dirs.assign(sys_.n_roots(), 0);
    if (erk_) check(ERKStepGetRootInfo(mem_, r.root_dirs.data()), "ERKStepGetRootInfo");
    else check(ARKStepGetRootInfo(mem_, r.root_dirs.data()), "ARKStepGetRootInfo");
  } else if (flag < 0) {
    r.status = Advance::Status::Failed;
    char* name = erk_ ? ERKStepGetReturnFlagName(flag) : ARKStepGetReturnFlagName(flag);
    r.message = name ? name : "flag " + std::to_string(flag);
    std::free(name);
    if (!failure_.empty()) r.message += "; " + failure_;
    if (!last_error_.empty()) r.message += "; " + last_error_;
    r.failure_state = failure_state();
  }
  return r;
}

// After a failure: the non-finite state if an evaluation was non-finite, else the state with the
// largest weighted local error estimate of the last attempted step.
int ArkodeIntegrator::failure_state() const {
  if (!failure_.empty() && sys_.non_finite_state() >= 0) return sys_.non_finite_state();
  N_Vector ele = N_VClone(y_), ew = N_VClone(y_);
  int worst = -1;
  const int ok = erk_ ? (ERKStepGetEstLocalErrors(mem_, ele) == ARK_SUCCESS && ERKStepGetErrWeights(mem_, ew) == ARK_SUCCESS)
                      : (ARKStepGetEstLocalErrors(mem_, ele) == ARK_SUCCESS && ARKStepGetErrWeights(mem_, ew) == ARK_SUCCESS);
  if (ok) {
    double largest = 0;
    const double *e = N_VGetArrayPointer(ele), *w = N_VGetArrayPointer(ew);
    for (int i = 0; i < sys_.size(); ++i)
      if (std::isfinite(e[i] * w[i]) && std::abs(e[i] * w[i]) > largest) {
        largest = std::abs(e[i] * w[i]);
        worst = i;
      }
  }
  N_VDestroy(ele);
  N_VDestroy(ew);
  return worst;
}

SolverStats ArkodeIntegrator::read_counters() const {
  SolverStats s;
  if (erk_) {
    ERKStepGetNumSteps(mem_, &s.steps);
    ERKStepGetNumErrTestFails(mem_, &s.failed_steps);
    return s;
  }
  long conv_fails = 0;
  ARKStepGetNumSteps(mem_, &s.steps);
  ARKStepGetNumErrTestFails(mem_, &s.failed_steps);
  ARKStepGetNumStepSolveFails(mem_, &conv_fails);
  s.failed_steps += conv_fails;
  s.convergence_failures = conv_fails;
  s.jacobian_evals = jacobian_evals_;
  ARKStepGetNumLinSolvSetups(mem_, &s.linear_setups);
  ARKStepGetNumNonlinSolvIters(mem_, &s.nonlinear_iters);
  return s;
}

// ARKODE may or may not clear its counters on Reset: adds what the counters `now` gained since
// `base` (or all of `now` if they were cleared) to `total`.
static void add_segment(SolverStats& total, const SolverStats& now, const SolverStats& base) {
  auto add = [](long& t, long n, long b) { t += n >= b ? n - b : n; };
  add(total.steps, now.steps, base.steps);
  add(total.failed_steps, now.failed_steps, base.failed_steps);
  add(total.convergence_failures, now.convergence_failures, base.convergence_failures);
  add(total.jacobian_evals, now.jacobian_evals, base.jacobian_evals);
  add(total.linear_setups, now.linear_setups, base.linear_setups);
  add(total.nonlinear_iters, now.nonlinear_iters, base.nonlinear_iters);
}

void ArkodeIntegrator::accumulate_counters() {
  const SolverStats c = read_counters();
  add_segment(total_, c, base_);
  base_ = c;
}

SolverStats ArkodeIntegrator::stats() const {
  SolverStats s = total_;
  add_segment(s, read_counters(), base_);
  s.rhs_explicit = sys_.rhs_count(Part::Explicit) + (erk_ ? sys_.rhs_count(Part::All) : 0);
  s.rhs_implicit = sys_.rhs_count(Part::Implicit) + (erk_ ? 0 : sys_.rhs_count(Part::All));
  s.restarts = restarts_;
  s.partial_jacobian_evals = partial_jacobian_evals_;
  s.jacobian_blocks_refreshed = blocks_refreshed_;
  return s;
}

}  // namespace quakerail::solve
