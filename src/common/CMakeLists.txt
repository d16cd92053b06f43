add_library(quakerail_common STATIC error.cpp share_dir.cpp)
add_library(quakerail::common ALIAS quakerail_common)
target_include_directories(quakerail_common PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(quakerail_common PUBLIC Eigen3::Eigen PRIVATE quakerail_warnings)
# The shared folder relative to the installed program (share_dir.cpp), e.g. "../share/quakerail".
include(GNUInstallDirs)
file(RELATIVE_PATH quakerail_share_relative ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/quakerail)
set_source_files_properties(share_dir.cpp PROPERTIES COMPILE_DEFINITIONS "QUAKERAIL_SHARE_RELATIVE=\"${quakerail_share_relative}\"")
