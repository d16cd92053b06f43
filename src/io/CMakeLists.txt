include(schema.cmake)

add_library(quakerail_io STATIC
  case_schema.cpp
  case_loader.cpp
  channels.cpp
  output_options.cpp
  provenance.cpp
  run_output.cpp
  vtk_writer.cpp)
add_library(quakerail::io ALIAS quakerail_io)
target_link_libraries(quakerail_io
  PUBLIC quakerail_schema quakerail_solve quakerail_railway nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt OpenSSL::Crypto
  PRIVATE quakerail_warnings)
