# wcmps_add_plugin(<name> [SOURCES] <source>... [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>])
#
# A wcmps model plugin as a CMake MODULE library, loaded at run time through dlopen exactly like
# the built-in ones. The same function builds the built-in plugins (in the wcmps tree) and a user's
# plugin against an installed wcmps (find_package(wcmps), see docs/plugins.md). It
# - links the shared core wcmps::core (never a copy of it) and requires C++20;
# - hides every symbol but the entry point (WCMPS_PLUGIN), so plugins cannot clash;
# - refuses -ffast-math and -Ofast (std::isfinite must keep working for the NaN guards; the
#   plugin API header refuses them too, at compile time);
# - after each build, runs the wcmps driver on the plugin (`wcmps plugins --write-manifest`):
#   the driver opens it as any run would, so an API version or build fingerprint that does not
#   match the wcmps it is built against fails the build with the loader's message, and writes
#   lib<name>.manifest.json beside it: the plugin's name, version, API version, fingerprint and
#   models, from which a scene opens the plugin only when it names one of its models.
# OUTPUT_DIRECTORY defaults to the current binary folder (the built-in plugins: lib/wcmps/plugins
# of the build tree). INSTALL_DESTINATION, when given, installs the plugin and its manifest there.
function(wcmps_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES" ${ARGN})
  set(sources ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  if(NOT sources)
    message(FATAL_ERROR "wcmps_add_plugin(${name}): no source files")
  endif()
  foreach(flags_var CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE})
    string(TOUPPER "${flags_var}" flags_var)
    if("${${flags_var}}" MATCHES "-ffast-math|-Ofast")
      message(FATAL_ERROR "wcmps_add_plugin(${name}): ${flags_var} holds -ffast-math or -Ofast; wcmps plugins must "
                          "not be built with them (std::isfinite stops working and the NaN guards go blind)")
    endif()
  endforeach()
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_library(${name} MODULE ${sources})
  target_link_libraries(${name} PRIVATE wcmps::core)
  if(TARGET wcmps_warnings)
    target_link_libraries(${name} PRIVATE wcmps_warnings)
  endif()
  target_compile_features(${name} PRIVATE cxx_std_20)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  get_target_property(options ${name} COMPILE_OPTIONS)
  if(options AND "${options}" MATCHES "-ffast-math|-Ofast")
    message(FATAL_ERROR "wcmps_add_plugin(${name}): -ffast-math or -Ofast in the target's options")
  endif()
  # The manifest, by the driver of this wcmps: also the check that the loader accepts the plugin.
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND wcmps::wcmps plugins --quiet --write-manifest $<TARGET_FILE:${name}>
    COMMENT "wcmps plugin ${name}: checking it loads and writing its manifest"
    VERBATIM)
  if(TARGET wcmps)
    add_dependencies(${name} wcmps)  # in the wcmps tree: the driver is built first
  endif()
  if(ARG_INSTALL_DESTINATION)
    install(TARGETS ${name} LIBRARY DESTINATION ${ARG_INSTALL_DESTINATION})
    # The installed file differs from the built one (its RPATH): its manifest is written anew by
    # the installed driver once everything is installed (wcmps_install_manifests).
    set_property(GLOBAL APPEND PROPERTY WCMPS_INSTALLED_PLUGINS "${ARG_INSTALL_DESTINATION}/$<TARGET_FILE_NAME:${name}>")
  endif()
endfunction()

# At the end of an install: the manifest of every plugin installed by wcmps_add_plugin, written by
# the installed driver `driver` (a path relative to the install prefix) beside the installed file.
function(wcmps_install_manifests driver)
  get_property(plugins GLOBAL PROPERTY WCMPS_INSTALLED_PLUGINS)
  foreach(plugin ${plugins})
    install(CODE "
      set(root \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}\")
      execute_process(COMMAND \"\${root}/${driver}\" plugins --quiet --write-manifest \"\${root}/${plugin}\"
                      RESULT_VARIABLE rc ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR \"wcmps: the manifest of ${plugin} could not be written: \${err}\")
      endif()")
  endforeach()
endfunction()
