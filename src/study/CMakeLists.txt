# quakerail::study: study files, derailment-limit search, sweeps (threads and MPI), runs.jsonl.
add_library(quakerail_study STATIC
  limit_search.cpp
  study_schema.cpp
  study_file.cpp
  run_record.cpp
  run_log.cpp
  progress.cpp
  sweep.cpp
  sweep_mpi.cpp
  plot_scripts.cpp
  fragility.cpp
  suite_outputs.cpp)
add_library(quakerail::study ALIAS quakerail_study)
target_include_directories(quakerail_study PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(quakerail_study
  PUBLIC quakerail_io
  PRIVATE quakerail_excitation fmt::fmt Threads::Threads quakerail_warnings)

# The figure scripts are found through quakerail::share_dir() (a `--scripts DIR` option overrides it).

# MPI is optional: without it `quakerail sweep` runs on local threads only.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(quakerail_study PRIVATE MPI::MPI_CXX)
  target_compile_definitions(quakerail_study PRIVATE QUAKERAIL_HAVE_MPI=1)
  message(STATUS "quakerail: sweeps with MPI (MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "quakerail: MPI not found, sweeps run on local threads only")
endif()
