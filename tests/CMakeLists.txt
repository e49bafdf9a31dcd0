# The test suite (ctest). Every test compares with something independent:
# a closed form, a hand derivation, a second method, a conservation law.
add_subdirectory(lib)

set(expect_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)

add_subdirectory(generator)

add_subdirectory(models)

add_subdirectory(commands)
add_subdirectory(fit)
add_subdirectory(paper)
add_subdirectory(sweep)
add_subdirectory(hostile)
add_subdirectory(check)

# An installed tree works on its own, wherever it is moved (cmake/install.cmake).
add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_tmp)
