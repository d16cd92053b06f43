// Railway level, parameters: a Shinkansen-class vehicle and the slab track under it, in SI.
//
// Every default carries its provenance (docs/reference_data.md):
//   pub:      read in a published source (named);
//   derived:  computed from published numbers (the computation is given);
//   assumed:  no public Shinkansen value found; a plausible engineering value with its reason.
// Case files inherit the labels through the schema docs (docs/vehicle_model.md).
//
// Frames. Track frame: X along the track, Y to the left, Z up, origin on the track centreline at
// rail-top level. Every height below is measured from rail top (z = 0), every lateral half-span
// from the track centreline, every longitudinal position from the car centre.
#pragma once

#include <cmath>
#include <vector>

#include "quakerail/common/math.hpp"

namespace quakerail::railway {

/// Mass and principal moments of inertia of one rigid body of the vehicle.
struct RigidBodyParameters {
  double mass_kg = 0;                     ///< [kg]
  Vec3 inertia_kgm2 = Vec3::Zero();       ///< Ixx, Iyy, Izz about the CG, body axes [kg m^2]
  bool operator==(const RigidBodyParameters&) const = default;
};

/// Force-stroke law of a stopper or bump stop for positive strokes, mirrored for negative ones:
/// free up to the first point (the gap, force 0), then piecewise linear through the points and
/// beyond the last one with the last segment's slope. A linear stopper is a two-point table
/// {gap, gap + 1 m} -> {0, k x 1 m}. Damping acts while engaged (model::MultilinearSpring:
/// ramping in over the first engaged segment).
struct StopperLaw {
  std::vector<double> stroke_m;     ///< strictly increasing, first = the free gap, > 0 [m]
  std::vector<double> force_N;      ///< force_N[0] = 0, non-decreasing [N]
  double damping_Ns_per_m = 0;      ///< damping while engaged [N s/m]
  bool operator==(const StopperLaw&) const = default;
};

/// One vehicle: carbody, two bogie frames, four wheelsets and the suspension between them.
/// Defaults: the Shinkansen-class reference car, from the CRH380A set of docs/reference_data.md ("a public
/// CRH380A model-parameter file (2023)", the CRH2/CRH380A family built from the E2-1000
/// Shinkansen; cited below as "CRH380A file"), mapped onto this model as docs/vehicle_model.md
/// says. cases/data/vehicles/shinkansen_reference.yaml holds the same numbers (a test keeps them
/// equal); crh6_type_vehicle() is the earlier default set.
struct VehicleParameters {
  // Carbody.
  RigidBodyParameters carbody{
      40840,                                  // pub: CRH380A file
      Vec3(110.2e3, 1666e3, 1572.2e3)};       // pub: CRH380A file, Ixx/Iyy/Izz
  // Bogie frame (one of two).
  RigidBodyParameters bogie{
      2280,                                   // pub: CRH380A file
      Vec3(1847, 1249, 2280)};                // pub: CRH380A file, Ixx/Iyy/Izz
  // Wheelset (one of four); spin about the axle is locked (Wheelset5 body).
  RigidBodyParameters wheelset{
      1901.8,                                 // pub: CRH380A file
      Vec3(685, 76, 685)};                    // pub: CRH380A file, Ixx = Izz 685, Iyy (spin) 76

  /// Primary suspension, one spring-damper per axle box (8 per car), in bogie-frame axes.
  struct Primary {
    Vec3 stiffness_N_per_m{14.70e6, 6.50e6, 1.176e6};  // derived: CRH380A file, coil springs
                                                //   (kx = ky 0.98, kz 1.176 MN/m) in parallel with
                                                //   the axle-box arm bushing (kx 13.72, ky 5.52
                                                //   MN/m): 0.98 + 13.72, 0.98 + 5.52, 1.176 [N/m]
    Vec3 damping_Ns_per_m{0, 10e3, 19.6e3};     // cz pub: CRH380A file, vertical damper low-speed
                                                //   branch (19.6 kN s/m to 0.1 m/s), linear here;
                                                //   cy assumed: 10 kN s/m (generic HSR set's value
                                                //   kept; the file has no lateral primary damper);
                                                //   cx assumed 0 (held by kx) [N s/m]
    double half_span_m = 1.0;                   // pub: CRH380A file, axle-box lateral half-span [m]
    bool operator==(const Primary&) const = default;
  } primary;

