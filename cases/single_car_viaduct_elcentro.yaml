# The reference car on a responding viaduct under the El Centro 1940 record (issue 19).
#
# Same car, track and input as cases/single_car_elcentro.yaml (El Centro Array #9 N-S x3
# laterally, PGA 0.84 g, and the Chopra N-S digitisation x2 as a stand-in vertical component;
# see that file), but the section under the car is no longer moved by the record: the record is
# the ground motion at the base of an equivalent single-degree-of-freedom viaduct (lateral only,
# docs/viaduct_response.md), and the car stands on its deck. Viaduct numbers are assumed
# (docs/viaduct_response.md, "Defaults"): equivalent period 0.5 s, 5 % damping, 500 t per car
# section, Clough (peak-oriented) restoring force yielding at k_h = 0.5 with 5 % post-yield
# stiffness; the vehicle's forces act on the deck (interaction on).
# Expect (measured with quakerail, rtol 1e-4, 2026-12-23, build e1e6535): no derailment in 15 s.
# The deck yields both ways (ductility demand 4.2, u from -87 to +130 mm, peak restoring force
# 2.84 MN); the car rocks much harder than on the prescribed section: wheel lift up to 66 mm
# (10.6 mm in single_car_elcentro.yaml), carbody roll 0.114 rad, |dy_rel| below 11 mm
# (docs/viaduct_response.md).
case:
  name: single_car_viaduct_elcentro
  description: single car on a responding viaduct (T 0.5 s, 5 %, 500 t, Clough k_h 0.5), El Centro 1940 N-S x3 at its base + stand-in vertical x2, 15 s
time:
  end_s: 15.0
  output_dt_s: 0.01
solver:
  scheme: imex
  rtol: 1.0e-4
  atol_position_m: 1.0e-6
  atol_velocity_mps: 1.0e-4
  atol_internal: 1.0e-7
vehicle: {file: data/vehicles/shinkansen_reference.yaml}
track: {}
excitation:
  records:
    - {file: data/ground_motions/RSN6_IMPVALL.I_I-ELC180.AT2, axis: y, scale: 3.0}
    - {file: data/ground_motions/elcentro1940_NS_chopra_g_dt0.02.csv, unit: g, axis: z, scale: 2.0}
viaduct_response:
  lateral:
    period_s: 0.5
    damping_ratio: 0.05
    mass_kg: 5.0e5
    law: clough
    yield_seismic_coefficient: 0.5
    post_yield_stiffness_ratio: 0.05
  interaction: true
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
