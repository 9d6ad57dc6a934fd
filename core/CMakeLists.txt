# The core: particles, cell grid, MPS operators, time stepping, scene reading, plugin registry
# and loader, output. A SHARED library: the driver and every plugin link the same copy, so there is
# exactly one model registry in a process.
file(GLOB_RECURSE WCMPS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wcmps_core SHARED ${WCMPS_CORE_SOURCES})
add_library(wcmps::core ALIAS wcmps_core)
target_include_directories(wcmps_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(wcmps_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX
  PRIVATE wcmps_warnings ${CMAKE_DL_LIBS})
# The version and the commit only where they are read: a re-configure after a commit (any edit of
# a CMakeLists.txt) then rebuilds one file, not the whole core.
set_source_files_properties(src/base/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "WCMPS_VERSION=\"${PROJECT_VERSION}\";WCMPS_GIT_REVISION=\"${WCMPS_GIT_REVISION}\"")
target_compile_definitions(wcmps_core PRIVATE
  WCMPS_PLUGIN_SUBDIR="${WCMPS_PLUGIN_SUBDIR}"
  WCMPS_GRANULAR_PASSES=$<BOOL:${WCMPS_GRANULAR_PASSES}>)
set_target_properties(wcmps_core PROPERTIES OUTPUT_NAME wcmps_core VERSION ${PROJECT_VERSION} EXPORT_NAME core)
install(TARGETS wcmps_core EXPORT wcmpsTargets LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
