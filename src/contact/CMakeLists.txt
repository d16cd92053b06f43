# quakerail::contact — profiles (readers, smooth curves, S1002), rigid contact geometry and
# equivalent conicity, Embree broad phase, penalty/friction contact forces and their Jacobian.
add_library(quakerail_contact STATIC
  profile_curve.cpp
  profile_io.cpp
  s1002.cpp
  wheel_measures.cpp
  rigid_geometry.cpp
  conicity.cpp
  contact_law.cpp
  contact_target.cpp
  wheel_contact_model.cpp
  wheel_contact_eval.cpp
  wheel_contact_jacobian.cpp
  contact_kinematics.cpp
  part_shapes.cpp
  part_contact.cpp)
add_library(quakerail::contact ALIAS quakerail_contact)
target_include_directories(quakerail_contact PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(quakerail_contact
  PUBLIC quakerail_common embree Eigen3::Eigen
  PRIVATE quakerail_warnings)
