// The responding viaduct: a car section as a Deck body on a lateral equivalent SDOF.
#include "quakerail/railway/viaduct_response.hpp"

#include <cmath>
#include <stdexcept>

namespace quakerail::railway {

double ViaductResponseParameters::stiffness_N_per_m() const {
  const double omega = 2 * kPi / period_s;
  return mass_kg * omega * omega;
}

double ViaductResponseParameters::damping_Ns_per_m() const {
  return 2 * damping_ratio * std::sqrt(stiffness_N_per_m() * mass_kg);
}

double ViaductResponseParameters::yield_force_N(double g_mps2) const { return yield_seismic_coefficient * mass_kg * g_mps2; }

model::HystereticLaw viaduct_law(const ViaductResponseParameters& p, double g_mps2) {
  model::HystereticLaw law;
  law.kind = p.law == ViaductResponseParameters::Law::Linear     ? model::HystereticKind::Linear
             : p.law == ViaductResponseParameters::Law::Bilinear ? model::HystereticKind::Bilinear
                                                                 : model::HystereticKind::Clough;
  law.stiffness_N_per_m = p.stiffness_N_per_m();
  law.yield_force_N = p.yield_force_N(g_mps2);
  law.post_yield_ratio = p.post_yield_stiffness_ratio;
  return law;
}

void make_section_respond(model::Model& m, int section, const ViaductResponseParameters& p) {
  if (section < 0 || section >= static_cast<int>(m.bodies.size()) || m.bodies[section].kind != model::BodyKind::Prescribed)
    throw std::invalid_argument("make_section_respond: body " + std::to_string(section) + " is not a prescribed section");
  if (!(p.period_s > 0 && p.mass_kg > 0 && p.damping_ratio >= 0 && p.yield_seismic_coefficient > 0 &&
        p.post_yield_stiffness_ratio >= 0 && p.post_yield_stiffness_ratio < 1))
    throw std::invalid_argument("make_section_respond: T > 0, m > 0, zeta >= 0, k_h > 0 and 0 <= alpha < 1 required");
  model::Body& b = m.bodies[section];
  b.kind = model::BodyKind::Deck;
  b.mass_kg = p.mass_kg;
  b.inertia_B = Mat3::Identity() * p.mass_kg;  // unused (the deck does not rotate); keeps compile's inverse finite
  model::DeckSdof d;
  d.name = b.name + ".lateral";
  d.body = section;
  d.law = viaduct_law(p, -m.gravity_W.z());
  d.damping_Ns_per_m = p.damping_Ns_per_m();
  d.interaction = p.interaction;
  m.deck_sdofs.push_back(d);
}

}  // namespace quakerail::railway
