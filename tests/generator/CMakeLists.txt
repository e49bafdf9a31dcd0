# The generator (ttbgen): its equations against hand-derived ones, the shipped
# models' generated code against GiNaC's, generated/ as the generator emits it
# now. Model files with mistakes are cases of tests/hostile (bad_model_*).
set(models ${CMAKE_SOURCE_DIR}/models)

# Generated equations against hand-derived ones.
add_executable(test_symbolic test_symbolic.cpp)
target_link_libraries(test_symbolic PRIVATE ttbgen_core)
add_test(NAME generator_symbolic COMMAND test_symbolic ${models})

# The shipped models' generated code, as linked, against GiNaC's equations.
add_executable(test_shipped test_shipped.cpp)
target_link_libraries(test_shipped PRIVATE ttbgen_core ttb_models)
add_test(NAME generated_values COMMAND test_shipped ${models})

# generated/ is what the generator emits now, and the check can tell.
add_test(NAME generated_fresh COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.sh
  $<TARGET_FILE:ttbgen> ${CMAKE_SOURCE_DIR} ${TTB_SHIPPED_MODELS})
add_test(NAME generated_deterministic COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deterministic.sh
  $<TARGET_FILE:ttbgen> ${CMAKE_SOURCE_DIR} three_mass ttbi_rigid ttbi_train)
set_tests_properties(generated_values generated_deterministic PROPERTIES COST 500) # start first
add_test(NAME generated_check_detects COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_fresh_detects.sh
  $<TARGET_FILE:ttbgen> ${CMAKE_SOURCE_DIR})

# An input read at a constant position stays a run-time table read.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/input_at_constant)
add_test(NAME bridges_input_at_constant
  COMMAND $<TARGET_FILE:ttbgen> ${CMAKE_CURRENT_SOURCE_DIR}/input_at_constant.lua
    --out ${CMAKE_CURRENT_BINARY_DIR}/input_at_constant)

# A constant within its rounding of zero is zero (generator/dag.cpp): an
# analytically vanishing integral drops out of the code and the pattern.
add_test(NAME generator_structural_zero
  COMMAND $<TARGET_FILE:ttb> info ${CMAKE_CURRENT_SOURCE_DIR}/structural_zero.lua)
set_tests_properties(generator_structural_zero PROPERTIES PASS_REGULAR_EXPRESSION "nonzeros dF/dx 4,"
  ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/zero_cache;TTB_LIB=${CMAKE_SOURCE_DIR}/models")

# The progress lines of a long generation: on stderr, in order, with the sizes
# of the files written; passed on by ttb generating into its cache.
add_test(NAME generator_progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_progress.sh
  $<TARGET_FILE:ttbgen> $<TARGET_FILE:ttb> ${CMAKE_SOURCE_DIR})
