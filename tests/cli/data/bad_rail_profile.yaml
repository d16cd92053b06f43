case:
  name: railway
time:
  end_s: 1.0
vehicle: {}
contact:
  rail_profile: ../../contact/data/bad_loop_guard.dat
