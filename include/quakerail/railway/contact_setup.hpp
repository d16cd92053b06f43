// Railway level, contact: wheel/rail and wheel/slab contact and the derailment monitors of the
// wheels of a car, attached to the bodies add_car() created.
//
// Every left wheel shares one compiled contact model (its profile, strips and targets: the left
// rail head and the slab top), every right wheel another; each wheel keeps its own workspace.
// Frames (rigid_geometry.hpp): the wheel frame W sits on the axle in the taping-line plane, axes
// of the wheelset; each rail target frame has the track's axes with its origin at the top of the
// placed rail profile, fixed in its (canted) rail body; the slab target is the plane z = 0 of the
// section body.
#pragma once

#include <memory>
#include <string>

#include "quakerail/contact/wheel_contact.hpp"
#include "quakerail/railway/car.hpp"

namespace quakerail::railway {

struct ContactParameters {
  std::string wheel_profile;          // file (.prw or two-column); empty: analytic S1002
  std::string rail_profile;           // file (.prr or two-column); empty: bundled UIC60 (1:40)
  bool rail_profile_canted = true;    // the rail file is already inclined (UIC60 Manchester file)
  double flange_back_m = 1.360;       // pub: back-to-back 1360 mm (JP standard 1358-1363)
  double gauge_height_m = 0.014;      // pub: gauge measured 14 mm below the rail top
  double strip_width_m = 2e-3;        // DESIGN.md 4.1: 1-3 mm strips [m]
  double friction_coefficient = 0.3;  // pub: seed paper, Coulomb mu = 0.3
  double slab_half_width_m = 1.17;    // slab top extent either side of the centreline [m]: half the viaduct slab (2.34 m)
  double lateral_limit_m = 0.07;      // pub: +-70 mm relative lateral wheel/rail displacement
  double drop_limit_m = 0.05;         // assumed: wheel fallen when 50 mm below its rail
};

/// Compiled contact geometry shared by all wheels of all cars of a case.
struct ContactSetup {
  contact::ContactDevice device;
  contact::PlacedWheel wheel[2];    // [side], 0 = left
  contact::PlacedRail rail[2];
  std::shared_ptr<const contact::WheelContactModel> wheel_model[2];
  double touch_height_m = 0;   // wheelset-centre height above rail top at rigid contact, centred [m]
  bool touches_at_rest = false; // the centred wheelset touches both rails (rigid contact found)
};

/// Reads the profiles, places them for the track's gauge and the wheelset's back-to-back
/// distance, compiles targets and wheel models. Throws InputError for bad profile files.
std::shared_ptr<const ContactSetup> build_contact_setup(const ContactParameters& p, const TrackParameters& track,
                                                        double wheel_radius_m);

/// Adds a WheelContact (targets: the site's rail, then the slab top of its section) and a
/// DerailmentMonitor for one wheel.
void attach_wheel(model::Model& m, const WheelSite& site, const ContactSetup& setup, const ContactParameters& p,
                  const std::string& name);

/// Adds a WheelContact and a DerailmentMonitor for each of the car's 8 wheels (names
/// "<prefix>wheelset<k>.left|right"). Call before compile().
void attach_wheel_contacts(model::Model& m, const CarLayout& car, const ContactSetup& setup,
                           const ContactParameters& p, const std::string& prefix);

/// Animation shapes of a car's track and wheels (call after attach_wheel_contacts): each wheelset
/// gets its two wheel profiles revolved about the axle, each rail piece its head profile extruded
/// along its length, the section body the slab top as a box. Visual only.
/// Appends the box [lo, hi] of the frame f (in its body) to a visual mesh as 12 outward triangles.
void add_box_visual(model::VisualMesh& mesh, const Vec3& lo, const Vec3& hi, const model::BodyFrame& f);

void add_visual_meshes(model::Model& m, const CarLayout& car, const ContactSetup& setup, const TrackParameters& track,
                       double section_length_m);

/// The bundled data folder (cases/data) of this source tree.
std::string bundled_data_dir();

}  // namespace quakerail::railway
