cmake_minimum_required(VERSION 3.25)
project(quakerail VERSION 0.1.0 LANGUAGES CXX)

# Release by default: this is a simulator, a Debug build is for debugging only.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUAKERAIL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QUAKERAIL_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(QUAKERAIL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(QUAKERAIL_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
# Sanitizers for every project target, e.g. "address,undefined" (scripts/ci_sanitize.sh, build-asan).
set(QUAKERAIL_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for all targets (empty: none)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(QUAKERAIL_SANITIZE)
  # Applied globally so tests, the program and the libraries are all instrumented; UBSan findings
  # abort instead of printing and going on (a finding fails the test).
  add_compile_options(-fsanitize=${QUAKERAIL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${QUAKERAIL_SANITIZE})
  message(STATUS "quakerail: sanitizers ${QUAKERAIL_SANITIZE}")
endif()
# The program lands at build/quakerail.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Dependencies, all from Debian 12 packages (scripts/setup.sh installs them).
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS arkode nvecserial sunmatrixsparse sunlinsolklu sunlinsoldense sunmatrixdense)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3.13 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of the input files (provenance)
find_package(assimp 5.2 REQUIRED)  # vehicle parts from STL/OBJ mesh files
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5_SERIAL REQUIRED IMPORTED_TARGET hdf5-serial)  # timeseries.h5 (libhdf5-dev)

# Compiler warnings for every project target.
add_library(quakerail_warnings INTERFACE)
target_compile_options(quakerail_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
# GCC 12 reports false -Wrestrict warnings inside std::string at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(quakerail_warnings INTERFACE -Wno-restrict)
endif()
if(QUAKERAIL_WARNINGS_AS_ERRORS)
  target_compile_options(quakerail_warnings INTERFACE -Werror)
endif()

# Path to the shared reference data that sits beside the checkout (profiles, ground motions).
set(QUAKERAIL_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared reference folder")
set(QUAKERAIL_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

add_subdirectory(src)

# Shared files (figure scripts, bundled cases and data), found by the program relative to itself
# (quakerail::share_dir()): in the build tree through links to the source tree, installed under
# <prefix>/share/quakerail. `cmake --install build --prefix DIR` gives DIR/bin/quakerail.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/quakerail)
foreach(d scripts cases)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${d} ${CMAKE_BINARY_DIR}/share/quakerail/${d} SYMBOLIC)
endforeach()
include(GNUInstallDirs)
install(TARGETS quakerail RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scripts/plot DESTINATION ${CMAKE_INSTALL_DATADIR}/quakerail/scripts
        PATTERN __pycache__ EXCLUDE)
install(FILES scripts/plot_work_precision.py scripts/study_report.py scripts/overturning_threshold.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/quakerail/scripts)
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/quakerail/cases)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(QUAKERAIL_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  add_subdirectory(tests)
endif()

if(QUAKERAIL_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(benchmarks)
endif()

if(QUAKERAIL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QUAKERAIL_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(fuzz)
endif()
