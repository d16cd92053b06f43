# Derailment-limit diagram of the single car (seed paper Fig. 9): five periods of a lateral sine,
# 0.3-3.0 Hz in 0.1 Hz steps, amplitude limit to 5 mm by bisection; duration 5 periods + 5 s.
# Both criteria of the paper, each as its own "excitation case" of the same base case:
#   lateral_70mm    relative lateral wheel/rail displacement reaches +-70 mm (the paper's criterion)
#   wheel_fall_off  a wheel 50 mm below its rail (the lateral criterion switched off), i.e. the
#                   wheel has left the rail
# Every run ends at its first counted criterion (stop_at_derailment), which saves the
# post-derailment part of the run. Results, figures and wall time: docs/results.md.
study:
  name: fig09_single_car
  description: single-car derailment limit, 0.3-3.0 Hz, 5 mm resolution, both criteria (seed paper Fig. 9)
base_case: ../single_car_sine_0p5Hz_520mm.yaml
frequencies_hz: {from: 0.3, step: 0.1, to: 3.0}
# The fall-off searches start from the 70-mm limit at the same frequency (equal from 1.0 Hz up).
amplitude:
  from_mm: 5
  to_mm: 1500
  resolution_mm: 5
  method: bisection
  guess_from: lateral_70mm
excitation_cases:
  lateral_70mm: []
  wheel_fall_off: ["derailment.lateral_limit_mm=1000000"]
duration:
  periods: 5
  free_s: 5
criteria: [any]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
