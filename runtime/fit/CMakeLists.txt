# ttb_fit: calibration of model parameters (`ttb fit`); C99 except the Ceres
# glue ttb_lsq.cc.
find_package(Ceres REQUIRED)

add_library(ttb_fit STATIC
  ttb_fit_file.c ttb_sens.c ttb_fit_problem.c ttb_fit_eval.c
  ttb_lsq.cc ttb_fit.c ttb_fit_report.c)
set_target_properties(ttb_fit PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttb_fit PUBLIC libttb ttb_sandbox ttb_plot PRIVATE Ceres::ceres)

# The data generator of the fit examples (examples/fit_*.lua).
add_executable(fit_make_data ${CMAKE_SOURCE_DIR}/examples/fit_make_data.c)
set_target_properties(fit_make_data PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(fit_make_data PRIVATE ttb_fit ttb_app)
