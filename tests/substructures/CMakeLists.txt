# Models with finite-element substructures, generated from their files:
# test_<program>.c is the test substructure_<name> (program:name below);
# test_convergence refines the finite-element track and the modal approach
# track to the same limit (convergence.lua; the table of docs/substructures.md).
foreach(pair fe_models:models fe_track3d:track3d convergence:convergence)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 program)
  list(GET pair 1 name)
  add_executable(test_${program} test_${program}.c)
  target_link_libraries(test_${program} PRIVATE ttb_app)
  target_include_directories(test_${program} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(test_${program} PRIVATE TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME substructure_${name} COMMAND test_${program})
  set_tests_properties(substructure_${name} PROPERTIES ENVIRONMENT
    "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
endforeach()
add_test(NAME substructure_cli
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(substructure_cli PROPERTIES ENVIRONMENT
  "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
# newmark and hht on a finite-element track: the kept factorisation with
# low-rank changes (--linear-solver auto) against refactorised KLU (sparse).
add_test(NAME substructure_newmark_paths
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/newmark_paths.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_BINARY_DIR}/newmark_paths ${CMAKE_SOURCE_DIR}/models)
set_tests_properties(substructure_newmark_paths PROPERTIES ENVIRONMENT
  "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
add_test(NAME substructure_track3d_refused
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/refused3d.sh $<TARGET_FILE:ttbgen> ${CMAKE_CURRENT_BINARY_DIR}/refused3d)
# The generator on a model with a substructure: its verification runs the
# composed functions and the kernels (in the sanitizer run, instrumented).
add_test(NAME substructure_generate
  COMMAND $<TARGET_FILE:ttbgen> ${CMAKE_CURRENT_SOURCE_DIR}/fe_force.lua --out ${CMAKE_CURRENT_BINARY_DIR}/generate)
set_tests_properties(substructure_generate PROPERTIES PASS_REGULAR_EXPRESSION "verified rhs, outputs"
  ENVIRONMENT "TTB_LIB=${CMAKE_SOURCE_DIR}/models")
