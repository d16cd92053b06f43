# quakerail::schema: declarative case-file schema (validation, --set overrides, typed access, docs).
add_library(quakerail_schema STATIC ${CMAKE_CURRENT_LIST_DIR}/schema.cpp ${CMAKE_CURRENT_LIST_DIR}/document.cpp)
add_library(quakerail::schema ALIAS quakerail_schema)
target_link_libraries(quakerail_schema
  PUBLIC quakerail_common yaml-cpp Eigen3::Eigen
  PRIVATE quakerail_warnings)
