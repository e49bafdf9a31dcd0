# Random track profiles (ttb irregularity): spectra, seeds, the realised
# spectrum and variance against their targets; bad options and profiles.
add_executable(test_irregularity test_irregularity.c)
set_target_properties(test_irregularity PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_irregularity PRIVATE libttb)
target_include_directories(test_irregularity PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME irregularity_profiles COMMAND test_irregularity)

