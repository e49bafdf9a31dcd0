# runtime/plot: a run's plots and multi-panel figures (gnuplot), over the
# hand-written models of tests/lib.
foreach(area plot figure)
  ttb_runtime_test(${area})
endforeach()
