# Countermeasures against the post-derailment deviation (docs/countermeasures.md): the reference
# single car and the same derailing input in every case of this folder, differing only in the
# device (none, guard, l_guide, stopper). Input: five periods of a 2 Hz / 80 mm lateral sine of the
# viaduct (1.29 g), which derails the car by flange climb at 0.45 s and throws it sideways (without
# a device the wheelsets reach 0.32 m from the track centre line at 1.08 s and come to rest 0.21 m
# off it, wheels on the slab). The flagship 0.5 Hz / 520 mm input derails by rocking and tips the
# car over the rail instead; docs/countermeasures.md reports the devices on both.
# Device dimensions are assumed (labelled below; docs/countermeasures.md gives the reasoning and
# the published facts, docs/reference_data.md "Countermeasures in service"). Frames: track parts in
# the section frame (origin on the slab top at the track centre line; rail top at z = 0.204 m),
# vehicle parts in their body's frame (wheelset: origin on the axle, rail top at z = -0.43 m;
# bogie: origin at its centre of mass, rail top at z = -0.51 m).
# Outcome: summary.json post_derailment (max_lateral_deviation_m, device forces, rails).
# This case: the L-guide on fasteners that can break, with the rail overturning prevention
# device. Measured (2026-12-23, build e1e6535): derails at 0.463 s, no clip breaks (the brackets
# take up to 1.0 MN over the car), rails within 2.7 deg, wheelsets 0.135 m from the centre line;
# 14.3 s of CPU (2026-12-23, b03a9f2).
case:
  name: countermeasure_l_guide_overturning_device
  description: "single car, 2 Hz / 80 mm lateral sine (derails, thrown sideways), 5 s; device: L-shaped vehicle guide on every axle box, fasteners that can break, and the rail overturning prevention device (JR East combination)"
time:
  end_s: 5.0
  output_dt_s: 0.01
solver:
  scheme: imex
  rtol: 1.0e-4
  atol_position_m: 1.0e-6
  atol_velocity_mps: 1.0e-4
  atol_internal: 1.0e-7
vehicle: {file: ../data/vehicles/shinkansen_reference.yaml}
# Fasteners that can break (per fastener, both clips; assumed, docs/countermeasures.md): 200 kN
# lateral, 120 kN uplift; and the rail overturning prevention device: two brackets per rail
# piece on both sides of the rail, 2 mm from the web at 0.09 m above the foot (assumed).
track:
  fastener_strength_N: [0, 200000, 120000]
  overturning_device: {count: 2, gap_m: 0.002, height_m: 0.09}
excitation:
  sine: {axis: y, frequency_hz: 2.0, amplitude_mm: 80, cycles: 5, start_s: 0.0}
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
parts:
  vehicle:
    # A 30 mm plate hanging from the axle box outside the wheel (every wheelset, both sides):
    # inner face at |y| = 0.90 m, 0.11 m outside the rail head's field side (|y| = 0.79 m), bottom
    # 30 mm above the rail top, 0.30 m long; all assumed. Once the wheel has dropped, the plate
    # reaches below the rail top and catches the head.
    - name: l_guide
      body: wheelset
      centre_m: [0, 0.915, -0.275]
      half_size_m: [0.15, 0.015, 0.125]
      sample_spacing_m: 0.03
      mirror_y: true
