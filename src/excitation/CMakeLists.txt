# quakerail::excitation — ground-motion records (PEER AT2, CSV), integration with baseline
# correction, and the motion tables that prescribe the bridge motion.
add_library(quakerail_excitation STATIC
  text_scan.cpp
  ground_motion_record.cpp
  peer_at2_reader.cpp
  csv_reader.cpp
  motion_table.cpp
  record_processing.cpp
  ground_motion3.cpp
  intensity_measures.cpp
  synthetic_record.cpp)
add_library(quakerail::excitation ALIAS quakerail_excitation)
target_include_directories(quakerail_excitation PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(quakerail_excitation
  PUBLIC quakerail_common
  PRIVATE fmt::fmt quakerail_warnings)