  /// Secondary suspension: air springs (2 per bogie) and the dampers and links beside them.
  struct Secondary {
    Vec3 stiffness_N_per_m{168.9e3, 168.9e3, 260e3};  // pub: CRH380A file, kx = ky, kz per air
                                                  //   spring [N/m]
    Vec3 damping_Ns_per_m{0, 0, 40e3};            // pub: CRH380A file cz per air spring; lateral
                                                  //   damping is the lateral damper below [N s/m]
    double half_span_m = 1.23;                    // pub: CRH380A file, air-spring half-span [m]
    double lateral_damper_Ns_per_m = 58.8e3;      // pub: CRH380A file, low-speed branch (58.8 kN s/m
                                                  //   to 0.1 m/s), linear here, per damper; assumed:
                                                  //   one beside each air spring, 2 per bogie [N s/m]
    double yaw_damper_Ns_per_m = 300e3;           // derived: CRH380A file's characteristic (2.4525
                                                  //   MN s/m to the 9.81 kN blow-off at 0.004 m/s,
                                                  //   then 49.95 kN s/m) as the equal-energy linear
                                                  //   damper at an assumed 0.05 m/s velocity
                                                  //   amplitude: 4 F_b/(pi V) + c2 = 250 + 50 kN s/m;
                                                  //   series stiffness dropped; see docs [N s/m]
    double yaw_damper_half_span_m = 1.35;         // pub: CRH380A file [m]
    double traction_rod_N_per_m = 7.882e6;        // pub: CRH380A file, longitudinal carbody-bogie
                                                  //   link per bogie [N/m]
    double anti_roll_Nm_per_rad = 1.0e6;          // pub: CRH380A file, anti-roll bar per bogie,
                                                  //   carbody-bogie relative roll [N m/rad]
    double anti_roll_half_span_m = 1.0;           // assumed: lateral half-span of the anti-roll
                                                  //   bar links [m] (geometry only)
    bool operator==(const Secondary&) const = default;
  } secondary;

  /// Stoppers and bump stops (multilinear springs, mirrored laws; see StopperLaw).
  struct Stoppers {
    // pub: CRH380A file, carbody-bogie lateral stopper, one per bogie: free gap 20 mm, then
    // 2 / 5 / 11 / 25.5 / 49 kN at 26 / 32 / 38 / 44 / 48 mm (progressive); damping assumed:
    // ~10 % of critical for half the carbody on the end slope 5.875 MN/m (69 kN s/m).
    StopperLaw carbody_bogie_lateral{{0.020, 0.026, 0.032, 0.038, 0.044, 0.048},
                                     {0, 2e3, 5e3, 11e3, 25.5e3, 49e3}, 70e3};
    // assumed (docs/reference_data.md), per axle box: free gap 10 mm, then 10 MN/m; damping assumed:
    // ~10 % of critical for half a wheelset (951 kg) on 10 MN/m (19.5 kN s/m). The point at
    // 15 mm lies on the line; it makes the first engaged segment, over which the damping ramps
    // in (model.hpp, MultilinearSpring), 5 mm long.
    StopperLaw axle_box_lateral{{0.010, 0.015, 1.010}, {0, 50e3, 10e6}, 20e3};
    // pub: CRH380A file (earlier version), secondary vertical bump stop per air spring: 0.7 kN
    // at 25 mm, 30 kN at 45 mm; assumed: free up to 20 mm, acting both ways; damping assumed:
    // ~10 % of critical for a quarter carbody on the end slope 1.465 MN/m (24 kN s/m).
    StopperLaw secondary_vertical{{0.020, 0.025, 0.045}, {0, 0.7e3, 30e3}, 25e3};
    bool operator==(const Stoppers&) const = default;
  } stoppers;

