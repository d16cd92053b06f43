# Soak study (scripts/soak.sh, docs/reliability.md): many short single-car runs so that a
# 10-minute sweep with -j 2 loads, settles, integrates and frees a few hundred models in one
# process, while its memory is recorded. Two periods of a lateral sine at 1.0-3.0 Hz and 0.5 s of
# free response; amplitude raised in 5 mm steps from 10 mm until the car derails (runs stop at the
# first derailment). Not a derailment-limit study: the grid is coarse and the runs are short.
study:
  name: soak_single_car
  description: soak - short single-car runs, 1.0-3.0 Hz, 2 periods, 5 mm amplitude steps
base_case: ../single_car_sine_2Hz.yaml
frequencies_hz: {from: 1.0, step: 0.05, to: 3.0}
amplitude:
  from_mm: 10
  to_mm: 400
  resolution_mm: 5
  method: stepping
excitation_cases:
  single_car: []
duration:
  periods: 2
  free_s: 0.5
  periods_key: excitation.sine.cycles
criteria: [any]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
