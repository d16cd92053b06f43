# Derailment limits of the three-car train for the four excitation cases of the seed paper
# (Fig. 13; ratios in Fig. 14): the single car, all three cars in phase, car 1 (lead) only and
# car 2 (middle) only; 0.5-2.0 Hz in 0.1 Hz steps, 5 mm resolution, five periods + 5 s; the sine
# is tapered over its first and last period in every case.
study:
  name: fig13_three_car
  description: three-car derailment limits for four excitation cases, 0.5-2.0 Hz (seed paper Fig. 13)
base_case: ../three_car_in_phase_1Hz.yaml
# One start for all four cases: a co-moving start cannot be used when only one car is excited.
overrides: ["excitation.sine.start=tapered"]
frequencies_hz: {from: 0.5, step: 0.1, to: 2.0}
# The three-car cases start their search from the single car's limit at the same frequency
# (the single car's own searches run first, bracketed by the whole range).
amplitude:
  from_mm: 5
  to_mm: 1000
  resolution_mm: 5
  method: bisection
  guess_from: single_car
# The trains run with the central difference at its stable step, the single car with ImEx: on
# the runs near the limit that a search evaluates, the central difference is the faster scheme
# for three cars and ImEx for one car (docs/results.md, benchmarks/README.md). Both schemes give
# the same limits (docs/results.md); `--set 'excitation_cases={...}'` switches them.
excitation_cases:
  single_car: ["train.cars=1"]
  in_phase: ["solver.scheme=cd"]
  car1_only: ["train.excited_cars=[1]", "solver.scheme=cd"]
  car2_only: ["train.excited_cars=[2]", "solver.scheme=cd"]
duration:
  periods: 5
  free_s: 5
# The paper's criterion (+-70 mm relative lateral wheel/rail displacement) is the first one a
# derailing wheel reaches; `any` lets each run end there (stop_at_derailment).
criteria: [any]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
