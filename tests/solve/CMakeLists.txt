quakerail_add_test(test_solve
  SOURCES test_oscillator.cpp test_rigid_body.cpp test_events.cpp test_equilibrium_jacobian.cpp test_coupler.cpp test_intercar.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS quakerail_solve)

# The central difference's stable-step estimate on the real vehicles (case files, real contact).
quakerail_add_test(test_stable_step
  SOURCES test_stable_step.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS quakerail_io quakerail_solve)
