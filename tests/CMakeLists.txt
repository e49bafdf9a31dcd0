# The test suite (ctest). Every test compares with something independent:
# a closed form, a hand derivation, a second method, a conservation law.
add_subdirectory(lib)

set(expect_failure ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)

add_subdirectory(generator)

add_subdirectory(models)

# The ttb command end to end with the real generator and shipped models.
set(ttb_cache ${CMAKE_CURRENT_BINARY_DIR}/cli_cache)
add_test(NAME cli_user_model_file
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${ttb_cache}
          $<TARGET_FILE:ttb> run ${CMAKE_CURRENT_SOURCE_DIR}/cli/variant.lua --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
set_tests_properties(cli_user_model_file PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*variant.csv")
# Structural arguments (arg()) through the command line: closed forms, the
# cache's entries, the shipped ttbi_train generated with other arguments.
add_test(NAME cli_args COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/args.sh $<TARGET_FILE:ttb>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_args)
# a negative suspension stiffness: the body falls off the unstable equilibrium
# at a step the modes allow, until the state is beyond 1e100
add_test(NAME cli_blowup
  COMMAND ${expect_failure} "solution diverged at step [0-9]+, t = .*: state component (yv|th).*try a smaller step, e.g. --dt"
  $<TARGET_FILE:ttb> run three_mass --set k=-1e7 --method rk4 --dt 0.001 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME cli_negative_mass_override
  COMMAND ${expect_failure} "mass matrix not positive definite at coordinate yv"
  $<TARGET_FILE:ttb> run three_mass --set Mv=-5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME cli_unknown_parameter
  COMMAND ${expect_failure} "has no parameter 'Mvv'; did you mean 'Mv'"
  $<TARGET_FILE:ttb> run three_mass --set Mvv=5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME cli_model_file_error
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${ttb_cache}
          ${expect_failure} "^ttbgen: .*unknown_name.lua:5: unknown name 'sinn'"
          $<TARGET_FILE:ttb> run ${CMAKE_SOURCE_DIR}/tests/hostile/bad_models/unknown_name.lua --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_subdirectory(fit)
add_subdirectory(paper)
add_subdirectory(sweep)
add_subdirectory(hostile)
add_subdirectory(check)
add_subdirectory(irregularity)
add_subdirectory(bridges)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overrides.txt "# as ttb fit writes them\nc = 1234\nv=7\nnot an override\n")
add_test(NAME cli_set_file_bad_line
  COMMAND ${expect_failure} "overrides.txt:4: expected name=value, got 'notanoverride'"
  $<TARGET_FILE:ttb> run three_mass --set-file ${CMAKE_CURRENT_BINARY_DIR}/overrides.txt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

# An installed tree works on its own, wherever it is moved (cmake/install.cmake).
add_test(NAME install_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh
  ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_tmp)
