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
# This case: the L-guide on fasteners that can break. Measured (2026-12-23, build e1e6535):
# derails at 0.446 s, the guides' pull breaks 12 of the 48 clips from 0.484 s, the rails tip up
# to 43 deg, the wheelsets go 0.235 m from the centre line (0.120 m on unbreakable fasteners);
# 14.0 s of CPU (2026-12-23, b03a9f2).
case:
  name: countermeasure_l_guide_breakable_fasteners
  description: "single car, 2 Hz / 80 mm lateral sine (derails, thrown sideways), 5 s; device: L-shaped vehicle guide on every axle box, on fasteners that can break (no overturning prevention device)"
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
# lateral, 120 kN uplift. A broken clip leaves the rail bearing on its pad with friction 0.5.
track:
  fastener_strength_N: [0, 200000, 120000]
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
