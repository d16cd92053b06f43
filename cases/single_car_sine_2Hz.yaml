# Single car on the elevated slab track, shaken laterally at 2 Hz until it derails.
#
# One Shinkansen-class car (cases/data/vehicles/shinkansen_reference.yaml: pub/derived/assumed values) stands
# on its rails; the bridge superstructure (slab, mortar, roadbed) moves laterally by five periods of
# a 2 Hz, 80 mm displacement sine (peak acceleration A(2 pi f)^2 = 12.6 m/s^2 = 1.29 g), co-moving
# start, then stands still until 5 s. Wheels: S1002, rails: UIC60 inclined 1:40, mu = 0.3.
# Expect (measured with quakerail, rtol 1e-4, Shinkansen-class reference car, 2026-12-23, build
# e1e6535; tests/railway/test_single_car.cpp runs the first 2.5 s):
#   - it derails: the right wheels reach the 70 mm lateral criterion at 0.446 s with 38 mm of
#     lift (dz_rel; within microseconds of each other, so which one summary.json names first is
#     round-off);
#   - the wheels then land on the slab top (at 2.5 s the four right ones, 72 kN, dz_rel -0.175 m,
#     while the gear cases still bounce on the right rails; from 2.68 s all eight, dz_rel
#     -0.177 m, 519 kN at 5 s; slab depth 0.176 m).
# The amplitude was 60 mm (0.97 g) with the earlier CRH6-type default car, which derailed at
# 1.169 s; the reference car does not derail with 60 mm within 3 s.
case:
  name: single_car_sine_2Hz
  description: single car, 5 periods of a 2 Hz / 80 mm lateral sine (1.29 g), 5 s; derails at 0.48 s, wheels land on the slab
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
