// A run: static equilibrium (optional), then time integration with outputs and events.
#pragma once

#include <string>
#include <vector>

#include "quakerail/solve/integrator.hpp"

namespace quakerail::solve {

struct RunOptions {
  double t_start_s = 0;
  double t_end_s = 1;
  double output_dt_s = 0.01;
  bool stop_at_derailment = false;  // end the run at the first derailment criterion reached
  // > 0: a checkpoint every this many output intervals' worth of time [s] (a multiple of
  // output_dt_s). At a checkpoint the run starts afresh (new integrator, new workspaces, as after
  // an event), so a run resumed from it continues exactly as the uninterrupted run does.
  double checkpoint_every_s = 0;
};

/// The first time a wheel met a derailment criterion.
struct Derailment {
  double t_s = 0;
  std::string wheel;
  std::string criterion;   // e.g. "lateral_70mm", "wheel_drop_50mm"
};

/// Everything a run needs to continue from a checkpoint (an output time): the state, the modes,
/// the next output's number, and what the run has found and done so far.
struct ResumePoint {
  double t_s = 0;
  long next_output = 1;                  // number k of the next output time t_start + k dt
  std::vector<double> y;
  model::Modes modes;
  std::vector<model::EventRecord> events;
  std::vector<Derailment> derailments;
  SolverStats stats;                     // counters of the run up to here
};

/// Receives the state at every output time and every event; runs between steps, never in the RHS.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void sample(double t, const double* y, const model::Modes& modes) = 0;
  virtual void event(const model::EventRecord& ev) {}
  /// Asked between steps: true ends the run there (RunResult::interrupted), e.g. on Ctrl-C.
  virtual bool stop_requested() { return false; }
  /// At a checkpoint, after the sample at that time (RunOptions::checkpoint_every_s).
  virtual void checkpoint(const ResumePoint& p) {}
};

struct RunResult {
  bool ok = true;
  bool interrupted = false;     // the observer asked to stop (ok stays true: outputs are valid)
  double t_reached_s = 0;
  std::string failure;          // cause, when !ok
  std::string failure_element;  // body or wheel contact most involved (empty if not known)
  std::string failure_state;    // its state, e.g. "car1.rail4.left.rate(roll_rad)"
  SolverStats stats;
  std::vector<model::EventRecord> events;
  std::vector<Derailment> derailments;   // first crossing of each criterion by each wheel, in time order
  bool derailed() const { return !derailments.empty(); }
  bool left_structure = false;  // ended by a body leaving the modelled structure (events say which)
};

/// Integrates from y0 at opts.t_start_s to opts.t_end_s. Numerical failure is not thrown: the
/// result says when and why, and the observer has everything up to that time. With `resume`,
/// continues from that checkpoint instead (y0 is not used, no sample at its time); the result
/// then covers the whole run (events, derailments and counters from before included).
RunResult simulate(const model::Model& model, const SolverOptions& solver, const RunOptions& opts,
                   const std::vector<double>& y0, Observer* observer, const ResumePoint* resume = nullptr);

struct EquilibriumResult {
  bool converged = false;
  int iterations = 0;
  int jacobians = 0;       // Jacobians evaluated and factorised
  double residual_N = 0;   // largest unbalanced generalized force [N or N m]
  std::string message;
};

/// Settles the model under gravity and the elements' preloads at time t (velocities zero):
/// Newton's method with a line search on the generalized forces, repeated until the element
/// modes agree with the settled strokes. y holds the guess on entry and the result on exit.
EquilibriumResult solve_static_equilibrium(const model::Model& model, double t,
                                           std::vector<double>& y);

}  // namespace quakerail::solve
