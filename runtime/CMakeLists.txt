# The runtime in layers (docs/architecture.md):
#   lib/       libttb: the numerical library (no process is started)
#   sandbox/   ttb_sandbox: the one Lua sandbox of every description file
#   os/        ttb_os: program paths, child processes, signals, block files
#   plot/      ttb_plot: gnuplot plots, figures and spectra
#   sweep/     ttb_sweep: the sweep engine (threads, MPI ranks, Monte Carlo)
#   app/       ttb_registry: the generate-compile-cache-load registry, and over
#              it ttb_app: the run job and what the commands share
#   fit/       ttb_fit: the fitter (Ceres)
#   check/     ttb_check: the EN 1991-2 dynamic check of a bridge (HSLM-A)
#   commands/  the ttb program, one file per command
# and ttb_models: the shipped models' generated code with their list.
add_subdirectory(lib)
add_subdirectory(sandbox)
add_subdirectory(os)
add_subdirectory(plot)
add_subdirectory(sweep)

# The shipped models: every name in TTB_SHIPPED_MODELS whose generated/<name>.c
# exists. Adding a generated file re-runs the configuration.
set(TTB_SHIPPED_DECLS "")
set(TTB_SHIPPED_ENTRIES "")
set(TTB_SHIPPED_SOURCES "")
foreach(name IN LISTS TTB_SHIPPED_MODELS)
  if(EXISTS "${CMAKE_SOURCE_DIR}/generated/${name}.c")
    string(APPEND TTB_SHIPPED_DECLS "extern const ttb_model ${name}_model;\n")
    string(APPEND TTB_SHIPPED_ENTRIES "    &${name}_model,\n")
    list(APPEND TTB_SHIPPED_SOURCES "${CMAKE_SOURCE_DIR}/generated/${name}.c")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/generated")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ttb_shipped_list.c" @ONLY CONTENT
"/* Written by runtime/CMakeLists.txt from TTB_SHIPPED_MODELS; do not edit. */
#include \"ttb_shipped.h\"

@TTB_SHIPPED_DECLS@
const ttb_model *const ttb_shipped_models[] = {
@TTB_SHIPPED_ENTRIES@    0};
")
add_library(ttb_models STATIC "${CMAKE_CURRENT_BINARY_DIR}/ttb_shipped_list.c"
  ${TTB_SHIPPED_SOURCES})
target_include_directories(ttb_models PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/generated> $<INSTALL_INTERFACE:include/ttb/models>)
target_link_libraries(ttb_models PUBLIC libttb)
add_library(ttb::models ALIAS ttb_models)

add_subdirectory(app)
add_subdirectory(fit)
add_subdirectory(check)
add_subdirectory(commands)
