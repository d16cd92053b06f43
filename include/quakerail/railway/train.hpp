// Railway level, trains: the members between neighbouring carbodies (seed paper §2.2): a coupler
// (bilinear buffer spring on each carbody, stiffer in extension, and a rigid bar hinged to both
// buffer heads) and two inter-car yaw dampers (damper with pressure relief beyond +-40 mm of
// stroke, in parallel with a stopper spring beyond +-300 mm), hinged to both carbodies.
#pragma once

#include <string>

#include "quakerail/railway/car.hpp"

namespace quakerail::railway {

struct IntercarParameters {
  double car_spacing_m = 26.0;                  // assumed: 25 m car + 1 m coupler gap, centre to centre [m]
  double coupler_height_m = 1.0;                // assumed (docs/reference_data.md): bar at ~1.0 m above rail [m]
  double buffer_compression_N_per_m = 2.0e6;    // assumed (docs/reference_data.md); seed: bilinear [N/m]
  double buffer_extension_N_per_m = 6.0e6;      // assumed (docs/reference_data.md); seed: stiffer in extension [N/m]
  double yaw_damper_damping_Ns_per_m = 2.0e5;   // assumed (docs/reference_data.md) [N s/m]
  double yaw_damper_relief_m = 0.040;           // pub: seed paper, no damping beyond +-40 mm [m]
  double yaw_damper_stopper_m = 0.300;          // pub: seed paper, stopper beyond +-300 mm [m]
  double yaw_damper_stopper_N_per_m = 5.0e6;    // assumed (docs/reference_data.md) [N/m]
  double yaw_damper_lateral_m = 1.2;            // assumed (docs/reference_data.md): +-1.2 m from the centreline [m]
  double yaw_damper_height_m = 1.3;             // assumed: hinge height above rail [m]
  double yaw_damper_gap_m = 1.0;                // assumed: hinge-to-hinge length at rest [m]
};

/// Adds the coupler ("<prefix>coupler") and the left/right yaw dampers ("<prefix>yaw_damper.left",
/// each a windowed damper "....damper" and a stopper "....stopper") between the rear of car `front`
/// and the front of car `rear` (front is at larger X). Call before compile().
void add_intercar_members(model::Model& m, const VehicleParameters& vehicle, const CarLayout& front,
                          const CarLayout& rear, const IntercarParameters& p, const std::string& prefix);

}  // namespace quakerail::railway
