# libttb: the numerical library, C99. It sees a model only through
# include/ttb/ttb_model.h, reads and writes files, and starts no process.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
# Random track profiles, their spectra and Sperling's ride index: FFTW (Debian libfftw3-dev).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# The bdf method: CVODE with KLU (SuiteSparse) or dense LU (Debian libsundials-dev;
# the components are listed in the top CMakeLists.txt, for the installed config too).
# newmark, hht and the static solver call KLU directly (ttb_klu.c): SUNDIALS::KLU,
# the target SUNDIALS' package defines for the KLU it was built with.
find_package(SUNDIALS 6 REQUIRED COMPONENTS ${TTB_SUNDIALS_COMPONENTS})

# The kernels a generated model with substructures calls (ttb_subsys.h,
# ttb_substructure.h) and what they need: position-independent, so that the
# generator links them into the model's shared object (generator/verify.cpp),
# which then depends on no symbol of the program that loads it.
add_library(ttb_kernels STATIC
  ttb_status.c ttb_text.c
  ttb_sub_spec.c ttb_sub_layout.c ttb_sub_pattern.c ttb_sub_assemble.c ttb_sub_kernels.c ttb_subsys.c ttb_subsys_sens.c)
set_target_properties(ttb_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON C_EXTENSIONS OFF
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(ttb_kernels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/ttb> $<INSTALL_INTERFACE:include/ttb>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttb_kernels PUBLIC m)
set_source_files_properties(ttb_sub_kernels.c ttb_subsys.c PROPERTIES COMPILE_OPTIONS "-O3")

add_library(libttb STATIC
  ttb_names.c ttb_params.c ttb_hash.c ttb_random.c ttb_parallel.c
  ttb_spline.c ttb_instance.c ttb_instance_inputs.c ttb_profile.c ttb_bridge_modes.c ttb_fe_beam.c ttb_irregularity.c ttb_rails.c ttb_psd.c
  ttb_simulate.c ttb_integrate.c ttb_events.c ttb_rk4.c ttb_dopri5.c ttb_bdf.c ttb_newmark.c
  ttb_dense.c ttb_klu.c ttb_band.c ttb_static.c ttb_modes.c
  ttb_history.c ttb_decimate.c ttb_recorder.c ttb_event_log.c ttb_summary.c ttb_fs.c ttb_fileset.c ttb_csv.c ttb_table.c
  ttb_en1991.c ttb_sperling.c ttb_comfort.c ttb_sample.c ttb_number.c)
set_target_properties(libttb PROPERTIES OUTPUT_NAME ttb C_EXTENSIONS OFF)
target_include_directories(libttb PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/ttb> $<INSTALL_INTERFACE:include/ttb>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libttb PUBLIC ttb_kernels m Threads::Threads PRIVATE PkgConfig::LAPACKE PkgConfig::FFTW3
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixsparse
  SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolklu SUNDIALS::KLU)
add_library(ttb::ttb ALIAS libttb)
if(TTB_SANITIZE) # a program linking the installed libttb needs the runtimes too
  target_link_options(libttb INTERFACE ${TTB_SANITIZE_FLAGS})
endif()
set_source_files_properties(ttb_integrate.c ttb_rk4.c ttb_dopri5.c ttb_newmark.c PROPERTIES COMPILE_OPTIONS "-O3")
