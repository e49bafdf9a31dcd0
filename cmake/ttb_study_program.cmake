# ttb_study_program(NAME PREFIX P [TEST T] FILE... [GENERATES DEF...]): the
# program NAME from NAME.c with the shipped models and the studies' helpers
# (ttb_study), and its test P_T (T defaults to NAME): run into a fresh out/T
# of the current build folder, it must exit 0 and write every FILE there,
# non-empty. A program that generates model files with ttbgen (through the
# registry) names them in GENERATES as compile definitions NAME="path"; they
# are cached in the build directory. The paper's studies
# (studies/paper, P = paper_study) and the examples (examples, P = example)
# are built and tested alike.
function(ttb_study_program name)
  cmake_parse_arguments(PARSE_ARGV 1 ex "" "PREFIX;TEST" "GENERATES")
  if(NOT ex_TEST)
    set(ex_TEST ${name})
  endif()
  add_executable(${name} ${name}.c)
  set_target_properties(${name} PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(${name} PRIVATE ttb_study ttb_models)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/generated)
  if(ex_GENERATES)
    target_compile_definitions(${name} PRIVATE ${ex_GENERATES})
    if(TARGET ttbgen)
      add_dependencies(${name} ttbgen)
    endif()
  endif()
  add_test(NAME ${ex_PREFIX}_${ex_TEST}
    COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${TTB_TEST_CACHE}
      sh -c "prog=$0 dir=$1 && shift && rm -rf \"$dir\" && \"$prog\" \"$dir\" && cd \"$dir\" && for f; do test -s \"$f\" || { echo \"missing $dir/$f\"; exit 1; }; done"
      $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/out/${ex_TEST} ${ex_UNPARSED_ARGUMENTS})
endfunction()
