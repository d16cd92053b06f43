# Single car on the elevated slab track, shaken laterally: the seed paper's Fig. 10 single-car run.
#
# One Shinkansen-class car (cases/data/vehicles/shinkansen_reference.yaml: pub/derived/assumed values) stands
# on its rails; the bridge superstructure (with slab, mortar and roadbed) moves laterally by five
# periods of a 0.5 Hz, 520 mm displacement sine (peak acceleration 5.1 m/s^2), then stands still
# for the rest of the 15 s. Wheels: S1002, rails: UIC60 inclined 1:40, mu = 0.3.
# Expect (seed paper, Goto et al. 2025, Fig. 10): the car rocks with growing amplitude and derails
# near 12 s; the wheel/rail relative vertical displacement then reaches about -180 mm (the wheel
# on the slab). summary.json records which wheel reached the +-70 mm lateral criterion first and
# when; the run continues after derailment. quakerail gives (rtol 1e-4, reference car,
# 2026-12-23, build e1e6535): the input's 0.52 g peak is just above the car's quasi-static
# overturning threshold (0.50 g), so the car rocks onto its right wheels in the first period and
# the lifted left wheels pass the 70 mm criterion in the air at 1.899 s (0.39 m up); it rocks to
# and fro with wheel lifts up to 0.69 m, landing on the rails each time, until a last rock after
# the shaking tips it over the right rail: wheel_drop_50mm at 12.29 s. On the default viaduct
# (part contact, docs/contact.md section 7) the carbody's side wall lands on the edge of the
# adjacent track's slab at 12.13 s and the car comes to rest leaning there (roll 67 deg), its
# right wheels on the slab; the run goes to 15 s (summary.json part_contacts lists what touched
# what). docs/results.md has the figures and why.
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
