# Three coupled cars, only the middle car's section shaken (seed paper Fig. 13, "car 2 only").
#
# Three default cars joined by couplers and inter-car yaw dampers (see
# three_car_car1_only_0p5Hz_520mm.yaml); only car 2's section moves by five periods of a 1 Hz, 150 mm
# lateral sine (peak 5.9 m/s^2), tapered over its first and last period, then rests to 10 s. The paper finds the middle car harder to
# derail than the single car: its neighbours restrain it through the couplers and yaw dampers.
# quakerail gives (rtol 1e-4, reference car, 2026-12-23, build e1e6535): no derailment; wheel
# lift up to 46 mm, |dy_rel| up to 11 mm, carbody roll up to 0.13 rad.
case:
  name: three_car_car2_only_1Hz
  description: three cars, car 2 only excited, 5 periods of 1 Hz / 150 mm lateral sine, 10 s
time:
  end_s: 10.0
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
  sine: {axis: y, frequency_hz: 1.0, amplitude_mm: 150, cycles: 5, start_s: 0.0, start: tapered}
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
train:
  cars: 3
  excited_cars: [2]
