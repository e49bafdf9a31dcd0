# The paper's reproduction (Eroğlu, Koç and Esen 2023): one program per figure
# or table, each a ctest paper_study_<figure> into the build directory
# (ttb_study_program, cmake/ttb_study_program.cmake); ttbi_study, the default
# study of ./run, writes them all.

# The programs go into build/studies/, one folder below the build tree as
# bin/ is, where they find the block library and ttbgen (runtime/os/ttb_paths.h).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/studies)

# What the paper studies share (study.h) and the paper's quoted responses.
find_package(Threads REQUIRED)
add_library(ttb_study STATIC study.c published.c)
set_target_properties(ttb_study PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttb_study PUBLIC ttb_app ttb_plot)

# The paper's quoted responses, shared with the fit files of examples/.
set(published_csv ${CMAKE_SOURCE_DIR}/examples/data/published-responses.csv)

ttb_study_program(three_mass_fig3 PREFIX paper_study TEST fig3 fig3.csv)

# The Figs. 4-8 sweep and its writers (ttbi_sweep.h) and the Figs. 9-11 speed
# sweep (ttbi_speed.h): the default study writes every figure,
# fig4_car_displacement .. fig8_bridge_daf one each, fig9_11_speed the last three.
add_library(ttbi_sweep STATIC ttbi_sweep.c ttbi_speed.c)
set_target_properties(ttbi_sweep PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttbi_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_SOURCE_DIR}/generated)
target_link_libraries(ttbi_sweep PUBLIC ttb_study ttb_sweep ttb_models)
target_compile_definitions(ttbi_sweep PRIVATE "PUBLISHED_CSV=\"${published_csv}\"")

set(all_csvs "")
foreach(fig 4_car_displacement 5_car_acceleration 6_car_pitch 7_car_roll 8_bridge_daf)
  string(REGEX MATCH "^[0-9]" n ${fig})
  set(fig_csvs "")
  foreach(p a b c d)
    list(APPEND fig_csvs fig${n}${p}.csv)
  endforeach()
  list(APPEND all_csvs ${fig_csvs})
  ttb_study_program(fig${fig} PREFIX paper_study TEST fig${n} ${fig_csvs} fig${n}_published.csv)
  target_link_libraries(fig${fig} PRIVATE ttbi_sweep)
endforeach()
ttb_study_program(fig9_11_speed PREFIX paper_study TEST fig9_11 fig9_11_sweep.csv
  fig9_11_published.csv)
target_link_libraries(fig9_11_speed PRIVATE ttbi_sweep)

# Figs. 12-14 (Section 4.4): the train at v_cr over random rails (ttbi_irregular.h).
add_library(ttbi_irregular STATIC ttbi_irregular.c)
set_target_properties(ttbi_irregular PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttbi_irregular PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_SOURCE_DIR}/generated)
target_link_libraries(ttbi_irregular PUBLIC ttb_study ttb_models)
target_compile_definitions(ttbi_irregular PRIVATE "PUBLISHED_CSV=\"${published_csv}\"")
ttb_study_program(fig12_profiles PREFIX paper_study TEST fig12 fig12.csv)
ttb_study_program(fig13_car_irregular PREFIX paper_study TEST fig13 fig13.csv
  irregular_summary.csv fig13_published.csv)
ttb_study_program(fig14_pitch_roll_irregular PREFIX paper_study TEST fig14 fig14.csv
  irregular_summary.csv fig14_published.csv)
foreach(prog fig12_profiles fig13_car_irregular fig14_pitch_roll_irregular)
  target_link_libraries(${prog} PRIVATE ttbi_irregular)
endforeach()

ttb_study_program(ttbi_study PREFIX paper_study ${all_csvs} summary.csv fig9_11_sweep.csv
  published_vs_computed.csv fig12.csv fig13.csv fig14.csv irregular_summary.csv)
target_link_libraries(ttbi_study PRIVATE ttbi_sweep ttbi_irregular)

ttb_study_program(table5 PREFIX paper_study table5.csv)

# table4 generates models/magnetic_beam.lua with ttbgen and loads it (ttb_registry).
ttb_study_program(table4 PREFIX paper_study table4.csv
  GENERATES "MAGNETIC_BEAM_LUA=\"${CMAKE_SOURCE_DIR}/models/magnetic_beam.lua\"")

# The longest study starts first (ctest -j runs the highest COST first).
set_tests_properties(paper_study_ttbi_study PROPERTIES COST 1000)
