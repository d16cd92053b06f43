# quakerail::railway — the railway level: vehicle and track parameters, the car builder that expands
# them into the generic Model, and the case-file schemas and readers for vehicle, track, excitation.
add_library(quakerail_railway STATIC
  car_builder.cpp
  input_schema.cpp
  input_reader.cpp
  contact_setup.cpp
  part_setup.cpp
  train_builder.cpp
  viaduct_response.cpp)
add_library(quakerail::railway ALIAS quakerail_railway)
target_link_libraries(quakerail_railway
  PUBLIC quakerail_model quakerail_excitation quakerail_schema
  PRIVATE quakerail_warnings)
