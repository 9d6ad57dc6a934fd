# Built-in models, each a MODULE plugin loaded at run time exactly like a user's, built by the
# same wcmps_add_plugin (cmake/wcmps_add_plugin.cmake) that builds a user's plugin out of tree;
# they go to lib/wcmps/plugins of the build and install trees, where the driver finds them.
function(wcmps_builtin_plugin name)
  wcmps_add_plugin(${name} ${ARGN} OUTPUT_DIRECTORY ${WCMPS_PLUGIN_OUTPUT_DIR} INSTALL_DESTINATION ${WCMPS_PLUGIN_SUBDIR})
  set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")  # lib/wcmps/plugins -> lib
  set_property(GLOBAL APPEND PROPERTY WCMPS_BUILTIN_PLUGINS ${name})
endfunction()

file(GLOB WCMPS_PLUGIN_KIND_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(kind_dir ${WCMPS_PLUGIN_KIND_DIRS})
  if(IS_DIRECTORY ${kind_dir})
    file(GLOB plugin_dirs LIST_DIRECTORIES true ${kind_dir}/*)
    foreach(plugin_dir ${plugin_dirs})
      if(EXISTS ${plugin_dir}/CMakeLists.txt)
        add_subdirectory(${plugin_dir})
      endif()
    endforeach()
  endif()
endforeach()

# `cmake --build . --target wcmps_plugins` builds every built-in plugin (what `make run` needs
# besides the driver, without the test suite).
get_property(WCMPS_BUILTIN_PLUGIN_TARGETS GLOBAL PROPERTY WCMPS_BUILTIN_PLUGINS)
add_custom_target(wcmps_plugins DEPENDS ${WCMPS_BUILTIN_PLUGIN_TARGETS})
