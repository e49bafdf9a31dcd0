# Modes of continuous beams by finite elements against closed forms.
add_executable(test_fe_beam test_fe_beam.c)
set_target_properties(test_fe_beam PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_fe_beam PRIVATE libttb)
target_include_directories(test_fe_beam PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME bridges_fe_beam COMMAND test_fe_beam)
add_executable(test_band test_band.c)
set_target_properties(test_band PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_band PRIVATE libttb)
target_include_directories(test_band PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME bridges_band COMMAND test_band)

# The approach track's static rail deflection under one wheel against the
# beam on an elastic foundation (and the model's own modal solution).
add_test(NAME bridges_approach_static
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${TTB_TEST_CACHE}
    sh ${CMAKE_CURRENT_SOURCE_DIR}/approach_static.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_SOURCE_DIR}/approach_static.lua ${CMAKE_CURRENT_BINARY_DIR}/approach_static)
