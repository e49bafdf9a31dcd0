# ttb_app: the application layer over libttb: the registry (generate with
# ttbgen, compile, cache, dlopen), gnuplot plots and figures, the run job,
# the sweep engine (threads, MPI ranks, its file and plots), where the
# programs find each other, and what the commands share.
add_library(ttb_app STATIC
  ttb_paths.c ttb_spawn.c ttb_interrupt.c ttb_blocks.c ttb_cache.c ttb_registry.c ttb_gnuplot.c ttb_plot.c
  ttb_figure.c ttb_spectrum_plot.c ttb_run.c ttb_cli.c
  ttb_sweep.c ttb_sweep_inputs.c ttb_sweep_file.c ttb_sweep_run.c ttb_sweep_mpi.c ttb_sweep_plot.c
  ttb_sweep_montecarlo.c ttb_sweep_montecarlo_plot.c)
set_target_properties(ttb_app PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_app PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ttb>)
target_link_libraries(ttb_app PUBLIC libttb ttb_models ${CMAKE_DL_LIBS})

# MPI (found at the top) for sweeps over ranks (ttb_sweep_mpi.h).
if(MPI_C_FOUND)
  target_compile_definitions(ttb_app PRIVATE TTB_HAVE_MPI)
  target_link_libraries(ttb_app PUBLIC MPI::MPI_C)
  message(STATUS "ttb: sweeps over MPI ranks (MPI ${MPI_C_VERSION})")
else()
  message(STATUS "ttb: no MPI found; sweeps run on one machine")
endif()
add_library(ttb::app ALIAS ttb_app)

# The library's version, part of the key of every cached model (ttb_registry.c).
target_compile_definitions(ttb_app PRIVATE TTB_VERSION="${PROJECT_VERSION}")
