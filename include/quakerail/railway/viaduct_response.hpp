// Railway level, responding viaduct: turns a car's track section into a deck on an equivalent
// single-degree-of-freedom structure driven by the ground motion (docs/viaduct_response.md).
#pragma once

#include <string>

#include "quakerail/model/model.hpp"
#include "quakerail/railway/parameters.hpp"

namespace quakerail::railway {

/// The restoring-force law of the parameters (k, F_y with gravity g [m/s^2], alpha).
model::HystereticLaw viaduct_law(const ViaductResponseParameters& p, double g_mps2);

/// Makes the prescribed section body `section` (its motion becomes the ground motion) a Deck of
/// mass p.mass_kg with a lateral DeckSdof named "<section name>.lateral". Call before compile().
/// Throws std::invalid_argument if the body is not prescribed or a parameter is not physical.
void make_section_respond(model::Model& m, int section, const ViaductResponseParameters& p);

}  // namespace quakerail::railway