  /// Geometry of the car in the track frame (heights above rail top).
  struct Geometry {
    double car_length_m = 25.0;              // pub: Shinkansen car length [m]
    double bogie_centre_distance_m = 17.5;   // pub: CRH380A file; Wu & Yang 2003 [m]
    double wheelbase_m = 2.5;                // pub: CRH380A file [m]
    double wheel_radius_m = 0.43;            // pub: CRH380A file; 860 mm wheels (300 series on) [m]
    double carbody_cg_height_m = 1.52;       // pub: CRH380A file, CG above rail [m]
    double bogie_cg_height_m = 0.51;         // pub: CRH380A file [m]
    double secondary_height_m = 0.90;        // derived: CRH380A file, mid-plane of the air springs
                                             //   (lower plane 0.80, upper 1.00 m) [m]; air springs,
                                             //   bump stops, lateral and yaw dampers, anti-roll
                                             //   links act at this level
    double lateral_stopper_height_m = 0.68;  // pub: CRH380A file, carbody-bogie lateral stopper [m]
    double traction_rod_height_m = 0.38875;  // derived: CRH380A file, mean of the rod ends 0.38
                                             //   (bogie) and 0.3975 m (carbody) [m]
    bool operator==(const Geometry&) const = default;
  } geometry;

  /// Total mass of carbody, 2 bogie frames and 4 wheelsets [kg].
  double total_mass_kg() const { return carbody.mass_kg + 2 * bogie.mass_kg + 4 * wheelset.mass_kg; }

