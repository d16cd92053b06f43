add_library(quakerail_model STATIC
  model.cpp
  motion.cpp
  kinematics.cpp
  elements.cpp
  equations_of_motion.cpp
  events.cpp
  hysteresis.cpp
  couplers.cpp
  wheel_contacts.cpp
  part_contacts.cpp)
add_library(quakerail::model ALIAS quakerail_model)
target_link_libraries(quakerail_model PUBLIC quakerail_common quakerail_excitation quakerail_contact PRIVATE quakerail_warnings)
