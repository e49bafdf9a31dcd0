# Examples: one study per file, each reproducing a figure or table of the
# paper; each runs as a ctest into the build directory.

# What the paper studies share (study.h) and the paper's quoted responses.
find_package(Threads REQUIRED)
add_library(ttb_study STATIC study.c published.c)
set_target_properties(ttb_study PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttb_study PUBLIC ttb_app ttb_plot)

# ttb_example(NAME [TEST T] FILE...): the program NAME from NAME.c with the
# shipped models, and its test example_T (T defaults to NAME): run into a fresh
# out/T, it must exit 0 and write every FILE there, non-empty. Model files it
# generates are cached in the build directory.
function(ttb_example name)
  cmake_parse_arguments(PARSE_ARGV 1 ex "" "TEST" "")
  if(NOT ex_TEST)
    set(ex_TEST ${name})
  endif()
  add_executable(${name} ${name}.c)
  set_target_properties(${name} PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(${name} PRIVATE ttb_study ttb_models)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/generated)
  add_test(NAME example_${ex_TEST}
    COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${TTB_TEST_CACHE}
      sh -c "prog=$0 dir=$1 && shift && rm -rf \"$dir\" && \"$prog\" \"$dir\" && cd \"$dir\" && for f; do test -s \"$f\" || { echo \"missing $dir/$f\"; exit 1; }; done"
      $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/out/${ex_TEST} ${ex_UNPARSED_ARGUMENTS})
endfunction()

ttb_example(three_mass_fig3 fig3.csv)

# The Figs. 4-8 sweep and its writers (ttbi_sweep.h) and the Figs. 9-11 speed
# sweep (ttbi_speed.h): the default study writes every figure,
# fig4_car_displacement .. fig8_bridge_daf one each, fig9_11_speed the last three.
add_library(ttbi_sweep STATIC ttbi_sweep.c ttbi_speed.c)
set_target_properties(ttbi_sweep PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttbi_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_SOURCE_DIR}/generated)
target_link_libraries(ttbi_sweep PUBLIC ttb_study ttb_sweep ttb_models)
target_compile_definitions(ttbi_sweep PRIVATE
  "PUBLISHED_CSV=\"${CMAKE_CURRENT_SOURCE_DIR}/data/published-responses.csv\"")

set(all_csvs "")
foreach(fig 4_car_displacement 5_car_acceleration 6_car_pitch 7_car_roll 8_bridge_daf)
  string(REGEX MATCH "^[0-9]" n ${fig})
  set(fig_csvs "")
  foreach(p a b c d)
    list(APPEND fig_csvs fig${n}${p}.csv)
  endforeach()
  list(APPEND all_csvs ${fig_csvs})
  ttb_example(fig${fig} TEST fig${n} ${fig_csvs} fig${n}_published.csv)
  target_link_libraries(fig${fig} PRIVATE ttbi_sweep)
endforeach()
ttb_example(fig9_11_speed TEST fig9_11 fig9_11_sweep.csv fig9_11_published.csv)
target_link_libraries(fig9_11_speed PRIVATE ttbi_sweep)

# Figs. 12-14 (Section 4.4): the train at v_cr over random rails (ttbi_irregular.h).
add_library(ttbi_irregular STATIC ttbi_irregular.c)
set_target_properties(ttbi_irregular PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttbi_irregular PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_SOURCE_DIR}/generated)
target_link_libraries(ttbi_irregular PUBLIC ttb_study ttb_models)
target_compile_definitions(ttbi_irregular PRIVATE
  "PUBLISHED_CSV=\"${CMAKE_CURRENT_SOURCE_DIR}/data/published-responses.csv\"")
ttb_example(fig12_profiles TEST fig12 fig12.csv)
ttb_example(fig13_car_irregular TEST fig13 fig13.csv irregular_summary.csv fig13_published.csv)
ttb_example(fig14_pitch_roll_irregular TEST fig14 fig14.csv irregular_summary.csv
  fig14_published.csv)
foreach(prog fig12_profiles fig13_car_irregular fig14_pitch_roll_irregular)
  target_link_libraries(${prog} PRIVATE ttbi_irregular)
endforeach()

ttb_example(ttbi_study ${all_csvs} summary.csv fig9_11_sweep.csv published_vs_computed.csv
  fig12.csv fig13.csv fig14.csv irregular_summary.csv)
target_link_libraries(ttbi_study PRIVATE ttbi_sweep ttbi_irregular)

ttb_example(table5 table5.csv)

# table4 generates models/magnetic_beam.lua with ttbgen and loads it (ttb_registry).
ttb_example(table4 table4.csv)
target_compile_definitions(table4 PRIVATE
  "MAGNETIC_BEAM_LUA=\"${CMAKE_SOURCE_DIR}/models/magnetic_beam.lua\"")
if(TARGET ttbgen)
  add_dependencies(table4 ttbgen)
endif()

# approach_abutments generates copies of models/ttbi_approach.lua (one per
# MODES) with ttbgen and loads them (ttb_registry).
ttb_example(approach_abutments approach_abutments.csv)
target_compile_definitions(approach_abutments PRIVATE
  "APPROACH_LUA=\"${CMAKE_SOURCE_DIR}/models/ttbi_approach.lua\"")
if(TARGET ttbgen)
  add_dependencies(approach_abutments ttbgen)
endif()

# approach_vcr: ttbi and ttbi_unilateral (shipped) beside models/ttbi_approach.lua
# (generated with ttbgen and loaded, ttb_registry).
ttb_example(approach_vcr approach_vcr.csv)
target_compile_definitions(approach_vcr PRIVATE
  "APPROACH_LUA=\"${CMAKE_SOURCE_DIR}/models/ttbi_approach.lua\"")
if(TARGET ttbgen)
  add_dependencies(approach_vcr ttbgen)
endif()

# two_span: the finite-element modes of a two-span deck as mode files, read
# into models/ttbi_modal.lua (generated with ttbgen and loaded).
ttb_example(two_span two_span.csv modes.csv shapes.csv)
target_compile_definitions(two_span PRIVATE "MODAL_LUA=\"${CMAKE_SOURCE_DIR}/models/ttbi_modal.lua\"")
if(TARGET ttbgen)
  add_dependencies(two_span ttbgen)
endif()

# The longest examples start first (ctest -j runs the highest COST first), so
# that a clean clone's suite does not end waiting on them one by one.
set_tests_properties(example_approach_abutments example_approach_vcr example_two_span
  example_ttbi_study PROPERTIES COST 1000)
