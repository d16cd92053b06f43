# Countermeasures study (docs/countermeasures.md): for each device of cases/countermeasures/, the
# derailment-limit diagram of the reference single car (lateral sine of the viaduct, 5 periods
# then 2 s free, either criterion), 0.5-3.0 Hz. The devices are the `parts` blocks of the device
# cases, given here as overrides of the device-free base case (keep them equal to those files).
# The post-derailment deviation over frequency at amplitudes above each limit is run from the
# limits by scripts/studies/countermeasure_deviation.py (docs/countermeasures.md gives the command).
study:
  name: countermeasures
  description: derailment limit of the reference single car with each device (none, guard, L-guide, stopper), 0.5-3.0 Hz
base_case: ../countermeasures/none.yaml
frequencies_hz: {from: 0.5, step: 0.5, to: 3.0}
amplitude:
  from_mm: 5
  to_mm: 1500
  resolution_mm: 10
  method: bisection
  guess_from: none
excitation_cases:
  none: []
  guard:
    - "parts.track=[{name: guard_left, material: steel, section_yz_m: [0.5, 0.0, 0.62, 0.0, 0.62, 0.194, 0.59, 0.194, 0.59, 0.02, 0.5, 0.02]}, {name: guard_right, material: steel, section_yz_m: [-0.5, 0.0, -0.5, 0.02, -0.59, 0.02, -0.59, 0.194, -0.62, 0.194, -0.62, 0.0]}]"
  l_guide:
    - "parts.vehicle=[{name: l_guide, body: wheelset, centre_m: [0, 0.915, -0.275], half_size_m: [0.15, 0.015, 0.125], sample_spacing_m: 0.03, mirror_y: true}]"
  stopper:
    - "parts.vehicle=[{name: stopper_front, body: bogie, centre_m: [0.8, 0, -0.36], half_size_m: [0.1, 0.55, 0.1]}, {name: stopper_rear, body: bogie, centre_m: [-0.8, 0, -0.36], half_size_m: [0.1, 0.55, 0.1]}]"
duration:
  periods: 5
  free_s: 2
criteria: [any]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
