# The commit the program is built from, baked in at configure time ("unknown" without git).
set(QUAKERAIL_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE git_rc
                  OUTPUT_VARIABLE git_out OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_rc EQUAL 0 AND git_out)
    set(QUAKERAIL_GIT_COMMIT "${git_out}")
  endif()
endif()
set(quakerail_build_type "${CMAKE_BUILD_TYPE}")
if(NOT quakerail_build_type)
  set(quakerail_build_type "unknown")
endif()

add_executable(quakerail
  main.cpp
  build_info.cpp
  run_support.cpp
  run_command.cpp
  check_command.cpp
  sweep_command.cpp
  plot_command.cpp
  compare_command.cpp
  geometry_command.cpp
  motion_command.cpp)
target_compile_definitions(quakerail PRIVATE
  QUAKERAIL_VERSION="${PROJECT_VERSION}")
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "QUAKERAIL_GIT_COMMIT=\"${QUAKERAIL_GIT_COMMIT}\";QUAKERAIL_BUILD_TYPE=\"${quakerail_build_type}\"")
target_link_libraries(quakerail PRIVATE quakerail_io quakerail_study quakerail_compare quakerail_contact quakerail_excitation CLI11::CLI11 fmt::fmt quakerail_warnings)
