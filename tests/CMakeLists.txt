# The test suite (ctest). Every test compares with something independent:
# a closed form, a hand derivation, a second method, a conservation law.
# One folder per folder of the sources, each with its own CMakeLists.txt
# (tests/README.md); shared by all: expect_failure.sh and test_util.h here.
set(expect_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)

# Stands in for ttbgen in the registry, run and command-line tests
# (FAKE_TTBGEN): it compiles tests/lib/test_models.c's oscillator.
set(TTB_INCLUDE_DIR "${CMAKE_SOURCE_DIR}/include/ttb")
configure_file(fake_ttbgen.sh.in "${CMAKE_CURRENT_BINARY_DIR}/staging/fake_ttbgen.sh" @ONLY)
file(COPY "${CMAKE_CURRENT_BINARY_DIR}/staging/fake_ttbgen.sh"
  DESTINATION "${CMAKE_CURRENT_BINARY_DIR}"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)
set(FAKE_TTBGEN "${CMAKE_CURRENT_BINARY_DIR}/fake_ttbgen.sh")

# ttb_runtime_test(AREA): the test runtime_AREA, the program
# test_runtime_AREA from test_AREA.c of the current folder over the
# hand-written models of tests/lib (test_models.h, ttb_test_models) and the
# libraries above libttb; TEST_TMP is a fresh folder name of its own,
# FAKE_TTBGEN the stand-in generator.
function(ttb_runtime_test area)
  add_executable(test_runtime_${area} test_${area}.c)
  set_target_properties(test_runtime_${area} PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(test_runtime_${area} PRIVATE ttb_test_models)
  target_compile_definitions(test_runtime_${area} PRIVATE
    "FAKE_TTBGEN=\"${FAKE_TTBGEN}\"" "TEST_TMP=\"${CMAKE_CURRENT_BINARY_DIR}/tmp_${area}\"")
  add_test(NAME runtime_${area} COMMAND test_runtime_${area})
endfunction()

add_subdirectory(lib)       # runtime/lib (and the hand-written models of the runtime tests)
add_subdirectory(generator) # generator/ and generated/
add_subdirectory(models)    # the shipped models (models/, generated/)
add_subdirectory(os)        # runtime/os
add_subdirectory(plot)      # runtime/plot
add_subdirectory(app)       # runtime/app
add_subdirectory(commands)  # runtime/commands: the ttb program end to end
add_subdirectory(fit)       # runtime/fit
add_subdirectory(paper)     # the paper's model against its references
add_subdirectory(sweep)     # runtime/sweep
add_subdirectory(hostile)   # the hostile-input corpus (and the model files with mistakes)
add_subdirectory(check)     # runtime/check
add_subdirectory(substructures) # models with finite-element substructures, end to end
add_subdirectory(install)   # cmake/install.cmake: an installed tree
