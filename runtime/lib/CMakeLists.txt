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

# The files are in one folder per group (docs/architecture.md): base/ (what
# every group uses), instance/, inputs/, ode/, linalg/, records/, assess/ and
# substructure/. The public headers are include/ttb's; the private ones
# (ttb_stepper.h, ttb_klu.h, ttb_sub_data.h) are in the folders of the groups
# that implement them, seen by the other groups' files.
set(libttb_private ${CMAKE_CURRENT_SOURCE_DIR}/ode ${CMAKE_CURRENT_SOURCE_DIR}/linalg
  ${CMAKE_CURRENT_SOURCE_DIR}/substructure)

# The kernels a generated model with substructures calls (ttb_subsys.h,
# ttb_substructure.h) and what they need: position-independent, so that the
# generator links them into the model's shared object (generator/verify.cpp),
# which then depends on no symbol of the program that loads it.
add_library(ttb_kernels STATIC
  base/ttb_status.c
  base/ttb_text.c
  substructure/ttb_sub_spec.c
  substructure/ttb_sub_layout.c
  substructure/ttb_sub_pattern.c
  substructure/ttb_sub_assemble.c
  substructure/ttb_sub_kernels.c
  substructure/ttb_subsys.c
  substructure/ttb_subsys_sens.c)
set_target_properties(ttb_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON C_EXTENSIONS OFF
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(ttb_kernels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/ttb> $<INSTALL_INTERFACE:include/ttb>
  PRIVATE ${libttb_private})
target_link_libraries(ttb_kernels PUBLIC m)
set_source_files_properties(substructure/ttb_sub_kernels.c substructure/ttb_subsys.c
  PROPERTIES COMPILE_OPTIONS "-O3")

add_library(libttb STATIC
  base/ttb_names.c
  base/ttb_hash.c
  base/ttb_random.c
  base/ttb_parallel.c
  base/ttb_number.c
  instance/ttb_params.c
  instance/ttb_instance.c
  instance/ttb_instance_inputs.c
  instance/ttb_simulate.c
  inputs/ttb_spline.c
  inputs/ttb_profile.c
  inputs/ttb_bridge_modes.c
  inputs/ttb_irregularity.c
  inputs/ttb_rails.c
  inputs/ttb_psd.c
  ode/ttb_integrate.c
  ode/ttb_events.c
  ode/ttb_event_log.c
  ode/ttb_rk4.c
  ode/ttb_dopri5.c
  ode/ttb_bdf.c
  ode/ttb_newmark.c
  ode/ttb_static.c
  linalg/ttb_dense.c
  linalg/ttb_klu.c
  linalg/ttb_lowrank.c
  linalg/ttb_band.c
  linalg/ttb_modes.c
  linalg/ttb_fe_beam.c
  records/ttb_history.c
  records/ttb_decimate.c
  records/ttb_recorder.c
  records/ttb_summary.c
  records/ttb_fs.c
  records/ttb_fileset.c
  records/ttb_csv.c
  records/ttb_table.c
  assess/ttb_en1991.c
  assess/ttb_sperling.c
  assess/ttb_comfort.c
  assess/ttb_sample.c)
set_target_properties(libttb PROPERTIES OUTPUT_NAME ttb C_EXTENSIONS OFF)
target_include_directories(libttb PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/ttb> $<INSTALL_INTERFACE:include/ttb>
  PRIVATE ${libttb_private})
target_link_libraries(libttb PUBLIC ttb_kernels m Threads::Threads PRIVATE PkgConfig::LAPACKE PkgConfig::FFTW3
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixsparse
  SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolklu SUNDIALS::KLU)
add_library(ttb::ttb ALIAS libttb)
if(TTB_SANITIZE) # a program linking the installed libttb needs the runtimes too
  target_link_options(libttb INTERFACE ${TTB_SANITIZE_FLAGS})
endif()
set_source_files_properties(ode/ttb_integrate.c ode/ttb_rk4.c ode/ttb_dopri5.c ode/ttb_newmark.c
  linalg/ttb_lowrank.c PROPERTIES COMPILE_OPTIONS "-O3")
