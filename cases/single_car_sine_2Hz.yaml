# Single car on the elevated slab track, shaken laterally at 2 Hz until it derails.
#
# One Shinkansen-class car (default parameter set, docs/vehicle_model.md: pub/assumed values) stands
# on its rails; the bridge superstructure (slab, mortar, roadbed) moves laterally by five periods of
# a 2 Hz, 60 mm displacement sine (peak acceleration A(2 pi f)^2 = 9.47 m/s^2 = 0.97 g), co-moving
# start, then stands still until 5 s. Wheels: S1002, rails: UIC60 inclined 1:40, mu = 0.3.
# Expect (measured with quakerail, rtol 1e-4; tests/railway/test_single_car.cpp runs the first 2.5 s):
#   - it derails: the four right wheels reach the 70 mm lateral criterion at 1.169 s (within
#     microseconds of each other, so which one summary.json names first is round-off), the left
#     wheels 0.7 ms later; wheel_drop_50mm follows at 1.195 s (right) and 1.265 s (left);
#   - the wheels then land on the slab top: slab normal force > 0 and dz_rel about -0.18 m
#     (slab depth 0.176 m) from about 2 s on; at 5 s the car has slid about 0.65 m to the left of
#     its rails (dy_rel +0.65 m) and rocks on the slab.
# For comparison, 30 mm at 2 Hz (0.48 g) does not derail in 5 s: the wheels lift by at most 2.4 mm,
# |dy_rel| stays below 17 mm.
case:
  name: single_car_sine_2Hz
  description: single car, 5 periods of a 2 Hz / 60 mm lateral sine (0.97 g), 5 s; derails at 1.17 s, wheels land on the slab
time:
  end_s: 5.0
  output_dt_s: 0.01
solver:
  scheme: imex
  rtol: 1.0e-4
  atol_position_m: 1.0e-6
  atol_velocity_mps: 1.0e-4
  atol_internal: 1.0e-7
vehicle: {file: data/vehicles/shinkansen_reference.yaml}
track: {}
excitation:
  sine: {axis: y, frequency_hz: 2.0, amplitude_mm: 80, cycles: 5, start_s: 0.0}
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
