file(GLOB WCMPS_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wcmps ${WCMPS_DRIVER_SOURCES})
add_executable(wcmps::wcmps ALIAS wcmps)
target_link_libraries(wcmps PRIVATE wcmps::core wcmps_warnings)
# Find libwcmps_core.so next to the executable's install tree: bin/../lib.
set_target_properties(wcmps PROPERTIES INSTALL_RPATH "$ORIGIN/../lib" BUILD_RPATH "${PROJECT_BINARY_DIR}/lib"
  EXPORT_NAME wcmps)
install(TARGETS wcmps EXPORT wcmpsTargets RUNTIME DESTINATION bin)
# `wcmps sweep` draws pareto.png with scripts/sweep_pareto.py: installed beside the program
# (share/wcmps/scripts), found in the source tree from a build tree.
target_compile_definitions(wcmps PRIVATE WCMPS_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/sweep_pareto.py DESTINATION share/wcmps/scripts)
