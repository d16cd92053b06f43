# Single car on the elevated slab track, shaken laterally: the seed paper's Fig. 10 single-car run.
#
# One Shinkansen-class car (cases/data/vehicles/shinkansen_reference.yaml: pub/derived/assumed values) stands
# on its rails; the bridge superstructure (with slab, mortar and roadbed) moves laterally by five
# periods of a 0.5 Hz, 520 mm displacement sine (peak acceleration 5.1 m/s^2), then stands still
# for the rest of the 15 s. Wheels: S1002, rails: UIC60 inclined 1:40, mu = 0.3.
# Expect (seed paper, Goto et al. 2025, Fig. 10): the car rocks with growing amplitude and derails
# near 12 s; the wheel/rail relative vertical displacement then reaches about -180 mm (the wheel
# on the slab). summary.json records which wheel reached the +-70 mm lateral criterion first and
# when; the run continues after derailment. Measured (rtol 1e-4, Shinkansen-class reference car):
# the left wheels reach the 70 mm criterion already at 1.667 s, wheel_drop_50mm at 10.5 s; the
# paper's late derailment is not reproduced by this car (docs/results.md has the earlier car).
case:
  name: single_car_sine_0p5Hz_520mm
  description: single car, 5 periods of 0.5 Hz / 520 mm lateral sine, 15 s (seed paper Fig. 10)
time:
  end_s: 15.0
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
  sine: {axis: y, frequency_hz: 0.5, amplitude_mm: 520, cycles: 5, start_s: 0.0}
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
