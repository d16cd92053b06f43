// The ODE an integrator sees: the model's RHS with current modes, counted and checked for NaN.
#include <cmath>
#include <stdexcept>

#include "arkode_integrator.hpp"
#include "quakerail/solve/integrator.hpp"

namespace quakerail::solve {

Scheme scheme_from_name(const std::string& name) {
  if (name == "imex") return Scheme::Imex;
  if (name == "dirk") return Scheme::Dirk;
  if (name == "erk") return Scheme::Erk;
  if (name == "cd") return Scheme::CentralDifference;
  throw std::invalid_argument("unknown scheme '" + name + "' (allowed: imex, dirk, erk, cd)");
}

std::string scheme_name(Scheme s) {
  switch (s) {
    case Scheme::Imex: return "imex";
    case Scheme::Dirk: return "dirk";
    case Scheme::Erk: return "erk";
    case Scheme::CentralDifference: return "cd";
  }
  return "?";
}

OdeSystem::OdeSystem(const model::Model& model) : model_(model), ws_(model) {
  const std::vector<double> y = model::reference_state(model);
  modes_ = model::modes_from_state(model, 0.0, y.data(), ws_);
}

bool OdeSystem::rhs(model::Part part, double t, const double* y, double* ydot) {
  (part == model::Part::All ? n_all_ : part == model::Part::Implicit ? n_imp_ : n_exp_)++;
  model::rhs(model_, modes_, part, t, y, ydot, ws_);
  for (int i = 0; i < size(); ++i)
    if (!std::isfinite(ydot[i])) {
      non_finite_state_ = i;
      return false;
    }
  return true;
}

bool OdeSystem::rhs_masked(const model::ElementMask& mask, model::Part part, double t, const double* y,
                           double* ydot) {
  (part == model::Part::All ? n_all_ : part == model::Part::Implicit ? n_imp_ : n_exp_)++;
  model::rhs(model_, modes_, part, t, y, ydot, ws_, &mask);
  // Only the rows the masked evaluation wrote: its bodies' and its elements' internal states.
  auto finite = [&](int first, int count) {
    for (int i = first; i < first + count; ++i)
      if (!std::isfinite(ydot[i])) {
        non_finite_state_ = i;
        return false;
      }
    return true;
  };
  for (int b : mask.bodies) {
    const model::Body& body = model_.bodies[b];
    if (body.q_offset >= 0 && !(finite(body.q_offset, body.ndof) && finite(body.v_offset, body.ndof))) return false;
  }
  for (int k : mask.wheel_contacts) {
    const model::WheelContact& c = model_.wheel_contacts[k];
    if (!finite(c.z_offset, static_cast<int>(c.contact->bristle_state_count()))) return false;
  }
  for (int k : mask.part_contacts)
    if (!finite(model_.part_contacts[k].z_offset, 2)) return false;
  for (int k : mask.spring_dampers)
    if (model_.spring_dampers[k].z_offset >= 0 && !finite(model_.spring_dampers[k].z_offset, 2)) return false;
  return true;
}

bool OdeSystem::roots(double t, const double* y, double* g) {
  return model::root_functions(model_, modes_, t, y, g, ws_);
}

std::string OdeSystem::non_finite_description() const {
  return non_finite_state_ < 0 ? std::string() : "first non-finite rate: " + model::state_name(model_, non_finite_state_);
}

long OdeSystem::rhs_count(model::Part part) const {
  return part == model::Part::All ? n_all_ : part == model::Part::Implicit ? n_imp_ : n_exp_;
}

std::unique_ptr<Integrator> make_central_difference(OdeSystem& sys, const SolverOptions& opt,
                                                    double t0, const double* y0);

std::unique_ptr<Integrator> make_integrator(OdeSystem& sys, const SolverOptions& opt, double t0,
                                            const double* y0) {
  if (opt.scheme == Scheme::CentralDifference) return make_central_difference(sys, opt, t0, y0);
  return std::make_unique<ArkodeIntegrator>(sys, opt, t0, y0);
}

}  // namespace quakerail::solve
