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

# Tampering with the model cache (cache_tamper.sh) through the real generator.
add_test(NAME hostile_cache_tampering
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cache_tamper.sh $<TARGET_FILE:ttb>
    ${CMAKE_SOURCE_DIR}/tests/cli/variant.lua ${CMAKE_CURRENT_BINARY_DIR}/cache_tampering)

# A run interrupted while it writes (interrupt.sh).
add_test(NAME hostile_interrupted_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_BINARY_DIR}/interrupted_run)

# A plot cut short by a full disk keeps the previous set (integrity_full_disk.sh).
add_test(NAME hostile_integrity_full_disk
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/integrity_full_disk.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_BINARY_DIR}/integrity_full_disk)
