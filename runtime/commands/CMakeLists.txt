# The ttb program: ttb_main.c dispatches to one file per command. It is
# built into bin/ beside ttbgen, as it is installed (ttb_paths.h).
add_executable(ttb ttb_main.c ttb_cmd_run.c ttb_cmd_list.c ttb_cmd_info.c ttb_cmd_modes.c
  ttb_cmd_fit.c ttb_cmd_sweep.c ttb_cmd_check.c ttb_cmd_irregularity.c
  ttb_cmd_bridge_modes.c)
set_target_properties(ttb PROPERTIES C_EXTENSIONS OFF
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(ttb PRIVATE ttb_app ttb_sweep ttb_plot ttb_fit ttb_check)
if(TARGET ttbgen)
  add_dependencies(ttb ttbgen) # ttb runs it for model files
endif()
