# The effective-pressure models of Sec. 3.2.1 (static, smoothed dynamic, submerged static,
# submerged dynamic), one file each, registered by one plugin. The granular surface finder
# (Eq. h_i), which only these models use, is a static library of its own so that the unit tests
# can test it directly.
add_library(wcmps_granular_surface STATIC granular_surface.cpp)
target_link_libraries(wcmps_granular_surface PUBLIC wcmps::core PRIVATE wcmps_warnings)
target_include_directories(wcmps_granular_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(wcmps_granular_surface PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
wcmps_builtin_plugin(wcmps_effective_pressure
  plugin.cpp
  static.cpp
  smoothed_dynamic.cpp
  submerged_static.cpp
  submerged_dynamic.cpp)
target_link_libraries(wcmps_effective_pressure PRIVATE wcmps_granular_surface)
