# ttb_os: the operating-system plumbing over libttb: where the programs find
# each other (ttb_paths), child processes in their own groups (ttb_spawn), the
# signal handlers that end them (ttb_interrupt), and which file a user's
# block is (ttb_blocks). It links neither the models, nor MPI, nor gnuplot's
# code: ttbgen uses it as ttb does.
add_library(ttb_os STATIC ttb_paths.c ttb_spawn.c ttb_interrupt.c ttb_blocks.c)
set_target_properties(ttb_os PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_os PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ttb>)
target_link_libraries(ttb_os PUBLIC libttb)
add_library(ttb::os ALIAS ttb_os)
