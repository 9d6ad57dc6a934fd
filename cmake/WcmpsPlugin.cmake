# wcmps_add_plugin(NAME SOURCES...): a model plugin as a CMake MODULE library, loaded at run
# time through dlopen exactly like a user's plugin. It links the shared core, never a copy of it.
function(wcmps_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE wcmps::core wcmps_warnings)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${WCMPS_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS ${name} LIBRARY DESTINATION ${WCMPS_PLUGIN_SUBDIR})
  set_property(GLOBAL APPEND PROPERTY WCMPS_BUILTIN_PLUGINS ${name})
endfunction()
