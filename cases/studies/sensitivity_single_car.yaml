# Sensitivity of the single-car derailment limit to the parameters that are least certain
# (issue 14): carbody CG height +-0.1 m, anti-roll bar 0 and x2, carbody-bogie lateral stopper
# gap +-10 mm (the progressive table shifted), stopper damping 0, and wheel/rail friction 0.25 /
# 0.35, each against the reference car (cases/data/vehicles/shinkansen_reference.yaml) at 0.5 and
# 1.0 Hz. Same input as fig09 (five periods of a co-moving lateral sine + 5 s), either criterion,
# limit to 5 mm by bisection; the variants' searches start from the reference's limit.
# The quasi-static overturning threshold of each variant: scripts/overturning_threshold.py.
# Results: docs/results.md, "Sensitivity".
study:
  name: sensitivity_single_car
  description: single-car limit at 0.5 and 1.0 Hz for the uncertain parameters of the reference car
base_case: ../single_car_sine_0p5Hz_520mm.yaml
frequencies_hz: {from: 0.5, step: 0.5, to: 1.0}
amplitude:
  from_mm: 5
  to_mm: 1500
  resolution_mm: 5
  method: bisection
  guess_from: reference
excitation_cases:
  reference: []
  cg_minus_0.1m: ["vehicle.geometry.carbody_cg_height_m=1.42"]
  cg_plus_0.1m: ["vehicle.geometry.carbody_cg_height_m=1.62"]
  anti_roll_0: ["vehicle.secondary.anti_roll_Nm_per_rad=0"]
  anti_roll_x2: ["vehicle.secondary.anti_roll_Nm_per_rad=2e6"]
  gap_minus_10mm: ["vehicle.stoppers.carbody_bogie_lateral_stroke_m=[0.010, 0.016, 0.022, 0.028, 0.034, 0.038]"]
  gap_plus_10mm: ["vehicle.stoppers.carbody_bogie_lateral_stroke_m=[0.030, 0.036, 0.042, 0.048, 0.054, 0.058]"]
  stopper_damping_0: ["vehicle.stoppers.carbody_bogie_lateral_damping_Ns_per_m=0", "vehicle.stoppers.axle_box_lateral_damping_Ns_per_m=0", "vehicle.stoppers.secondary_vertical_damping_Ns_per_m=0"]
  mu_0.25: ["contact.friction_coefficient=0.25"]
  mu_0.35: ["contact.friction_coefficient=0.35"]
duration:
  periods: 5
  free_s: 5
criteria: [any]
stop_at_derailment: true
stop_at_derailment_key: derailment.stop_at_first
