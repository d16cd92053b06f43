# Single car on the elevated slab track under the El Centro 1940 record, scaled 3x: heavy rocking
# with wheel lift, no derailment.
#
# One Shinkansen-class car (cases/data/vehicles/shinkansen_reference.yaml) on its rails; the bridge
# superstructure moves with the El Centro 1940 (Imperial Valley) ground motion, integrated to
# displacement with quadratic baseline correction (docs/ground_motions.md), first 15 s (the strong
# phase; the record runs to 53.7 s):
#   - lateral (y): PEER NGA-West2 RSN6 El Centro Array #9 component 180 (N-S), scale 3.0
#     (PGA 0.281 g -> 0.84 g);
#   - vertical (z): STAND-IN. No vertical El Centro record is bundled in cases/data/ground_motions/,
#     so the vertical component is Chopra's digitisation of the same N-S record at 2/3 of the
#     lateral scale (the customary V/H ratio): scale 2.0 (PGA 0.319 g -> 0.64 g). It is therefore
#     fully correlated with the lateral input; replace it with the real UP component when one is
#     added to the data folder.
# Expect (measured with quakerail, rtol 1e-4, reference car, 2026-12-23, build e1e6535): no
# derailment in 15 s. The car rocks: the left wheels lift by up to 10.6 mm and the right ones by
# 7.2 mm, |dy_rel| stays below 11 mm, carbody roll reaches 0.072 rad; no wheel touches the slab.
# (The earlier CRH6-type car lifted its wheels by up to 48 mm under the same input.)
case:
  name: single_car_elcentro
  description: single car, El Centro 1940 N-S x3 laterally (0.84 g) + the same record x2 as a stand-in vertical, 15 s; rocks with wheel lift, no derailment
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
contact: {}
derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}
