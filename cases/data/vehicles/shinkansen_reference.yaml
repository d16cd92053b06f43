# Shinkansen-class reference car: the default vehicle of quakerail (railway::VehicleParameters{}).
#
# What it is: a CRH380A intermediate car. The CRH2 / CRH380A family was built from the E2-1000
# Shinkansen design, and this is the most complete public parameter set of a Shinkansen-lineage
# car found. Source of every "pub" value: a public CRH380A model-parameter file (2023) (MATLAB,
# written against a SIMPACK model of the car and a CRH2-380 document; the repository's authorship
# is not verified), as transcribed in docs/reference_data.md, section "Published vehicle sets".
# Heights above rail top. Units are in the key names (SI).
#
# Labels: pub = read in that source; derived = computed from published numbers (computation
# given); assumed = no public value found, a plausible engineering value (reason given).
# How the file's elements map onto this model (single secondary level, linear dampers,
# progressive stoppers): docs/vehicle_model.md, "The Shinkansen-class reference car".
#
#   carbody   mass 40 840 kg; Ixx, Iyy, Izz 110.2e3, 1666e3, 1572.2e3 kg m^2 ........ pub
#   bogie     mass 2280 kg; Ixx, Iyy, Izz 1847, 1249, 2280 kg m^2 ...................... pub
#   wheelset  mass 1901.8 kg; Ixx = Izz 685, Iyy (spin, locked) 76 kg m^2 ............... pub
#   primary   kx, ky = coil spring 0.98 MN/m + axle-box arm bushing 13.72 / 5.52 MN/m in
#             parallel = 14.70 / 6.50 MN/m; kz 1.176 MN/m (coil) ..................... derived
#             cz 19.6 kN s/m: vertical damper, low-speed branch (to 0.1 m/s; then 14.7,
#             series 4.9 MN/m), linear here ............................................ pub
#             cy 10 kN s/m: the file has no lateral primary damper; the generic HSR value
#             is kept for the wheelset's lateral mode; cx 0 (held by kx) ............. assumed
#             half-span 1.0 m ......................................................... pub
#   secondary air springs kx = ky 168.9 kN/m, kz 260 kN/m, cz 40 kN s/m, half-span 1.23 m pub
#             lateral damper 58.8 kN s/m per damper (low-speed branch to 0.1 m/s, then
#             24.6; linear here) .......................................................... pub
#             ... one beside each air spring, 2 per bogie ............................. assumed
#             yaw damper 300 kN s/m, linear: the file's 2.4525 MN s/m to the 9.81 kN blow-off
#             at 0.004 m/s, then 49.95 kN s/m, as the equal-energy linear damper at a 0.05 m/s
#             velocity amplitude (assumed): 4 F_b / (pi V) + c2 = 250 + 50 kN s/m; series
#             8.82 MN/m dropped ....................................................... derived
#             yaw damper half-span 1.35 m .............................................. pub
#             traction rod 7.882 MN/m per bogie ....................................... pub
#             anti-roll bar 1.0 MN m/rad per bogie ..................................... pub
#             anti-roll link half-span 1.0 m (geometry only) ......................... assumed
#   stoppers  carbody-bogie lateral: gap 20 mm, then 2 / 5 / 11 / 25.5 / 49 kN at
#             26 / 32 / 38 / 44 / 48 mm, mirrored .................................... pub
#             ... damping 70 kN s/m: ~10 % of critical for half the carbody (20.4 t) on the
#             end slope 5.875 MN/m (69 kN s/m) ..................................... assumed
#             axle-box lateral: gap 10 mm, then 10 MN/m (docs/reference_data.md) ............... assumed
#             ... damping 20 kN s/m: ~10 % of critical, half a wheelset on 10 MN/m .... assumed
#             bump stop per air spring: 0.7 kN at 25 mm, 30 kN at 45 mm (the file's
#             earlier version) ........................................................ pub
#             ... free up to 20 mm, acting both ways ................................. assumed
#             ... damping 25 kN s/m: ~10 % of critical, a quarter carbody on 1.465 MN/m assumed
#   geometry  car length 25 m (Shinkansen) ............................................ pub
#             bogie centres 17.5 m; wheelbase 2.5 m; wheel radius 0.43 m .............. pub
#             CG heights: carbody 1.52 m, bogie 0.51 m ................................. pub
#             secondary level 0.90 m: mid-plane of the air springs (0.80 / 1.00 m) .... derived
#             lateral stopper at 0.68 m ................................................ pub
#             traction rod at 0.38875 m: mean of its ends 0.38 / 0.3975 m ............. derived
#
# Not here (contact keys of the case): the file's back-to-back distance is 1353 mm; the bundled
# cases keep contact.flange_back_mm at its default (1360 mm nominal, Japanese standard).
carbody:
  mass_kg: 40840
  inertia_kgm2: [110.2e3, 1666e3, 1572.2e3]
bogie:
  mass_kg: 2280
  inertia_kgm2: [1847, 1249, 2280]
wheelset:
  mass_kg: 1901.8
  inertia_kgm2: [685, 76, 685]
primary:
  stiffness_N_per_m: [14.70e6, 6.50e6, 1.176e6]
  damping_Ns_per_m: [0, 10e3, 19.6e3]
  half_span_m: 1.0
secondary:
  stiffness_N_per_m: [168.9e3, 168.9e3, 260e3]
  damping_Ns_per_m: [0, 0, 40e3]
  half_span_m: 1.23
  lateral_damper_Ns_per_m: 58.8e3
  yaw_damper_Ns_per_m: 300e3
  yaw_damper_half_span_m: 1.35
  traction_rod_N_per_m: 7.882e6
  anti_roll_Nm_per_rad: 1.0e6
  anti_roll_half_span_m: 1.0
stoppers:
  carbody_bogie_lateral_stroke_m: [0.020, 0.026, 0.032, 0.038, 0.044, 0.048]
  carbody_bogie_lateral_force_N: [0, 2.0e3, 5.0e3, 11.0e3, 25.5e3, 49.0e3]
  carbody_bogie_lateral_damping_Ns_per_m: 70e3
  axle_box_lateral_stroke_m: [0.010, 0.015, 1.010]   # 15 mm: on the line; damping ramps in over 10-15 mm
  axle_box_lateral_force_N: [0, 50e3, 10e6]
  axle_box_lateral_damping_Ns_per_m: 20e3
  secondary_vertical_stroke_m: [0.020, 0.025, 0.045]
  secondary_vertical_force_N: [0, 0.7e3, 30e3]
  secondary_vertical_damping_Ns_per_m: 25e3
geometry:
  car_length_m: 25.0
  bogie_centre_distance_m: 17.5
  wheelbase_m: 2.5
  wheel_radius_m: 0.43
  carbody_cg_height_m: 1.52
  bogie_cg_height_m: 0.51
  secondary_height_m: 0.90
  lateral_stopper_height_m: 0.68
  traction_rod_height_m: 0.38875
