// Internal: the schema tables of the railway level, built once (sub-schemas are referenced by
// pointer, so they live together in one object that is never copied or moved).
#pragma once

#include "quakerail/railway/input.hpp"

namespace quakerail::railway {

struct RailwaySchemas {
  RailwaySchemas();
  RailwaySchemas(const RailwaySchemas&) = delete;
  RailwaySchemas& operator=(const RailwaySchemas&) = delete;
  io::Schema carbody, bogie, wheelset, primary, secondary, stoppers, geometry, vehicle, vehicle_case;
  io::Schema track, overturning_device;
  io::Schema sine, record, excitation;
  io::Schema viaduct_lateral, viaduct_response;
};

const RailwaySchemas& railway_schemas();

/// Shortest text that reads back as exactly `v` (schema defaults, messages): plain for integers
/// below 1e5 and decimals from 0.001, engineering notation otherwise (1.1e6, 200e3, 30.55e-6).
std::string num(double v);

}  // namespace quakerail::railway
