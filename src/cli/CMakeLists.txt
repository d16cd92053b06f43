# The commit the program is built from, read at every build (a configure-time value went stale
# with every commit after the configure), written to a generated header.
find_package(Git QUIET)
set(git_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp)
add_custom_target(quakerail_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_commit_header}
          "-DGIT=${GIT_EXECUTABLE}" -P ${PROJECT_SOURCE_DIR}/cmake/write_git_commit.cmake
  BYPRODUCTS ${git_commit_header}
  COMMENT "Reading the git commit")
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
  "QUAKERAIL_BUILD_TYPE=\"${quakerail_build_type}\"")
add_dependencies(quakerail quakerail_git_commit)
target_include_directories(quakerail PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(quakerail PRIVATE quakerail_io quakerail_study quakerail_compare quakerail_contact quakerail_excitation CLI11::CLI11 fmt::fmt quakerail_warnings)
