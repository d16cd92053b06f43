// The run loop: outputs at fixed times, restarts at events and motion breakpoints, failures kept.
#include "quakerail/solve/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>

namespace quakerail::solve {

// Keeps the first crossing of each criterion by each wheel.
static void record_derailment(RunResult& res, const model::EventRecord& ev) {
  if (ev.criterion.empty()) return;
  for (const Derailment& d : res.derailments)
    if (d.wheel == ev.element && d.criterion == ev.criterion) return;
  res.derailments.push_back({ev.t_s, ev.element, ev.criterion});
}

// World position of a body's CG from the state, "x, y, z" [m].
static std::string position_text(const model::Model& model, const std::string& body, const std::vector<double>& y) {
  const model::Body& b = model.bodies[model.body_index(body)];
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3f, %.3f, %.3f", y[b.q_offset], y[b.q_offset + 1], y[b.q_offset + 2]);
  return buf;
}

// Adds the counters of a finished run segment (before a checkpoint) to `a`.
static void add_stats(SolverStats& a, const SolverStats& b) {
  a.steps += b.steps;
  a.failed_steps += b.failed_steps;
  a.convergence_failures += b.convergence_failures;
  a.rhs_explicit += b.rhs_explicit;
  a.rhs_implicit += b.rhs_implicit;
  a.jacobian_evals += b.jacobian_evals;
  a.partial_jacobian_evals += b.partial_jacobian_evals;
  a.jacobian_blocks_refreshed += b.jacobian_blocks_refreshed;
  a.linear_setups += b.linear_setups;
  a.nonlinear_iters += b.nonlinear_iters;
  a.restarts += b.restarts;
  if (a.stable_step_s == 0) a.stable_step_s = b.stable_step_s;
  if (b.stable_step_min_s > 0 && (a.stable_step_min_s == 0 || b.stable_step_min_s < a.stable_step_min_s))
    a.stable_step_min_s = b.stable_step_min_s;
  a.stable_step_estimates += b.stable_step_estimates;
}

RunResult simulate(const model::Model& model, const SolverOptions& solver, const RunOptions& opts,
                   const std::vector<double>& y0, Observer* observer, const ResumePoint* resume) {
  RunResult res;
  const auto wall0 = std::chrono::steady_clock::now();
  // The system and the coupler-settling workspace are made anew at every checkpoint.
  auto sys_ptr = std::make_unique<OdeSystem>(model);
  auto settle_ptr = std::make_unique<model::Workspace>(model);  // coupler modes after events
  std::vector<double> y = resume ? resume->y : y0;
  double t = resume ? resume->t_s : opts.t_start_s;
  SolverStats done;  // counters of the segments before the last checkpoint
  if (resume) {
    if (static_cast<int>(y.size()) != model.n_state())
      throw std::invalid_argument("simulate: the resume point has " + std::to_string(y.size()) + " states, the model " +
                                  std::to_string(model.n_state()));
    sys_ptr->modes() = resume->modes;
    res.events = resume->events;
    res.derailments = resume->derailments;
    done = resume->stats;
  } else {
    sys_ptr->modes() = model::modes_from_state(model, t, y.data(), sys_ptr->workspace());
  }

  const double eps = 1e-12 * std::max(1.0, std::abs(opts.t_end_s));
  long k_out = resume ? resume->next_output : 1;
  const long every = opts.checkpoint_every_s > 0
                         ? std::max(1L, std::lround(opts.checkpoint_every_s / opts.output_dt_s)) : 0;
  auto next_output = [&] { return std::min(opts.t_start_s + k_out * opts.output_dt_s, opts.t_end_s); };
  auto next_breakpoint = [&] {
    for (double b : model.breakpoints_s)
      if (b > t + eps && b < opts.t_end_s) return b;
    return opts.t_end_s;
  };
  if (observer && !resume) {
    sys_ptr->modes().motion_phase_t_s = 0.5 * (t + next_breakpoint());
    observer->sample(t, y.data(), sys_ptr->modes());
  }

  // The motion phase of the interval ahead: set at the start and at every restart (a resumed
  // run keeps the phase it was saved with).
  auto arm_phase = [&] { sys_ptr->modes().motion_phase_t_s = 0.5 * (t + next_breakpoint()); };
  if (!resume) arm_phase();

  std::unique_ptr<Integrator> integrator;
  try {
    integrator = make_integrator(*sys_ptr, solver, t, y.data());
    while (t < opts.t_end_s - eps) {
      OdeSystem& sys = *sys_ptr;
      model::Workspace& settle_ws = *settle_ptr;
      bool checkpoint_now = false;
      const double t_stop = next_breakpoint();
      const Advance adv = integrator->advance(next_output(), t_stop, y.data());
      t = adv.t;
      if (adv.status == Advance::Status::Failed) {
        res.ok = false;
        res.failure = adv.message;
        if (adv.failure_state >= 0) {
          res.failure_element = model::state_owner(model, adv.failure_state);
          res.failure_state = model::state_name(model, adv.failure_state);
        }
        break;
      }
      // Events: flip the modes of every element whose root fired, then restart there.
      if (adv.status == Advance::Status::Root) {
        for (int r = 0; r < static_cast<int>(adv.root_dirs.size()); ++r) {
          if (adv.root_dirs[r] == 0) continue;
          model::EventRecord ev = model::apply_root(model, sys.modes(), r, adv.root_dirs[r], adv.event_t, y.data());
          if (ev.left_structure) {
            res.left_structure = true;
            ev.what += ", at (" + position_text(model, ev.element, y) + ") m";
          }
          res.events.push_back(ev);
          if (observer) observer->event(ev);
          record_derailment(res, ev);
        }
        for (const model::EventRecord& ev : model::settle_modes_after_events(model, sys.modes(), t, y.data(), settle_ws)) {
          res.events.push_back(ev);
          if (observer) observer->event(ev);
        }
        arm_phase();
        integrator->restart(t, y.data());
        if (res.left_structure || (opts.stop_at_derailment && res.derailed())) {
          if (observer) observer->sample(t, y.data(), sys.modes());
          break;
        }
      }
      if (t >= next_output() - eps) {
        if (observer) observer->sample(t, y.data(), sys.modes());
        checkpoint_now = every > 0 && k_out % every == 0 && t < opts.t_end_s - eps;
        ++k_out;
      }
      // A motion breakpoint (start or end of an excitation): restart the integrator there.
      if (adv.status == Advance::Status::Reached && std::abs(t - t_stop) <= eps && t_stop < opts.t_end_s) {
        arm_phase();
        integrator->restart(t, y.data());
      }
      if (observer && observer->stop_requested()) {
        res.interrupted = true;
        break;
      }
      if (done.steps + integrator->stats().steps > solver.max_steps) {
        res.ok = false;
        res.failure = "too many steps (" + std::to_string(solver.max_steps) + ") at t = " + std::to_string(t) + " s";
        break;
      }
      // A checkpoint: hand the resume point to the observer, then start afresh exactly as a run
      // resumed from it will (new system, workspaces and integrator; modes kept).
      if (checkpoint_now) {
        add_stats(done, integrator->stats());
        const ResumePoint p{t, k_out, y, sys.modes(), res.events, res.derailments, done};
        if (observer) observer->checkpoint(p);
        integrator.reset();
        sys_ptr = std::make_unique<OdeSystem>(model);
        sys_ptr->modes() = p.modes;
        settle_ptr = std::make_unique<model::Workspace>(model);
        integrator = make_integrator(*sys_ptr, solver, t, y.data());
      }
    }
    add_stats(done, integrator->stats());
    res.stats = done;
  } catch (const std::exception& e) {
    res.ok = false;
    res.failure = e.what();
  }
  res.t_reached_s = t;
  res.stats.roots = static_cast<long>(res.events.size());
  res.stats.simulated_time_s = t - opts.t_start_s;
  res.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!res.ok) res.failure += " (failed at t = " + std::to_string(t) + " s; outputs up to then are kept)";
  return res;
}

}  // namespace quakerail::solve
