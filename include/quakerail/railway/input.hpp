// Railway level, case-file input: schemas and readers for the `vehicle`, `track` and
// `excitation` maps of a case file.
//
// Every key is optional; the defaults are the parameter sets of parameters.hpp (the schema
// defaults are generated from them, so the two cannot drift apart). Units are part of the key
// names and SI, except the excitation amplitude in mm, converted once here. Keys by group:
//   vehicle:    file (a vehicle file), carbody, bogie, wheelset, primary, secondary, stoppers,
//               geometry
//   track:      gauge, rail (geometry, mass, section), rail pieces, fasteners, slab
//   excitation: sine (N-cycle displacement sine), records (ground-motion files)
// docs/vehicle_model.md holds the generated key tables (railway_reference_markdown()).
#pragma once

#include <string>

#include "quakerail/io/schema.hpp"
#include "quakerail/model/model.hpp"
#include "quakerail/railway/parameters.hpp"

namespace quakerail::railway {

/// Schema of a vehicle file (cases/data/vehicles/*.yaml): the maps carbody, bogie, wheelset,
/// primary, secondary, stoppers, geometry at its top level. A constant table, built once.
const io::Schema& vehicle_schema();

/// Schema of a case's `vehicle` map: the same keys plus `file`, the vehicle file whose values are
/// the defaults of the map (merged by io::load_case_document). read_vehicle() reads either.
const io::Schema& vehicle_case_schema();

/// Schema of the `track` map.
const io::Schema& track_schema();

/// Schema of the `excitation` map of one track section: an optional `sine` and a list `records`.
const io::Schema& excitation_schema();

/// Schema of the `viaduct_response` map (responding viaduct under each section).
const io::Schema& viaduct_response_schema();

/// Vehicle parameters from a validated `vehicle` view (absent keys keep the defaults). Throws
/// InputError (file:line, key) for combinations the schema cannot check (e.g. the wheelbase not
/// shorter than the bogie centre distance, a stopper table that is not increasing).
VehicleParameters read_vehicle(const io::View& vehicle);

/// Track parameters from a validated `track` view. rail_origin_y_m defaults to
/// gauge/2 + rail_axis_offset_m of the same map. Throws InputError for inconsistent values.
TrackParameters read_track(const io::View& track);

/// The section motion from a validated `excitation` view: the sine becomes a model::SineMotion
/// (amplitude converted from mm to m), each record is read (file relative to `case_dir`, the
/// folder of the case file), integrated with its baseline correction and becomes a
/// model::TableMotion. Motion::name is the view's path ("excitation"). Throws InputError naming
/// the case file line of the record for unreadable or malformed record files.
model::Motion read_excitation(const io::View& excitation, const std::string& case_dir);

/// The amplitude of a sine (`motions[].sines[]` or `excitation.sine`) in metres: from
/// `amplitude_m` or `amplitude_mm`, whichever is written (both keys are accepted in both places).
/// Throws InputError at the sine if neither or both are given.
double sine_amplitude_m(const io::View& sine);

/// Responding-viaduct parameters from a validated `viaduct_response` view.
ViaductResponseParameters read_viaduct_response(const io::View& viaduct_response);

/// The key reference of the three schemas in Markdown (headings at `heading_level`), as embedded
/// in docs/vehicle_model.md.
std::string railway_reference_markdown(int heading_level = 3);

}  // namespace quakerail::railway
