# runtime/app, the application layer over libttb, in two libraries:
# ttb_registry: the model registry (generate with ttbgen, compile, the checked
# cache, dlopen), which needs neither the shipped models nor plots;
add_library(ttb_registry STATIC ttb_registry.c ttb_cache.c)
set_target_properties(ttb_registry PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_registry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ttb>)
target_link_libraries(ttb_registry PUBLIC libttb ttb_os PRIVATE ${CMAKE_DL_LIBS})
# The library's version, part of the key of every cached model (ttb_registry.c).
target_compile_definitions(ttb_registry PRIVATE TTB_VERSION="${PROJECT_VERSION}")

# ttb_app: the run job and what the commands share, over the registry.
add_library(ttb_app STATIC ttb_run.c ttb_cli.c ttb_options.c)
set_target_properties(ttb_app PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(ttb_app PUBLIC ttb_registry ttb_models PRIVATE ttb_plot)
add_library(ttb::app ALIAS ttb_app)
