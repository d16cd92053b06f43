# Demo of a suite study and derailment fragility: the reference single car under three synthetic
# spectrum-compatible lateral records (cases/data/ground_motions/synthetic/, `quakerail synth`
# seeds 1-3 on target_broadband.csv, 15 s each), each scaled to three PGA levels: 9 runs of up to
# 17 s simulated time (53 s wall in all with -j 2). A demo of the machinery, not a fragility estimate:
# three records are far too few (the issue asks for >= 20 records at >= 6 levels).
#
#   build/quakerail sweep cases/studies/fragility_demo_single_car.yaml -o out/fragility_demo -j 2
#   build/quakerail plot out/fragility_demo
#
# Expect (measured 2026-12-18, docs/studies.md "Suites of records and derailment fragility"): all
# safe at 8 and 12 m/s^2, all three derail (lateral_70mm) at 16 m/s^2; the fit is flagged
# `separated` (beta not identified), median between 12 and 16 m/s^2.
study:
  name: fragility_demo_single_car
  description: reference single car, 3 synthetic records x 3 PGA levels, lateral only
base_case: ../single_car_elcentro.yaml
suite:
  records:
    - {name: syn1, file: ../data/ground_motions/synthetic/synthetic_seed1.csv}
    - {name: syn2, file: ../data/ground_motions/synthetic/synthetic_seed2.csv}
    - {name: syn3, file: ../data/ground_motions/synthetic/synthetic_seed3.csv}
  measure: pga
  levels: [8, 12, 16]
  bootstrap: 500
duration:
  free_s: 2
