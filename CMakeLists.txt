cmake_minimum_required(VERSION 3.25)
project(wcmps VERSION 0.1.0 LANGUAGES CXX)

# wcmps: weakly compressible MPS solver for dry and submerged granular flows.
# Layers: core (shared library) <- plugins (MODULE libraries, dlopen'ed) <- drivers.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WCMPS_BUILD_TESTS "Build the test suite" ON)
option(WCMPS_WERROR "Treat warnings as errors" OFF)
option(WCMPS_GRANULAR_PASSES "Compile the granular passes (strain rate, volume fraction, effective pressure) into the core; OFF only for the benchmark of their cost" ON)
option(WCMPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (make sanitize)" OFF)
option(WCMPS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments the whole tree with ASan and UBSan)" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# Every target of the project compiles with the same warnings; no fast-math flags anywhere
# (std::isfinite must keep working for the run-time NaN guards).
add_library(wcmps_warnings INTERFACE)
target_compile_options(wcmps_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${WCMPS_WERROR}>:-Werror>)

# Sanitizers apply to every target, the core and the plugins included (a plugin dlopen'ed into an
# instrumented driver must be instrumented too); any undefined behaviour stops the process.
if(WCMPS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layout of the build and install trees: plugins live in lib/wcmps/plugins relative to the
# executable's bin/ folder; the loader finds them there without any environment variable.
set(WCMPS_PLUGIN_SUBDIR "lib/wcmps/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(WCMPS_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${WCMPS_PLUGIN_SUBDIR})

execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE WCMPS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT WCMPS_GIT_REVISION)
  set(WCMPS_GIT_REVISION "unknown")
endif()
# Configure again when HEAD moves (a commit, a checkout), so that `wcmps version` and every run's
# manifest name the commit that was built, not the one the tree was first configured at. Only
# version.cpp is rebuilt then (core/CMakeLists.txt).
# logs/HEAD, the reflog, grows with every commit even where the branch's ref is packed (a fresh
# clone) and its loose file does not exist yet.
execute_process(COMMAND git rev-parse --git-path HEAD --git-path logs/HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE wcmps_git_head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
string(REPLACE "\n" ";" wcmps_git_head "${wcmps_git_head}")
execute_process(COMMAND git symbolic-ref -q HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE wcmps_git_branch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(wcmps_git_files "${wcmps_git_head}")
if(wcmps_git_branch)
  execute_process(COMMAND git rev-parse --git-path ${wcmps_git_branch} --git-path packed-refs
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE wcmps_git_refs OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  string(REPLACE "\n" ";" wcmps_git_refs "${wcmps_git_refs}")
  list(APPEND wcmps_git_files ${wcmps_git_refs})
endif()
foreach(f IN LISTS wcmps_git_files)
  if(f)
    get_filename_component(f "${f}" ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
    if(EXISTS "${f}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${f}")
    endif()
  endif()
endforeach()

include(cmake/wcmps_add_plugin.cmake)

add_subdirectory(core)
add_subdirectory(drivers)
add_subdirectory(plugins)
add_subdirectory(bench)

# The SDK: `cmake --install` puts the driver, the core, the built-in plugins (with manifests
# written by the installed driver), the headers and a CMake package for find_package(wcmps).
include(CMakePackageConfigHelpers)
file(STRINGS core/include/wcmps/plugin/plugin_api.hpp api_line REGEX "#define WCMPS_PLUGIN_API_VERSION")
string(REGEX MATCH "[0-9]+" WCMPS_PLUGIN_API_VERSION "${api_line}")
set(WCMPS_CMAKE_DIR lib/cmake/wcmps)
install(EXPORT wcmpsTargets NAMESPACE wcmps:: DESTINATION ${WCMPS_CMAKE_DIR} FILE wcmpsTargets.cmake)
configure_package_config_file(cmake/wcmpsConfig.cmake.in ${PROJECT_BINARY_DIR}/wcmpsConfig.cmake
  INSTALL_DESTINATION ${WCMPS_CMAKE_DIR} PATH_VARS WCMPS_PLUGIN_SUBDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wcmpsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wcmpsConfig.cmake ${PROJECT_BINARY_DIR}/wcmpsConfigVersion.cmake
  cmake/wcmps_add_plugin.cmake DESTINATION ${WCMPS_CMAKE_DIR})
wcmps_install_manifests(bin/wcmps)

if(WCMPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The libFuzzer targets (tests/scripts/test_fuzz.sh), in a clang tree of their own; added last, as
# they instrument every target above with the sanitizers.
if(WCMPS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
