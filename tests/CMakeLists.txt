# The test suite (ctest). Every test compares with something independent:
# a closed form, a hand derivation, a second method, a conservation law.
# One folder per folder of the sources, each with its own CMakeLists.txt
# (tests/README.md); shared by all: expect_failure.sh and test_util.h here.
set(expect_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)

add_subdirectory(lib)       # runtime/lib (and, over its helpers, registry, run, plot, sweep units)
add_subdirectory(generator) # generator/ and generated/
add_subdirectory(models)    # the shipped models (models/, generated/)
add_subdirectory(app)       # runtime/app
add_subdirectory(commands)  # runtime/commands: the ttb program end to end
add_subdirectory(fit)       # runtime/fit
add_subdirectory(paper)     # the paper's model against its references
add_subdirectory(sweep)     # runtime/sweep
add_subdirectory(hostile)   # the hostile-input corpus (and the model files with mistakes)
add_subdirectory(check)     # runtime/check
add_subdirectory(substructures) # models with finite-element substructures, end to end
add_subdirectory(install)   # cmake/install.cmake: an installed tree
