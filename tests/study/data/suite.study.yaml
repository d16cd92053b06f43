# Small real suite for the tests: the single car under two 1.2-s synthetic records
# (suite/rec_a.csv, rec_b.csv, from `quakerail synth`, seeds 11 and 12; b with a as its vertical
# component), each scaled to one PGA level: 2 runs of 1.4 s simulated time (kept this small so the
# CTest, which runs the suite six times, stays short). Checks that -j, MPI, resume and shards give identical
# fragility outputs, not the physics.
study:
  name: suite_test
  description: two short synthetic records x one PGA level, single car
base_case: ../../../cases/single_car_elcentro.yaml
overrides: ["time.output_dt_s=0.1"]
suite:
  records:
    - {name: a, file: suite/rec_a.csv}
    - {name: b, file: suite/rec_b.csv, also: [{file: suite/rec_a.csv, axis: z}]}
  measure: pga
  levels: [3]
  bootstrap: 50
duration:
  free_s: 0.2
