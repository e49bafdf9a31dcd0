# Tests of the EN 1991-2 check: its formulas against values worked out from the
# standard, the HSLM model against the closed-form moving-force solution, the
# command end to end.
add_executable(test_en1991 test_en1991.c)
target_link_libraries(test_en1991 PRIVATE ttb_check)
target_include_directories(test_en1991 PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_en1991 PRIVATE TTB_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
add_test(NAME check_en1991 COMMAND test_en1991)

add_executable(test_hslm_fryba test_hslm_fryba.c)
target_link_libraries(test_hslm_fryba PRIVATE ttb_simulate)
add_test(NAME check_hslm_fryba COMMAND test_hslm_fryba)

add_test(NAME check_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_check_cli.sh $<TARGET_FILE:ttb>
  ${CMAKE_SOURCE_DIR}/examples/bridges/viaduct_20m.lua ${CMAKE_CURRENT_BINARY_DIR}/cli)

add_executable(test_sperling test_sperling.c)
target_link_libraries(test_sperling PRIVATE libttb)
target_include_directories(test_sperling PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME check_sperling COMMAND test_sperling)
add_test(NAME check_sperling_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sperling_sweep.sh
  $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/sperling)

# The coupled HSLM-A1 train against the moving-force train as the vehicles'
# masses go to zero (generates models/hslm_coupled.lua with TRAIN=1 into its
# own cache).
add_executable(test_hslm_coupled test_hslm_coupled.c)
target_link_libraries(test_hslm_coupled PRIVATE ttb_app ttb_models)
target_include_directories(test_hslm_coupled PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_hslm_coupled PRIVATE TTB_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
add_test(NAME check_hslm_coupled COMMAND test_hslm_coupled)
set_tests_properties(check_hslm_coupled PROPERTIES ENVIRONMENT
  "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")

# `ttb check --vehicles coupled` end to end on a few speeds (generates the ten
# coupled models into the same cache as check_hslm_coupled).
add_test(NAME check_coupled_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_check_coupled_cli.sh
  $<TARGET_FILE:ttb> ${CMAKE_SOURCE_DIR}/examples/bridges/viaduct_20m.lua
  ${CMAKE_CURRENT_BINARY_DIR}/coupled_cli)
set_tests_properties(check_coupled_cli PROPERTIES ENVIRONMENT
  "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
set_tests_properties(check_coupled_cli check_hslm_coupled PROPERTIES COST 1000) # start first

# ttb check --deck fe against the modal check, and end to end.
add_test(NAME check_fe_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_check_fe_cli.sh $<TARGET_FILE:ttb>
  ${CMAKE_CURRENT_BINARY_DIR}/fe_cli)
set_tests_properties(check_fe_cli PROPERTIES COST 300 ENVIRONMENT
  "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
