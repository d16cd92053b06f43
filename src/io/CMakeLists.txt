include(schema.cmake)
find_package(ZLIB REQUIRED)  # VTK XML binary output (vtk_xml.cpp)

add_library(quakerail_io STATIC
  case_schema.cpp
  case_loader.cpp
  mesh_file.cpp
  parts_input.cpp
  post_derailment.cpp
  channels.cpp
  checkpoint.cpp
  output_options.cpp
  hdf5_writer.cpp
  provenance.cpp
  run_output.cpp
  vtk_writer.cpp
  vtk_xml.cpp)
add_library(quakerail::io ALIAS quakerail_io)
target_link_libraries(quakerail_io
  PUBLIC quakerail_schema quakerail_solve quakerail_railway nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt OpenSSL::Crypto assimp::assimp PkgConfig::HDF5_SERIAL ZLIB::ZLIB
  PRIVATE quakerail_warnings)
# HDF5 from Debian's libhdf5-dev, the serial build (the default hdf5.pc points at the MPI one).
set_source_files_properties(hdf5_writer.cpp PROPERTIES COMPILE_DEFINITIONS "QUAKERAIL_VERSION_STRING=\"${PROJECT_VERSION}\"")
