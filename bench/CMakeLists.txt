# Benchmarks print figures; they are never timed assertions in the test suite.
#
# wcmps_bench: the dam break of configs/dam_break.json at several particle counts and OpenMP
# thread counts; prints particle-steps per second, the split of the step time per phase
# (StepTimers) and the cost of one VTU output. See docs/benchmarks.md.
add_executable(wcmps_bench ${CMAKE_CURRENT_SOURCE_DIR}/wcmps_bench.cpp)
target_link_libraries(wcmps_bench PRIVATE wcmps::core wcmps_warnings)
# Find libwcmps_core.so in the build tree; the built-in plugins are found relative to bin/.
set_target_properties(wcmps_bench PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
target_compile_definitions(wcmps_bench PRIVATE
  WCMPS_BENCH_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/configs/dam_break.json")
# The built-in plugins must exist before the benchmark runs (it loads them like the driver does).
# The plugins directory is added before bench/, so the property is complete here.
get_property(wcmps_bench_builtin_plugins GLOBAL PROPERTY WCMPS_BUILTIN_PLUGINS)
if(wcmps_bench_builtin_plugins)
  add_dependencies(wcmps_bench ${wcmps_bench_builtin_plugins})
endif()

# Jacobi against incomplete-Cholesky preconditioning of the implicit viscous system.
add_executable(wcmps_preconditioner_bench preconditioner_bench.cpp)
target_link_libraries(wcmps_preconditioner_bench PRIVATE wcmps::core wcmps_warnings)
set_target_properties(wcmps_preconditioner_bench PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
if(wcmps_bench_builtin_plugins)
  add_dependencies(wcmps_preconditioner_bench ${wcmps_bench_builtin_plugins})
endif()

# What each optional pass of the step costs, per scenario (bench/optional_passes.cpp).
add_executable(wcmps_optional_passes optional_passes.cpp)
target_link_libraries(wcmps_optional_passes PRIVATE wcmps::core wcmps_warnings)
set_target_properties(wcmps_optional_passes PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")
target_compile_definitions(wcmps_optional_passes PRIVATE WCMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(wcmps_bench_builtin_plugins)
  add_dependencies(wcmps_optional_passes ${wcmps_bench_builtin_plugins})
endif()
