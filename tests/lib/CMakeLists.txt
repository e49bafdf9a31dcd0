# Runtime tests: one executable per area (ctest -R runtime).

# The hand-written models with known answers (test_models.h) the tests of
# runtime/lib, runtime/app, runtime/plot and runtime/sweep run, each a
# ttb_runtime_test (tests/CMakeLists.txt).
add_library(ttb_test_models STATIC test_models.c test_instance.c)
set_target_properties(ttb_test_models PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(ttb_test_models PUBLIC ttb_app ttb_plot ttb_sweep)
target_include_directories(ttb_test_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR})

# libttb's numerics alone, one program each linked to libttb only: random
# track profiles (ttb_irregularity: spectra, seeds, the realised spectrum and
# variance against their targets), continuous beams' modes by finite elements
# against closed forms (ttb_fe_beam), the lowest modes of a banded pencil
# (ttb_band).
foreach(name irregularity fe_beam band)
  add_executable(test_${name} test_${name}.c)
  set_target_properties(test_${name} PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(test_${name} PRIVATE libttb)
  target_include_directories(test_${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
endforeach()
add_test(NAME irregularity_profiles COMMAND test_irregularity)
add_test(NAME bridges_fe_beam COMMAND test_fe_beam)
add_test(NAME bridges_band COMMAND test_band)

# The sparse LU of the Newmark steppers and the static solver (ttb_klu.h,
# internal to the runtime): solves on a moving contact's pattern, the
# singular test.
add_executable(test_klu test_klu.c)
set_target_properties(test_klu PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_klu PRIVATE libttb)
target_include_directories(test_klu PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/runtime/lib/linalg)
add_test(NAME runtime_klu COMMAND test_klu)

# Newmark's Newton matrix on a track solved as a low-rank change of a kept
# factorisation (ttb_lowrank.h, internal) against a dense LU.
add_executable(test_lowrank test_lowrank.c)
set_target_properties(test_lowrank PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_lowrank PRIVATE libttb)
target_include_directories(test_lowrank PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/runtime/lib/linalg)
add_test(NAME runtime_lowrank COMMAND test_lowrank)

foreach(area integrate newmark static params csv summary simulate decimate fileset)
  ttb_runtime_test(${area})
endforeach()

# Finite-element substructures against closed forms and dense algebra.
add_executable(test_runtime_substructure test_substructure.c)
set_target_properties(test_runtime_substructure PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_runtime_substructure PRIVATE libttb)
target_include_directories(test_runtime_substructure PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME runtime_substructure COMMAND test_runtime_substructure)
add_executable(test_runtime_track2 test_track2.c)
set_target_properties(test_runtime_track2 PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_runtime_track2 PRIVATE libttb)
target_include_directories(test_runtime_track2 PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME runtime_track2 COMMAND test_runtime_track2)
