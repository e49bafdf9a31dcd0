# ttb_plot: drawing with gnuplot: the launcher and its one quoting function
# (ttb_gnuplot), a run's outputs over time (ttb_plot), multi-panel figures
# (ttb_figure) and spectra on log-log axes (ttb_spectrum_plot).
add_library(ttb_plot STATIC ttb_gnuplot.c ttb_plot.c ttb_figure.c ttb_spectrum_plot.c)
set_target_properties(ttb_plot PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_plot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/ttb>)
target_link_libraries(ttb_plot PUBLIC libttb PRIVATE ttb_os)
add_library(ttb::plot ALIAS ttb_plot)
