# ttb_app: the application layer over libttb: the registry (generate with
# ttbgen, compile, cache, dlopen), the run job, and what the commands share.
add_library(ttb_app STATIC ttb_cache.c ttb_registry.c ttb_run.c ttb_cli.c)
set_target_properties(ttb_app PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_app PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ttb>)
target_link_libraries(ttb_app PUBLIC libttb ttb_os ttb_models PRIVATE ttb_plot ${CMAKE_DL_LIBS})
add_library(ttb::app ALIAS ttb_app)

# The library's version, part of the key of every cached model (ttb_registry.c).
target_compile_definitions(ttb_app PRIVATE TTB_VERSION="${PROJECT_VERSION}")
