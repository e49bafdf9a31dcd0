# Tests of the fitter (ttb fit): sensitivities against finite differences of
# whole runs, recovery of known parameters, identifiability, bad input.
add_library(ttb_fit_test STATIC fit_test.c)
target_link_libraries(ttb_fit_test PUBLIC ttb_fit ttb_app ttb_sweep)
target_include_directories(ttb_fit_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests)

foreach(name sens recover identify curve input fe)
  add_executable(test_fit_${name} test_fit_${name}.c)
  set_target_properties(test_fit_${name} PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(test_fit_${name} PRIVATE ttb_fit_test)
  add_test(NAME fit_${name} COMMAND test_fit_${name} ${CMAKE_CURRENT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fit_${name} PROPERTIES ENVIRONMENT
    "XDG_CACHE_HOME=${TTB_TEST_CACHE};TTB_GEN=${TTB_TEST_GEN};TTB_LIB=${CMAKE_SOURCE_DIR}/models")
endforeach()
set_tests_properties(fit_sens fit_curve PROPERTIES COST 500) # among the longest: start first

# Each malformed input: a message naming file, line and column, a non-zero exit.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)
function(bad_fit name pattern)
  add_test(NAME fit_bad_${name}
    COMMAND ${CMAKE_SOURCE_DIR}/tests/expect_failure.sh "${pattern}" $<TARGET_FILE:ttb> fit
      ${name}.lua --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out
    WORKING_DIRECTORY ${bad})
endfunction()
bad_fit(missing_column "^ttb: missing_column.csv:4: 2 fields, the header has 3: column 3 \\(w\\) is missing")
bad_fit(missing_value_column "^ttb: short.csv:1: no column 'z'")
bad_fit(nonmonotonic "^ttb: nonmonotonic.csv:5: column 1 \\(t \\[s\\]\\): time 0.1 s is not after the previous one")
bad_fit(nan_value "^ttb: nan.csv:3: column 2 \\(y \\[m\\]\\): 'nan' is not a finite number")
bad_fit(unknown_output "^ttb: unknown_output.lua:3: model two_mass_chain has no output 'y3'; did you mean 'y1'\\?")
bad_fit(unknown_parameter "^ttb: unknown_parameter.lua:2: model two_mass_chain has no parameter 'c3'; did you mean 'c1'\\?")
bad_fit(unknown_column "^ttb: features_speed.csv:1: column 3 \\(speed\\): model two_mass_chain has no parameter 'speed'")
bad_fit(not_fit_marked "^ttb: not_fit_marked.lua:2: parameter k1 of model two_mass_chain is not marked fit = true")
bad_fit(unknown_field "^ttb: unknown_field.lua:2: fit: unknown field 'uper'")
