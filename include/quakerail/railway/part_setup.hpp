// Railway level, part contact: the viaduct cross-section under each car (track slab, CA mortar,
// roadbed, deck, parapets, the adjacent track), the whole cross-section of every rail piece, and
// the vehicle parts that can touch them after derailment (the full wheels, axle boxes, gear cases,
// bogie frames, carbody), as part pairs of the generic model (quakerail/contact/part_contact.hpp).
//
// Frames: every structure part is fixed in the car's section body (origin on the slab top at the
// track centreline, X along the track); each rail's cross-section in its rail body, in the rail
// target frame of contact_setup.hpp (track axes, origin at the rail top); each wheel in its wheel
// frame W, the other vehicle parts in their body's frame. Numbers and labels: docs/reference_data.md
// ("Viaduct cross-section") and docs/contact.md ("Part contact").
#pragma once

#include <string>
#include <vector>

#include "quakerail/contact/part_contact.hpp"
#include "quakerail/railway/car.hpp"
#include "quakerail/railway/contact_setup.hpp"

namespace quakerail::railway {

/// The double-track Shinkansen viaduct with slab track under one track (this track is the +Y one:
/// its parapet on +Y, the adjacent track on -Y). Heights from the slab top, lateral positions
/// from this track's centreline [m].
struct ViaductParameters {
  bool enabled = true;                  // false: no part contact (wheel strips only)
  double slab_width_m = 2.34;           // pub (recalled): Shinkansen slab track type A, 2340 mm
  double slab_thickness_m = 0.16;       // pub (recalled): 160 mm
  double mortar_thickness_m = 0.05;     // pub (typical): CA mortar about 50 mm
  double roadbed_width_m = 2.54;        // assumed: slightly wider than the slab (+0.1 m a side)
  double roadbed_thickness_m = 0.30;    // assumed: about 300 mm
  double deck_thickness_m = 0.30;       // assumed: the deck slab under the roadbed
  double parapet_inner_y_m = 3.0;       // assumed: inner face about 3 m from the track centre
  double parapet_height_m = 2.0;        // assumed: about 2 m above rail top
  double parapet_thickness_m = 0.2;     // assumed
  double adjacent_track_y_m = -4.3;     // pub: track centre distance 4.3 m (later lines)
  double far_parapet_inner_y_m = -7.3;  // assumed: 3 m beyond the adjacent track's centre
  // Rail below the head (the head is the contact profile's): JIS 60.
  double rail_web_thickness_m = 0.0165;  // pub: JIS 60 / UIC60 web 16.5 mm
  double rail_head_depth_m = 0.049;      // assumed: head underside 49 mm below the top (JIS 60)
  double rail_foot_edge_m = 0.012;       // assumed: foot edge thickness
  double rail_foot_root_m = 0.030;       // assumed: foot top meets the web 30 mm above the bottom
  // Material pairs.
  double steel_steel_modulus_N_per_m3 = 1e11;     // assumed: stiff enough for < 2 mm at 30 kN
  double steel_concrete_modulus_N_per_m3 = 5e9;   // assumed: a 40 t body on 1 m^2 sinks 0.08 mm
  double damping_time_s = 1e-3;                   // assumed: Kelvin-Voigt damping time
  double steel_steel_mu = 0.3;                    // pub: seed paper, mu = 0.3
  double steel_concrete_mu = 0.5;                 // assumed: 0.4-0.6 (docs/reference_data.md)
  double sample_spacing_m = 0.05;                 // boxes: sample grid [m]
  double carbody_sample_spacing_m = 0.4;          // carbody: sample grid [m]
};

/// Vehicle-side part dimensions (all assumed, docs/contact.md), in the frame of their body.
struct VehiclePartDimensions {
  double wheel_rim_depth_m = 0.15;               // faces sampled from the tread down this far
  Vec3 axle_box_half_m{0.20, 0.12, 0.15};        // about the journal (axle line, y = +-primary span)
  Vec3 gear_case_half_m{0.30, 0.15, 0.22};       // one per wheelset, centred on y = gear_case_y_m
  double gear_case_y_m = -0.35;
  double gear_case_clearance_m = 0.12;           // bottom above rail top
  Vec3 bogie_frame_half_m{1.60, 1.10, 0.12};     // about the bogie CG
  double carbody_width_m = 3.38;                 // pub: Shinkansen carbody width
  double carbody_floor_height_m = 1.0;           // assumed: underframe bottom above rail top
  double carbody_roof_height_m = 3.65;           // pub: Shinkansen car height
};

/// Parts given in the case file (docs/contact.md, "Parts in the case file").
/// Track part: a prism in the section frame (X along the track from the car centre), added to the
/// structure of every car; every vehicle part faces it. Vehicle part: fixed to a body kind, the
/// same on every such body of every car, in that body's frame (origin at its centre of mass); it
/// faces the structure and the rails under its body.
enum class PartBody { Carbody, Bogie, Wheelset };
struct UserVehiclePart {
  PartBody body = PartBody::Carbody;
  std::shared_ptr<const contact::VehiclePart> part;  ///< points in the body frame
  model::VisualMesh visual;                          ///< its shape, in the body frame
};
/// Contact law of a material pair (a, b in either order).
struct MaterialPairLaw {
  std::string a, b;
  contact::PartLaw law;
};
struct UserParts {
  std::vector<std::shared_ptr<const contact::TrackPart>> track;
  std::vector<UserVehiclePart> vehicle;
  std::vector<MaterialPairLaw> materials;  ///< beyond steel/steel and steel/concrete (viaduct keys)
};

/// The structure and rail parts of a car and the vehicle parts, compiled once per case.
struct PartSetup {
  ViaductParameters viaduct;
  VehiclePartDimensions dims;
  std::vector<std::shared_ptr<const contact::TrackPart>> structure;  // in the section frame
  std::shared_ptr<const contact::TrackPart> rail[2];                 // per side, rail target frame
  std::shared_ptr<const contact::VehiclePart> wheel[2];              // per side, wheel frame
  std::shared_ptr<const contact::VehiclePart> axle_box[2], gear_case, bogie_frame, carbody;
  /// A rail piece as a box (foot width x rail height, rail body frame): on fasteners that can
  /// break it rests on the slab once it has tipped or dropped off its pads.
  std::shared_ptr<const contact::VehiclePart> rail_piece;
  contact::PartLaw steel_steel, steel_concrete;
  UserParts user;  ///< the case file's parts (its track parts are also in `structure`)
  /// The law of a material pair, or nullptr if the table has none.
  const contact::PartLaw* law(const std::string& a, const std::string& b) const;
};

/// The materials of the parts each side can bring to a pair: {vehicle side, track side}.
struct PartMaterials {
  std::vector<std::string> vehicle, track;
};
PartMaterials part_materials(const PartSetup& parts);

/// Half length along X of every car's structure prisms (and the default of a case-file track part):
/// half the car length + 2 m [m].
inline double structure_half_length_m(const VehicleParameters& vehicle) { return 0.5 * vehicle.geometry.car_length_m + 2.0; }

/// Builds the parts for this track and vehicle (throws std::invalid_argument for a cross-section
/// the numbers make invalid, naming the part).
std::shared_ptr<const PartSetup> build_part_setup(const ViaductParameters& viaduct, const VehiclePartDimensions& dims,
                                                  const ContactSetup& contact, const TrackParameters& track,
                                                  const VehicleParameters& vehicle, UserParts user = {});

/// Adds the part pairs of one car (call after attach_wheel_contacts; names "<vehicle part>/<track
/// part>", e.g. "car1.wheelset1.left.wheel/car1.rail1.left"). Throws std::invalid_argument if a
/// pair's materials have no law (part_materials tells the loader which pairs to check first).
void attach_part_contacts(model::Model& m, const CarLayout& car, const PartSetup& parts, const ContactSetup& contact,
                          const TrackParameters& track, const std::string& prefix);

/// Animation shapes of the parts (call after add_visual_meshes, replacing its slab box and rail
/// heads): the structure prisms on the section body, each rail piece's whole cross-section, the
/// carbody, bogie-frame, axle-box and gear-case boxes, the case file's parts. Visual only.
void add_part_visuals(model::Model& m, const CarLayout& car, const PartSetup& parts, const ContactSetup& contact,
                      const TrackParameters& track);

}  // namespace quakerail::railway