  bool operator==(const VehicleParameters&) const = default;
};

/// The earlier default: CRH6 EMU masses on the generic HSR suspension set (docs/reference_data.md), as
/// cases/data/vehicles/crh6_type.yaml holds it (a test keeps them equal).
inline VehicleParameters crh6_type_vehicle() {
  VehicleParameters v;
  v.carbody = {37.2e3,                                   // pub: CRH6 EMU (Adv. Civ. Eng. 2020, 4515319)
               Vec3(107.6e3, 1426.8e3, 1402.7e3)};       // pub: CRH6 EMU, Ixx/Iyy/Izz
  v.bogie = {2.70e3, Vec3(2.19e3, 1.48e3, 2.70e3)};      // pub: CRH6 EMU
  v.wheelset = {1.935e3,                                 // pub: CRH6 EMU
                Vec3(0.95e3, 0.12e3, 0.95e3)};           // pub: CRH6 EMU Ixx = Izz; assumed Iyy (spin)
  v.primary.stiffness_N_per_m = Vec3(85e6, 15e6, 1.1e6); // pub: generic HSR set (Math. Probl. Eng.
                                                         //   2019, 7163732), per axle box
  v.primary.damping_Ns_per_m = Vec3(0, 10e3, 20e3);      // pub: same set cy, cz; assumed cx = 0
  v.primary.half_span_m = 1.0;                           // pub: same set
  v.secondary.stiffness_N_per_m = Vec3(0.2e6, 0.2e6, 0.2e6);  // pub: same set, per air spring
  v.secondary.damping_Ns_per_m = Vec3(0, 0, 10e3);       // pub: same set cz
  v.secondary.half_span_m = 1.23;                        // pub: same set
  v.secondary.lateral_damper_Ns_per_m = 30e3;            // pub: same set cy per air spring
  v.secondary.yaw_damper_Ns_per_m = 300e3;               // pub: same set, low-speed branch, linear
  v.secondary.yaw_damper_half_span_m = 1.35;             // pub: same set
  v.secondary.traction_rod_N_per_m = 10e6;               // assumed: typical 5-20 MN/m
  v.secondary.anti_roll_Nm_per_rad = 2.0e6;              // assumed: lower sway in the air-spring band
  v.secondary.anti_roll_half_span_m = 1.0;               // assumed
  v.stoppers.carbody_bogie_lateral = {{0.030, 1.030}, {0, 5e6}, 0};  // assumed: +-30 mm, 5 MN/m
  v.stoppers.axle_box_lateral = {{0.010, 1.010}, {0, 10e6}, 0};      // assumed: +-10 mm, 10 MN/m
  v.stoppers.secondary_vertical = {{0.040, 1.040}, {0, 5e6}, 0};     // assumed: +-40 mm, 5 MN/m
  v.geometry.car_length_m = 25.0;                        // pub
  v.geometry.bogie_centre_distance_m = 17.5;             // pub: Wu & Yang 2003; CRH6 table
  v.geometry.wheelbase_m = 2.5;                          // pub
  v.geometry.wheel_radius_m = 0.43;                      // pub: 860 mm wheels
  v.geometry.carbody_cg_height_m = 1.712;                // pub: CRH6 EMU
  v.geometry.bogie_cg_height_m = 0.578;                  // derived: 0.43 + 0.148 (generic HSR set)
  v.geometry.secondary_height_m = 0.740;                 // derived: bogie CG + 0.162 (generic set)
  v.geometry.lateral_stopper_height_m = 0.740;           // derived: the secondary level (as before)
  v.geometry.traction_rod_height_m = 0.578;              // derived: bogie CG height (as before)
  return v;
}

/// The track under one car: rail pieces under each wheelset fastened to the slab, and the slab /
/// CA mortar / roadbed / bridge superstructure as one prescribed body moving by the section's
/// motion. Lateral values are given for the left rail (+Y); the right rail is its mirror image.
struct TrackParameters {
  double gauge_m = 1.435;                  // pub: Japanese technical standard, 14 mm below rail top
  double rail_inclination = 1.0 / 40.0;    // pub: JP practice, rail cant 1:40 (tan of the cant
                                           //   angle), inwards [-]
  double rail_axis_offset_m = 0.0365;      // assumed: gauge point -> rail symmetry axis at the
                                           //   crown (UIC60 head 72 mm wide, gauge point 14 mm
                                           //   down the sloping gauge face) [m]
  /// Position of the rail body's frame origin for the left rail in the track frame (right rail:
  /// mirrored) [m]. Default: the crown apex on the rail axis, y = gauge/2 + rail_axis_offset_m,
  /// z = 0 (rail top). The rail piece's mass is lumped at this origin (a Model body's frame is its
  /// CG); see docs/vehicle_model.md. Code that changes gauge_m or rail_axis_offset_m sets this
  /// too (read_track() does).
  double rail_origin_y_m = 1.435 / 2 + 0.0365;  // derived: gauge/2 + rail_axis_offset_m
  double rail_origin_z_m = 0.0;                 // pub: rail top is the track-frame origin
  double rail_height_m = 0.174;            // pub: JIS E 1120 60 kg rail [m]
  double rail_foot_width_m = 0.145;        // pub: JIS E 1120 60 kg rail [m]
  double rail_mass_per_length_kg_per_m = 60.34;  // pub: UIC60 (docs/reference_data.md: 60E1 60.2, JIS
                                                 //   60 kg 60.8) [kg/m]
  double rail_density_kg_per_m3 = 7850;    // pub: rail steel [kg/m^3]
  double rail_second_moment_y_m4 = 30.55e-6;  // pub: UIC60 about the horizontal axis [m^4]
  double rail_second_moment_z_m4 = 5.13e-6;   // pub: UIC60 about the vertical axis [m^4]
  double rail_piece_length_m = 1.875;      // derived: 3 fastener spacings ~ 2/beta = 1.71 m, the
                                           //   length of foundation that carries a point load on
                                           //   a beam on elastic foundation (docs) [m]
  double fastener_spacing_m = 0.625;       // pub: ~0.625 m (CRTS 0.629 m) [m]
  Vec3 fastener_stiffness_N_per_m{20e6,    // assumed: longitudinal rail restraint per fastener
                                  30e6,    // assumed: lateral, within 20-50 MN/m (docs/reference_data.md)
                                  30e6};   // pub: RTRI Type-8 direct fastening, vertical [N/m]
  Vec3 fastener_damping_Ns_per_m{50e3,     // assumed: as vertical
                                 50e3,     // assumed: as vertical
                                 50e3};    // pub: CRTS rail pad 52 kN s/m [N s/m]
  /// Strength of a fastener (both clips), slab axes: |Fx|, |Fy| and the uplift Fz (tension after
  /// the preload is overcome) at which its clips break, split over the two foot edges like the
  /// stiffness; 0 = unbreakable on that axis (default: unbreakable). Once broken, an edge bears on
  /// its pad in compression only, with Coulomb (bristle) friction.
  Vec3 fastener_strength_N = Vec3::Zero();
  double fastener_bearing_friction = 0.5;  // assumed: rail foot on its rubber pad, dry [-]
  /// Rail overturning prevention device (absent unless `present`): per rail piece `count` brackets
  /// fixed to the slab on both sides of the rail, stopping the rail's web at `height_m` above the
  /// foot's underside after a free gap (docs/countermeasures.md; all numbers assumed).
  struct OverturningDevice {
    bool present = false;
    int count = 2;                       // assumed: per rail piece, evenly spaced
    double gap_m = 0.002;                // assumed: free lateral play at the web [m]
    double height_m = 0.09;              // assumed: above the foot underside (web) [m]
    double stiffness_N_per_m = 50e6;     // assumed: bracket and its anchor [N/m]
    double damping_Ns_per_m = 50e3;      // assumed: while engaged [N s/m]
    bool operator==(const OverturningDevice&) const = default;
  };
  OverturningDevice overturning_device;
  double fastening_height_m = 0.030;       // assumed: rail pad + base plate + grout pad between
                                           //   rail foot and slab top [m]

