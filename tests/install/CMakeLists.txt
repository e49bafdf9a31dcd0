# An installed tree works on its own, wherever it is moved (cmake/install.cmake).
add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_tmp)
