# The small real study of two_body.study.yaml searched by bisection, the stiff-secondary case
# starting from the base case's limit at each frequency (amplitude.guess_from): for the -j 1 /
# -j 2 / mpirun -n 2 identity of a sweep whose tasks wait for their guess.
study:
  name: two_body_stopper_limit_guessed
  description: amplitude at which the carbody-bogie stroke first reaches the +-50 mm stopper
base_case: two_body_study.yaml
frequencies_hz: [0.8, 1.4, 2.0]
amplitude:
  from_mm: 10
  to_mm: 80
  resolution_mm: 5
  method: bisection
  guess_from: base
excitation_cases:
  base: []
  stiff_secondary: ["spring_dampers.secondary_left.stiffness_N_per_m=[2.8e5, 2.8e5, 4.0e5]",
                    "spring_dampers.secondary_right.stiffness_N_per_m=[2.8e5, 2.8e5, 4.0e5]"]
frequency_key: motions.base_motion.sines[0].frequency_hz
amplitude_key: motions.base_motion.sines[0].amplitude_m
duration:
  periods: 5
  free_s: 2
  periods_key: motions.base_motion.sines[0].cycles
criteria: ["event:stopper"]