  /// The modelled structure (a body whose CG leaves it ends the run, `left_structure`): this track
  /// is the +Y track of a double-track viaduct, with its parapet on the +Y side and the adjacent
  /// track on the -Y side; lateral bounds from the track centreline, depth below the slab top.
  double structure_left_edge_y_m = 3.0;     // assumed: parapet inner face ~3 m from the track
                                            //   centre on the outer side (docs/reference_data.md) [m]
  double structure_right_edge_y_m = -7.3;   // assumed: beyond the adjacent track, 4.3 m away (pub:
                                            //   later Shinkansen lines), and its 3 m to the far
                                            //   parapet (assumed) [m]
  double deck_top_below_slab_top_m = 0.51;  // derived: track slab 0.16 (pub, recalled) + CA mortar
                                            //   0.05 (pub, typical) + roadbed 0.30 (assumed) [m]

  /// Height of the slab-top surface in the track frame: below the rail foot by the fastening [m].
  double slab_top_z_m() const { return -(rail_height_m + fastening_height_m); }
  /// Fasteners per rail piece: the whole spacings that fit in the piece (at least 1).
  int fasteners_per_piece() const {
    const int n = static_cast<int>(std::lround(rail_piece_length_m / fastener_spacing_m));
    return n < 1 ? 1 : n;
  }

  bool operator==(const TrackParameters&) const = default;
};

/// A responding viaduct under each car section (docs/viaduct_response.md): an equivalent SDOF in
/// the lateral direction given by its equivalent natural period, damping ratio and mass, with a
/// linear, bilinear or Clough (peak-oriented, degrading) restoring force. Derived values:
/// k = m (2 pi / T)^2, c = 2 zeta sqrt(k m), F_y = k_h m g.
struct ViaductResponseParameters {
  enum class Law { Linear, Bilinear, Clough };
  double period_s = 0.5;                   // assumed: RC rigid-frame viaduct, equivalent period 0.3-1.0 s
  double damping_ratio = 0.05;             // assumed: reinforced concrete, 5 %
  double mass_kg = 5.0e5;                  // assumed: ~20 t/m of double-track viaduct x 25 m per car section
  Law law = Law::Linear;
  double yield_seismic_coefficient = 0.5;  // assumed: k_h = F_y / (m g) of RC viaducts, 0.4-0.6
  double post_yield_stiffness_ratio = 0.05;  // assumed [-]
  bool interaction = true;                 // the vehicle's forces act on the deck

  double stiffness_N_per_m() const;
  double damping_Ns_per_m() const;
  double yield_force_N(double g_mps2) const;
  bool operator==(const ViaductResponseParameters&) const = default;
};

}  // namespace quakerail::railway
