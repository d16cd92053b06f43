# Derailment fragility of the reference single car on the prescribed viaduct (issue 19): 20
# synthetic spectrum-compatible lateral records (cases/data/ground_motions/synthetic/,
# `quakerail synth` seeds 1-20 on the assumed target_broadband.csv, 15 s each; how in
# cases/data/ground_motions/README.md), each scaled to 6 PGA levels: 120 runs (a multiple-stripe
# analysis, docs/studies.md "Suites of records and derailment fragility"); one fragility curve with
# the section moved by the record (`prescribed`) and one on the responding viaduct of
# single_car_viaduct_elcentro.yaml (T 0.5 s, 5 %, 500 t, Clough k_h 0.5; the record is the ground
# motion at its base): 240 runs.
#
#   build/quakerail sweep cases/studies/fragility_single_car.yaml -o out/fragility -j 2
#   build/quakerail plot out/fragility
#
# Results (fitted median, beta, their intervals, run time) in docs/results.md "Derailment fragility".
study:
  name: fragility_single_car
  description: reference single car, 20 synthetic records x 6 PGA levels, lateral only, prescribed section and responding viaduct
base_case: ../single_car_elcentro.yaml
suite:
  records:
    - {name: syn1, file: ../data/ground_motions/synthetic/synthetic_seed1.csv}
    - {name: syn2, file: ../data/ground_motions/synthetic/synthetic_seed2.csv}
    - {name: syn3, file: ../data/ground_motions/synthetic/synthetic_seed3.csv}
    - {name: syn4, file: ../data/ground_motions/synthetic/synthetic_seed4.csv}
    - {name: syn5, file: ../data/ground_motions/synthetic/synthetic_seed5.csv}
    - {name: syn6, file: ../data/ground_motions/synthetic/synthetic_seed6.csv}
    - {name: syn7, file: ../data/ground_motions/synthetic/synthetic_seed7.csv}
    - {name: syn8, file: ../data/ground_motions/synthetic/synthetic_seed8.csv}
    - {name: syn9, file: ../data/ground_motions/synthetic/synthetic_seed9.csv}
    - {name: syn10, file: ../data/ground_motions/synthetic/synthetic_seed10.csv}
    - {name: syn11, file: ../data/ground_motions/synthetic/synthetic_seed11.csv}
    - {name: syn12, file: ../data/ground_motions/synthetic/synthetic_seed12.csv}
    - {name: syn13, file: ../data/ground_motions/synthetic/synthetic_seed13.csv}
    - {name: syn14, file: ../data/ground_motions/synthetic/synthetic_seed14.csv}
    - {name: syn15, file: ../data/ground_motions/synthetic/synthetic_seed15.csv}
    - {name: syn16, file: ../data/ground_motions/synthetic/synthetic_seed16.csv}
    - {name: syn17, file: ../data/ground_motions/synthetic/synthetic_seed17.csv}
    - {name: syn18, file: ../data/ground_motions/synthetic/synthetic_seed18.csv}
    - {name: syn19, file: ../data/ground_motions/synthetic/synthetic_seed19.csv}
    - {name: syn20, file: ../data/ground_motions/synthetic/synthetic_seed20.csv}
  measure: pga
  levels: [10, 11.5, 13, 14.5, 16, 18]
  bootstrap: 1000
excitation_cases:
  prescribed: []
  viaduct_clough_T0p5s: ["viaduct_response.lateral.period_s=0.5", "viaduct_response.lateral.damping_ratio=0.05",
                         "viaduct_response.lateral.mass_kg=5.0e5", "viaduct_response.lateral.law=clough",
                         "viaduct_response.lateral.yield_seismic_coefficient=0.5",
                         "viaduct_response.lateral.post_yield_stiffness_ratio=0.05"]
duration:
  free_s: 2
