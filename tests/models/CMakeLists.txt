# Tests of the shipped generated models against closed forms, hand-written
# equations, second methods and conservation laws.
add_library(ttb_simulate STATIC simulate.c fryba.c)
target_link_libraries(ttb_simulate PUBLIC ttb_app ttb_sweep)
target_include_directories(ttb_simulate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..
  ${CMAKE_SOURCE_DIR}/generated)

foreach(name moving_force sweep_fryba three_mass rk4_order rk4_stability energy input hertz_drop modal_bridge)
  add_executable(test_${name} test_${name}.c)
  target_link_libraries(test_${name} PRIVATE ttb_simulate)
  add_test(NAME model_${name} COMMAND test_${name})
endforeach()
target_compile_definitions(test_input PRIVATE "TEST_TMP=\"${CMAKE_CURRENT_BINARY_DIR}\"")
target_compile_definitions(test_modal_bridge PRIVATE "TEST_TMP=\"${CMAKE_CURRENT_BINARY_DIR}\"")

# The approach track's static rail deflection under one wheel against the
# beam on an elastic foundation (and the model's own modal solution).
add_test(NAME bridges_approach_static
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${TTB_TEST_CACHE}
    sh ${CMAKE_CURRENT_SOURCE_DIR}/approach_static.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_SOURCE_DIR}/approach_static.lua ${CMAKE_CURRENT_BINARY_DIR}/approach_static)

# ttb.vehicles.car2d on a rigid ground line: its bounce, pitch and bogie
# pitch frequencies and its static wheel load against their closed forms.
add_test(NAME model_car2d_ground
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${TTB_TEST_CACHE}
    sh ${CMAKE_CURRENT_SOURCE_DIR}/car2d_ground.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_SOURCE_DIR}/car2d_ground.lua ${CMAKE_CURRENT_BINARY_DIR}/car2d_ground)
# Rayleigh damping on ttb.beam: the free-vibration decay of its modes against
# the damped oscillator with the formula's ratios.
add_executable(test_rayleigh_beam test_rayleigh_beam.c)
target_link_libraries(test_rayleigh_beam PRIVATE ttb_simulate)
target_compile_definitions(test_rayleigh_beam PRIVATE TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME model_rayleigh_beam COMMAND test_rayleigh_beam)
set_tests_properties(model_rayleigh_beam PROPERTIES ENVIRONMENT
  "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
