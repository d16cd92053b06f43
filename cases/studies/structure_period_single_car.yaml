# Running-safety diagram against the structure (issue 19, deliverable 5): the derailment limit of
# the reference single car over sine frequency x equivalent natural period of a responding viaduct.
# The limit is the amplitude of the GROUND motion at the viaduct's base (five periods of a lateral
# sine, co-moving start), found by bisection to 10 mm; one excitation case per viaduct period
# (linear SDOF, 5 % damping, 500 t per car section, vehicle-structure interaction on;
# docs/viaduct_response.md) and the prescribed section (no viaduct response) for comparison.
# The viaduct period is the case key viaduct_response.lateral.period_s, set per excitation case.
# Full run: 26 frequencies x 5 cases; docs/viaduct_response.md says which subset was run.
study:
  name: structure_period_single_car
  description: single-car derailment limit (ground amplitude) over frequency x viaduct period 0.3-1.0 s, prescribed section for comparison
base_case: ../single_car_sine_0p5Hz_520mm.yaml
frequencies_hz: {from: 0.5, step: 0.1, to: 3.0}
amplitude:
  from_mm: 5
  to_mm: 1500
  resolution_mm: 10
  method: bisection
excitation_cases:
  prescribed: []
  T_0p3s: ["viaduct_response.lateral.period_s=0.3"]
  T_0p5s: ["viaduct_response.lateral.period_s=0.5"]
  T_0p7s: ["viaduct_response.lateral.period_s=0.7"]
  T_1p0s: ["viaduct_response.lateral.period_s=1.0"]
duration:
  periods: 5
  free_s: 3
criteria: [lateral_70mm]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
