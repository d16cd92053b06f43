# A study whose second excitation case overrides a key the case file does not have (a typo):
# `quakerail check` reports it at this file's line, before any run.
study:
  name: bad_study
base_case: ../../../cases/single_car_sine_2Hz.yaml
frequencies_hz: {from: 1.0, step: 0.5, to: 2.0}
amplitude: {from_mm: 10, to_mm: 100, resolution_mm: 10}
excitation_cases:
  good: []
  typo: ["derailment.lateral_limt_mm=50"]
