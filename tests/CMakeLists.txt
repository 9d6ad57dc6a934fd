find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# Three doctest executables, one per label, each TEST_CASE its own ctest test:
#   unit         tests/unit/: closed forms, operators, models, parsers; seconds in all
#   integration  tests/integration/: the driver, the shipped configs, plugin loading, scripts
#   validation   tests/validation/: scenes run against analytic solutions and references; minutes
# `ctest -L unit` runs one label; `make test` runs them all. The timeouts are sized per label for
# a loaded machine (a 4x load made two validation tests take over 600 s), not for an idle one.
set(WCMPS_TEST_TIMEOUT_unit 300)
set(WCMPS_TEST_TIMEOUT_integration 900)
set(WCMPS_TEST_TIMEOUT_validation 3000)

# What every test executable shares: doctest's main, the readers of the output formats, and
# where to find the sources, data, driver and plugins.
file(GLOB WCMPS_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(wcmps_test_support STATIC ${WCMPS_TEST_SUPPORT_SOURCES})
target_link_libraries(wcmps_test_support PUBLIC wcmps::core doctest::doctest PRIVATE wcmps_warnings)
# The tests of a plugin's own laws include its headers as "plugins/<kind>/<model>/<file>.hpp".
target_include_directories(wcmps_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(wcmps_test_support PUBLIC
  WCMPS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  WCMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WCMPS_BINARY_DIR="${PROJECT_BINARY_DIR}"
  WCMPS_DRIVER_EXE="$<TARGET_FILE:wcmps>"
  WCMPS_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_plugins"
  WCMPS_PLUGIN_DIR="${WCMPS_PLUGIN_OUTPUT_DIR}")

# Test plugins (deliberately broken ones for the loader's refusal tests, and good user plugins);
# they are never installed. Each is built into a folder of its own,
# WCMPS_TEST_PLUGIN_DIR/<stem>/lib<stem>.so, so that a test can name one plugin's folder as a
# plugin search folder without also loading the broken ones.
file(GLOB test_plugin_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*.cpp)
set(WCMPS_TEST_PLUGINS)
foreach(src ${test_plugin_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_library(${stem} MODULE ${src})
  target_link_libraries(${stem} PRIVATE wcmps::core wcmps_warnings)
  set_target_properties(${stem} PROPERTIES PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins/${stem})
  list(APPEND WCMPS_TEST_PLUGINS ${stem})
endforeach()
get_property(builtin_plugins GLOBAL PROPERTY WCMPS_BUILTIN_PLUGINS)

foreach(label unit integration validation)
  set(exe wcmps_${label}_tests)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_executable(${exe} ${sources})
  target_link_libraries(${exe} PRIVATE wcmps_test_support wcmps_warnings)
  if(label STREQUAL "unit")
    target_link_libraries(${exe} PRIVATE wcmps_granular_surface)  # the effective-pressure plugin's surface finder
  endif()
  set_target_properties(${exe} PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
  # The driver, every built-in plugin and the test plugins exist before any test runs.
  add_dependencies(${exe} wcmps ${builtin_plugins} ${WCMPS_TEST_PLUGINS})
  doctest_discover_tests(${exe}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS ${label} TIMEOUT ${WCMPS_TEST_TIMEOUT_${label}})
endforeach()

# The fault-forensics script (scripts/particle_history.py, any python3) on a run folder it writes.
add_test(NAME "particle history script: a particle's state and nearest neighbours per snapshot"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_particle_history.sh)
set_tests_properties("particle history script: a particle's state and nearest neighbours per snapshot" PROPERTIES
  LABELS integration TIMEOUT ${WCMPS_TEST_TIMEOUT_integration} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The validation report script (scripts/report.py, system python3 with matplotlib) on a synthetic
# run folder; exit 77 (matplotlib missing) is a skip, not a pass.
add_test(NAME "report script: plots and table from a synthetic collapse run"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_report.sh)
set_tests_properties("report script: plots and table from a synthetic collapse run" PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT ${WCMPS_TEST_TIMEOUT_integration}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The 3-D axisymmetric report (scripts/report_spread.py through scripts/report.py) on a short run
# of the lifted-tube test column that the script runs with the driver.
add_test(NAME "report script: plots and table from a 3-D axisymmetric run"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_report_spread.sh ${PROJECT_BINARY_DIR})
set_tests_properties("report script: plots and table from a 3-D axisymmetric run" PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT ${WCMPS_TEST_TIMEOUT_integration}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The plugin SDK end to end: install into a temporary prefix, build examples/custom_rheology
# against it, run its scene through plugin_paths and check the result against the law.
add_test(NAME "plugin SDK: the out-of-tree example builds against the installed wcmps and runs by the law"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_sdk_example.sh ${PROJECT_BINARY_DIR})
set_tests_properties("plugin SDK: the out-of-tree example builds against the installed wcmps and runs by the law"
  PROPERTIES LABELS integration TIMEOUT ${WCMPS_TEST_TIMEOUT_integration} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The libFuzzer targets of tests/fuzz/ are not in the suite: they need a clang tree of their own,
# instrumented whole (minutes of building on two cores, which a loaded machine made 15), so they
# have a command of their own, `make fuzz` (tests/scripts/test_fuzz.sh; docs/robustness.md, "Fuzzing").

# The sweep scripts (scripts/sweep_order.py, scripts/sweep_spread.py, any python3) on a synthetic sweep.csv.
add_test(NAME "sweep scripts: the convergence order from a list sweep, the spread of repeated runs"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_sweep_scripts.sh)
set_tests_properties("sweep scripts: the convergence order from a list sweep, the spread of repeated runs" PROPERTIES
  LABELS unit TIMEOUT ${WCMPS_TEST_TIMEOUT_unit} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The peer comparison script (scripts/peer_dam_break.py, any python3) on a DualSPHysics case and a
# wcmps run folder written by the test.
add_test(NAME "peer script: the dam break's front and gauge heights from DualSPHysics and wcmps outputs"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_peer_dam_break.sh)
set_tests_properties("peer script: the dam break's front and gauge heights from DualSPHysics and wcmps outputs"
  PROPERTIES LABELS unit TIMEOUT ${WCMPS_TEST_TIMEOUT_unit} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every script that docs/ quotes as a command parses (python3 -m py_compile, bash -n).
add_test(NAME "scripts: every Python and shell script parses"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_scripts_parse.sh)
set_tests_properties("scripts: every Python and shell script parses" PROPERTIES
  LABELS unit TIMEOUT ${WCMPS_TEST_TIMEOUT_unit} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every doctest case name is one CTest can run (no ';', where CTest cuts a name).
add_test(NAME "test names: no doctest case name has a semicolon"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_case_names.sh)
set_tests_properties("test names: no doctest case name has a semicolon" PROPERTIES
  LABELS unit TIMEOUT ${WCMPS_TEST_TIMEOUT_unit} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The tree is formatted by .clang-format (skipped, exit 77, where clang-format is missing).
add_test(NAME "format: every C++ file is formatted by .clang-format"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_format.sh)
set_tests_properties("format: every C++ file is formatted by .clang-format" PROPERTIES
  LABELS unit SKIP_RETURN_CODE 77 TIMEOUT ${WCMPS_TEST_TIMEOUT_unit} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
