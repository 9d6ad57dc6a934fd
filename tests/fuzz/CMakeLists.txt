# libFuzzer targets over the inputs wcmps takes from a user (tests/scripts/test_fuzz.sh builds and
# runs them for a short time; the doc's fuzzing section says how to run them longer):
#   fuzz_scene       a scene file's text (parse_json_text, then validate_scene against the built-in
#                    models), and the input's lines as --set assignments (apply_override) on
#                    configs/dam_break.json, then validate_scene
#   fuzz_checkpoint  a checkpoint file (read_checkpoint_file) as it comes, framed with a valid magic
#                    number, version and checksum, and cut into sections that must come back whole
#                    through write_checkpoint_file
# Added by the top CMakeLists.txt after every other target, only when WCMPS_FUZZ is ON; the whole
# tree must then be configured with clang (libFuzzer), e.g. clang++-14: every target of the tree is
# instrumented here with AddressSanitizer and UndefinedBehaviorSanitizer (a sanitized core cannot be
# linked by an unsanitized executable), the core and the built-in plugins also with libFuzzer's
# coverage (-fsanitize=fuzzer-no-link), so that the fuzzer sees the branches of the code under test.
# WCMPS_FUZZ is declared with the other options in the top CMakeLists.txt.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "WCMPS_FUZZ needs clang and its libFuzzer (the compiler is ${CMAKE_CXX_COMPILER_ID}): "
                      "configure a separate tree with -DCMAKE_CXX_COMPILER=clang++-14 -DWCMPS_FUZZ=ON")
endif()

# What every target of the tree gets: the sanitizers of WCMPS_SANITIZE, any undefined behaviour
# stopping the process, and libstdc++'s bounds checks of operator[] and the like.
set(WCMPS_FUZZ_SANITIZE_OPTIONS -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
function(wcmps_fuzz_instrument_directory dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY|STATIC_LIBRARY|OBJECT_LIBRARY)$")
      target_compile_options(${target} PRIVATE ${WCMPS_FUZZ_SANITIZE_OPTIONS})
      target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir ${subdirs})
    wcmps_fuzz_instrument_directory(${subdir})
  endforeach()
endfunction()
wcmps_fuzz_instrument_directory(${PROJECT_SOURCE_DIR})

get_property(fuzz_builtin_plugins GLOBAL PROPERTY WCMPS_BUILTIN_PLUGINS)
foreach(target wcmps_core ${fuzz_builtin_plugins})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

foreach(name fuzz_scene fuzz_checkpoint)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE wcmps::core wcmps_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
endforeach()
# fuzz_scene registers the built-in models from their folder (WCMPS_FUZZ_PLUGIN_DIR in the
# environment overrides it) and fuzzes the --set lines on a shipped scene (WCMPS_FUZZ_SCENE).
target_compile_definitions(fuzz_scene PRIVATE
  WCMPS_FUZZ_PLUGIN_DIR="${WCMPS_PLUGIN_OUTPUT_DIR}"
  WCMPS_FUZZ_SCENE="${PROJECT_SOURCE_DIR}/configs/dam_break.json")
add_dependencies(fuzz_scene ${fuzz_builtin_plugins})
# fuzz_checkpoint's restore pass: a simulation of the tiny collapse with every built-in model.
target_compile_definitions(fuzz_checkpoint PRIVATE
  WCMPS_FUZZ_PLUGIN_DIR="${WCMPS_PLUGIN_OUTPUT_DIR}"
  WCMPS_FUZZ_RESTART_SCENE="${PROJECT_SOURCE_DIR}/tests/data/scenes/tiny_collapse.json")
add_dependencies(fuzz_checkpoint ${fuzz_builtin_plugins})
# `cmake --build . --target wcmps_fuzz`: the two targets and what they need, nothing else.
add_custom_target(wcmps_fuzz)
add_dependencies(wcmps_fuzz fuzz_scene fuzz_checkpoint)

# The seed corpora (configs/*.json, tests/data/scenes/*.json and the --set lines of seeds/scene;
# seeds/checkpoint for fuzz_checkpoint) are read from the source tree by test_fuzz.sh.
