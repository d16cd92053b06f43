# Sixteen coupled cars (a full Shinkansen set), all track sections shaken in phase: the speed
# benchmark of issue 17 for the cost per car of a long train (benchmarks/README.md, "Cost per car").
#
# Sixteen default cars joined by couplers and inter-car yaw dampers (as in
# three_car_in_phase_1Hz.yaml); every section moves by five periods of a 1 Hz, 30 mm lateral sine
# (peak 1.2 m/s^2), well below the derailment limit, then rests to 15 s.
#
#   build/quakerail run cases/sixteen_car_in_phase_1Hz.yaml -o out/sixteen_car
#
# `--set train.cars=N` gives the same case for N cars (the scaling table of the benchmarks).
#
# solver.locate_spring_breakpoints is false here: the stoppers' breakpoints are passed by the
# adaptive step instead of being located as events. With them located, every stopper contact in
# any car ends the step of the whole train (512 events in 5 s on 16 cars) and the cost per car
# grows with the train (0.48 s per car and 5 s on 3 cars, 0.93 s on 16); passed, it stays flat
# (0.38 / 0.37 s) at equal accuracy (docs/solvers.md "Events": work-precision rows).
case:
  name: sixteen_car_in_phase_1Hz
  description: sixteen cars, all sections in phase, 5 periods of 1 Hz / 30 mm lateral sine, 15 s
time:
  end_s: 15.0
  output_dt_s: 0.01
solver:
  scheme: imex
  rtol: 1.0e-4
  atol_position_m: 1.0e-6
  atol_velocity_mps: 1.0e-4
  atol_internal: 1.0e-7
  locate_spring_breakpoints: false
vehicle: {file: data/vehicles/shinkansen_reference.yaml}
track: {}
excitation:
  sine: {axis: y, frequency_hz: 1.0, amplitude_mm: 30, cycles: 5, start_s: 0.0}
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
train:
  cars: 16
