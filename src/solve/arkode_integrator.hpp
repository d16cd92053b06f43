// Private: the ARKODE-backed integrators (ImEx, DIRK, ERK) behind solve::Integrator.
#pragma once

#include <arkode/arkode.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "quakerail/solve/integrator.hpp"

namespace quakerail::solve {

class ColouredJacobian;

class ArkodeIntegrator final : public Integrator {
 public:
  ArkodeIntegrator(OdeSystem& sys, const SolverOptions& opt, double t0, const double* y0);
  ~ArkodeIntegrator() override;
  ArkodeIntegrator(const ArkodeIntegrator&) = delete;
  ArkodeIntegrator& operator=(const ArkodeIntegrator&) = delete;

  void restart(double t, const double* y) override;
  Advance advance(double t_out, double t_stop, double* y) override;
  SolverStats stats() const override;

 private:
  static int f_explicit(double t, N_Vector y, N_Vector ydot, void* ud);
  static int f_implicit(double t, N_Vector y, N_Vector ydot, void* ud);
  static int f_all(double t, N_Vector y, N_Vector ydot, void* ud);
  static int g(double t, N_Vector y, double* gout, void* ud);
  static int linsys(double t, N_Vector y, N_Vector fy, SUNMatrix A, SUNMatrix M, int jok, int* jcur,
                    double gamma, void* ud, N_Vector tmp1, N_Vector, N_Vector);
  static void error_handler(int code, const char* module, const char* function, char* msg, void* ud);
  int evaluate(model::Part part, double t, N_Vector y, N_Vector ydot);
  void write_pattern(SUNMatrix M) const;
  bool refresh_jacobian(long step, double t, const double* y, const double* f0);
  SolverStats read_counters() const;
  int failure_state() const;
  void accumulate_counters();

  OdeSystem& sys_;
  SolverOptions opt_;
  double t_ = 0;
  double armed_stop_ = -1e300;  // stop time currently armed in ARKODE
  bool erk_ = false;
  model::Part implicit_part_ = model::Part::Implicit;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector atol_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  std::unique_ptr<ColouredJacobian> jacobian_;
  std::exception_ptr pending_;
  std::string failure_, last_error_;
  SolverStats total_, base_;
  long restarts_ = 0;
  std::vector<double> jac_values_;  // last Jacobian of the implicit part (CSR order)
  std::vector<long> diagonal_;      // CSR position of each diagonal entry
  bool have_jac_ = false;
  long jacobian_evals_ = 0;
  // Partial refresh (opt_.jacobian_partial_refresh): per block the mode signature and the step of
  // its last refresh; a new Jacobian rewrites only the blocks whose signature changed or that are
  // older than opt_.jacobian_max_age_steps (all of them if none qualifies).
  std::vector<std::uint64_t> block_signature_, signature_now_;
  std::vector<long> block_step_;
  std::vector<char> refresh_;
  std::vector<double> y_refreshed_, moved_;  // each block's states at its refresh; weighted motion since
  N_Vector weights_ = nullptr;
  long partial_step_ = -1;                   // step of the last partial refresh
  long partial_jacobian_evals_ = 0, blocks_refreshed_ = 0;
  // Where the last Jacobian was evaluated (ARKODE step count and stage time) and whether a retry
  // of that step already re-used it (opt_.jacobian_reuse_on_retry).
  long jacobian_step_ = -1;
  double jacobian_t_ = 0;
  bool jacobian_reused_ = false;
};

}  // namespace quakerail::solve
