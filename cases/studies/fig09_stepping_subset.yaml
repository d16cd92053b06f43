# The seed paper's own limit procedure on part of the single-car diagram (issue 14): step the
# amplitude up by 5 mm from 5 mm until the first derailing run; the limit is the last amplitude
# before it. Same base case, input and lateral criterion as fig09_single_car.yaml (which
# bisects), at the frequencies where non-monotone windows were seen or where the two criteria
# of fig09 disagree. Results beside the bisection's in docs/results.md.
study:
  name: fig09_stepping_subset
  description: single-car limit by stepping (the paper's procedure), 0.5-1.0 and 1.3 Hz, lateral 70 mm
base_case: ../single_car_sine_0p5Hz_520mm.yaml
frequencies_hz: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.3]
amplitude:
  from_mm: 5
  to_mm: 1500
  resolution_mm: 5
  method: stepping
  check_steps: 0
excitation_cases:
  lateral_70mm: []
duration:
  periods: 5
  free_s: 5
criteria: [any]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
