# CRH6-type car: quakerail's earlier default vehicle (railway::crh6_type_vehicle()), kept so that
# earlier results can be reproduced and as a second, lighter and stiffer-primary car.
#
# What it is: CRH6 EMU masses and inertias on a generic high-speed-rail suspension set, with
# assumed stoppers, anti-roll bar and traction rod. Sources (docs/reference_data.md):
#   CRH6 EMU: Adv. Civ. Eng. 2020, 4515319 ("CRH6")
#   generic HSR set: Math. Probl. Eng. 2019, 7163732 ("generic set")
# Labels: pub = read in that source; derived = computed from published numbers; assumed = no
# public value found, a plausible engineering value (reason given).
#
#   carbody   37.2 t; Ixx, Iyy, Izz 107.6, 1426.8, 1402.7 t m^2 ....................... pub CRH6
#   bogie     2.70 t; 2.19, 1.48, 2.70 t m^2 ............................................ pub CRH6
#   wheelset  1.935 t; Ixx = Izz 0.95 t m^2 ............................................. pub CRH6
#             Iyy 0.12 t m^2 (spin, locked; not published) ........................... assumed
#   primary   kx, ky, kz 85, 15, 1.1 MN/m; cy 10, cz 20 kN s/m; half-span 1.0 m .. pub generic set
#             cx 0 (none given; held by kx) ............................................ assumed
#   secondary air springs kx = ky = kz 0.2 MN/m; cz 10 kN s/m; half-span 1.23 m .. pub generic set
#             lateral damper 30 kN s/m beside each air spring (the set's cy) ..... pub generic set
#             yaw damper 300 kN s/m (low-speed branch to 0.01 m/s), linear, half-span
#             1.35 m; blow-off and series stiffness not modelled ................ pub generic set
#             traction rod 10 MN/m (typical 5-20 MN/m) ............................... assumed
#             anti-roll bar 2 MN m/rad per bogie, links at +-1.0 m (lower sway in the
#             0.5-1.5 Hz air-spring band) ............................................ assumed
#   stoppers  linear gap laws as two-point tables [gap, gap + 1 m] -> [0, k x 1 m], no damping
#             carbody-bogie lateral +-30 mm, then 5 MN/m .............................. assumed
#             axle-box lateral +-10 mm, then 10 MN/m ................................... assumed
#             bump stop +-40 mm, then 5 MN/m ........................................... assumed
#   geometry  car length 25 m; bogie centres 17.5 m (Wu & Yang 2003; CRH6); wheelbase 2.5 m;
#             wheel radius 0.43 m (860 mm wheels) .......................................... pub
#             carbody CG 1.712 m ...................................................... pub CRH6
#             bogie CG 0.578 m = 0.43 + 0.148 (generic set: bogie CG -> wheelset centre) derived
#             secondary level 0.740 m = bogie CG + 0.162 (generic set) ................. derived
#             lateral stopper at the secondary level, 0.740 m .......................... derived
#             traction rod at the bogie CG height, 0.578 m ............................. derived
carbody:
  mass_kg: 37.2e3
  inertia_kgm2: [107.6e3, 1426.8e3, 1402.7e3]
bogie:
  mass_kg: 2.70e3
  inertia_kgm2: [2.19e3, 1.48e3, 2.70e3]
wheelset:
  mass_kg: 1.935e3
  inertia_kgm2: [0.95e3, 0.12e3, 0.95e3]
primary:
  stiffness_N_per_m: [85e6, 15e6, 1.1e6]
  damping_Ns_per_m: [0, 10e3, 20e3]
  half_span_m: 1.0
secondary:
  stiffness_N_per_m: [0.2e6, 0.2e6, 0.2e6]
  damping_Ns_per_m: [0, 0, 10e3]
  half_span_m: 1.23
  lateral_damper_Ns_per_m: 30e3
  yaw_damper_Ns_per_m: 300e3
  yaw_damper_half_span_m: 1.35
  traction_rod_N_per_m: 10e6
  anti_roll_Nm_per_rad: 2.0e6
  anti_roll_half_span_m: 1.0
stoppers:
  carbody_bogie_lateral_stroke_m: [0.030, 1.030]
  carbody_bogie_lateral_force_N: [0, 5e6]
  carbody_bogie_lateral_damping_Ns_per_m: 0
  axle_box_lateral_stroke_m: [0.010, 1.010]
  axle_box_lateral_force_N: [0, 10e6]
  axle_box_lateral_damping_Ns_per_m: 0
  secondary_vertical_stroke_m: [0.040, 1.040]
  secondary_vertical_force_N: [0, 5e6]
  secondary_vertical_damping_Ns_per_m: 0
geometry:
  car_length_m: 25.0
  bogie_centre_distance_m: 17.5
  wheelbase_m: 2.5
  wheel_radius_m: 0.43
  carbody_cg_height_m: 1.712
  bogie_cg_height_m: 0.578
  secondary_height_m: 0.740
  lateral_stopper_height_m: 0.740
  traction_rod_height_m: 0.578
