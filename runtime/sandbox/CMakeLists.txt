# ttb_sandbox: the Lua sandbox of model files, fit files and every later
# description file (C; used by ttbgen and by the commands).
add_library(ttb_sandbox STATIC ttb_sandbox.c)
set_target_properties(ttb_sandbox PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_sandbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttb_sandbox PUBLIC PkgConfig::LUA libttb)
