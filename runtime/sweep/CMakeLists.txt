# ttb_sweep: the sweep engine of `ttb sweep`, `ttb check` and the studies: a
# grid and statistics from their text, one point's run and its inputs
# (ttb_sweep, ttb_sweep_inputs), the points over threads and MPI ranks
# (ttb_sweep_run, ttb_sweep_mpi), the resumable result file (ttb_sweep_file),
# Monte Carlo over seeds (ttb_sweep_montecarlo) and their curves
# (ttb_sweep_plot, ttb_sweep_montecarlo_plot).
add_library(ttb_sweep STATIC
  ttb_sweep.c ttb_sweep_inputs.c ttb_sweep_file.c ttb_sweep_run.c ttb_sweep_mpi.c ttb_sweep_plot.c
  ttb_sweep_montecarlo.c ttb_sweep_montecarlo_plot.c)
set_target_properties(ttb_sweep PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttb_sweep PUBLIC libttb ttb_plot)

# MPI (found at the top) for sweeps over ranks (ttb_sweep_mpi.h).
if(MPI_C_FOUND)
  target_compile_definitions(ttb_sweep PRIVATE TTB_HAVE_MPI)
  target_link_libraries(ttb_sweep PUBLIC MPI::MPI_C)
  message(STATUS "ttb: sweeps over MPI ranks (MPI ${MPI_C_VERSION})")
else()
  message(STATUS "ttb: no MPI found; sweeps run on one machine")
endif()
