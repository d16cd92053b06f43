include(schema.cmake)

add_library(quakerail_io STATIC
  case_schema.cpp
  case_loader.cpp
  mesh_file.cpp
  parts_input.cpp
  post_derailment.cpp
  provenance.cpp
  run_output.cpp
  vtk_writer.cpp)
add_library(quakerail::io ALIAS quakerail_io)
target_link_libraries(quakerail_io
  PUBLIC quakerail_schema quakerail_solve quakerail_railway nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt OpenSSL::Crypto assimp::assimp
  PRIVATE quakerail_warnings)
