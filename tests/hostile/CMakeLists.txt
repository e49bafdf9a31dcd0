# The hostile-input corpus (cases.txt and the cases_*.txt of each class of
# hole): every case a ctest hostile_<name>, run by run_case.sh.
file(GLOB case_files ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt ${CMAKE_CURRENT_SOURCE_DIR}/cases_*.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_files})
set(lines "")
foreach(case_file IN LISTS case_files)
  file(STRINGS ${case_file} file_lines)
  list(APPEND lines ${file_lines})
endforeach()
foreach(line IN LISTS lines)
  if(line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif()
  string(REPLACE "|" ";" fields "${line}")
  list(LENGTH fields n)
  if(NOT n EQUAL 4)
    message(FATAL_ERROR "tests/hostile: a case is not name|exit|pattern|command: ${line}")
  endif()
  list(GET fields 0 name)
  list(GET fields 1 status)
  list(GET fields 2 pattern)
  list(GET fields 3 command)
  string(REPLACE "@TTB@" "$<TARGET_FILE:ttb>" command "${command}")
  string(REPLACE "@GEN@" "$<TARGET_FILE:ttbgen>" command "${command}")
  string(REPLACE "@H@" "${CMAKE_CURRENT_SOURCE_DIR}" command "${command}")
  separate_arguments(args UNIX_COMMAND "${command}")
  add_test(NAME hostile_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${status} ${pattern}
      ${CMAKE_CURRENT_BINARY_DIR}/${name} ${args})
endforeach()




# Random bytes through every user-text field of a model file, through the
# generator under test, through a bridge file's name into ttb check's report
# and through a fit file's data file name into ttb fit's residuals and plot
# (test_text_property.c): read back byte for byte, or refused naming the
# line, and nothing else runs.
add_executable(test_text_property test_text_property.c)
target_link_libraries(test_text_property PRIVATE ttb_app)
target_include_directories(test_text_property PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME hostile_text_property
  COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && cd \"$1\" && XDG_CACHE_HOME=\"$1/cache\" \"$0\" \"$1\" \"$2\" \"$3\""
    $<TARGET_FILE:test_text_property> ${CMAKE_CURRENT_BINARY_DIR}/text_property $<TARGET_FILE:ttb>
    ${CMAKE_SOURCE_DIR}/examples/fit_two_mass_chain_y1.csv)
set_tests_properties(hostile_text_property PROPERTIES ENVIRONMENT
  "TTB_GEN=$<TARGET_FILE:ttbgen>;TTB_LIB=${CMAKE_SOURCE_DIR}/models")

# Names that would be code in a gnuplot script, markup in the check's report
# or escapes on the terminal (names.sh).
add_test(NAME hostile_names
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/names.sh $<TARGET_FILE:ttb> ${CMAKE_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/names)

# A plot cut short by a full disk keeps the previous set (integrity_full_disk.sh).
add_test(NAME hostile_integrity_full_disk
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integrity_full_disk.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_BINARY_DIR}/integrity_full_disk)
