# Three coupled cars, only the lead car's track section shaken: the seed paper's Fig. 10-12 run.
#
# Three default Shinkansen-class cars (docs/vehicle_model.md) 26 m apart on their own track
# sections, joined by couplers (bilinear buffers, stiffer in extension, and a rigid bar) and two
# inter-car yaw dampers per joint (no damping beyond +-40 mm of stroke, stopper beyond +-300 mm).
# Only car 1's section moves: five periods of a 0.5 Hz, 520 mm lateral sine, then rest to 15 s.
# The sine is tapered over its first and last period (a co-moving start would drift car 1's
# section away from the others; a literal one would jerk it to 1.6 m/s at t = 0).
# The seed paper (Goto et al. 2025, Fig. 10) finds that the single car derails near 12 s under this
# input while the lead car of the three-car train does not; Figs. 11-12 show the buffer forces
# (larger in extension) and the yaw-damper stroke crossing +-40 mm. quakerail gives (rtol 1e-4,
# reference car, 2026-12-23, build e1e6535): car 1 rocks with wheel lifts up to 0.50 m and its
# lifted right wheels pass the 70 mm criterion in the air at 3.06 s (the single car with the same
# tapered input: 3.10 s); it ends back on the rails, as do cars 2 and 3 (largest roll 0.021 and
# 0.0005 rad); buffer force on car 1 -119 ... +22 kN axially, up to 50 kN laterally; yaw-damper
# stroke up to 171 mm. docs/results.md.
case:
  name: three_car_car1_only_0p5Hz_520mm
  description: three cars, car 1 only excited, 5 periods of 0.5 Hz / 520 mm lateral sine, 15 s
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
  sine: {axis: y, frequency_hz: 0.5, amplitude_mm: 520, cycles: 5, start_s: 0.0, start: tapered}
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
train:
  cars: 3
  excited_cars: [1]
