# Examples: one study per file, each reproducing a figure or table of the
# paper; each runs as a ctest into the build directory.

add_executable(three_mass_fig3 three_mass_fig3.c)
set_target_properties(three_mass_fig3 PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(three_mass_fig3 PRIVATE libttb ttb_shipped)
target_include_directories(three_mass_fig3 PRIVATE ${CMAKE_SOURCE_DIR}/generated)
add_test(NAME example_three_mass_fig3
  COMMAND sh -c "rm -f \"$1/fig3.csv\" && \"$0\" \"$1\" && test -s \"$1/fig3.csv\""
  $<TARGET_FILE:three_mass_fig3> ${CMAKE_CURRENT_BINARY_DIR}/out/three_mass_fig3)
