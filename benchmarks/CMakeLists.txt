# Benchmarks print figures; they are built, never run as tests.
add_executable(bench_crossing bench_crossing.c)
target_link_libraries(bench_crossing PRIVATE ttb_app)
add_executable(bench_modes bench_modes.c)
target_link_libraries(bench_modes PRIVATE ttb_app)
add_executable(bench_implicit bench_implicit.c bench_train.c)
target_link_libraries(bench_implicit PRIVATE ttb_app)
target_compile_definitions(bench_implicit PRIVATE
  "BENCH_SOURCE_MODELS=\"${CMAKE_SOURCE_DIR}/models\"")
add_executable(bench_plot bench_plot.c)
target_link_libraries(bench_plot PRIVATE ttb_plot ttb_models)

# The Figs. 9-11 sweep: wall time, per-crossing cost, convergence.
add_executable(bench_sweep bench_sweep.c)
target_link_libraries(bench_sweep PRIVATE ttbi_sweep)

# The full EN 1991-2 check of a 20 m bridge: wall time and tolerance.
add_executable(bench_check bench_check.c)
target_link_libraries(bench_check PRIVATE ttb_check ttb_app ttb_models)
target_compile_definitions(bench_check PRIVATE "BENCH_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\""
  "BENCH_MODELS=\"${CMAKE_SOURCE_DIR}/models\"" "BENCH_TTBGEN=\"$<TARGET_FILE:ttbgen>\"")

add_executable(bench_irregular bench_irregular.c)
target_link_libraries(bench_irregular PRIVATE ttb_app ttb_models)
target_include_directories(bench_irregular PRIVATE ${CMAKE_SOURCE_DIR}/generated)

add_executable(bench_scaling bench_scaling.c bench_train.c)
target_link_libraries(bench_scaling PRIVATE ttb_registry ${CMAKE_DL_LIBS})
target_compile_definitions(bench_scaling PRIVATE
  "BENCH_SOURCE_MODELS=\"${CMAKE_SOURCE_DIR}/models\"")
