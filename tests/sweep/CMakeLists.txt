# ttb sweep end to end: identical files on 1 and 2 threads and on 2 MPI ranks,
# a resume after SIGKILL, a refused resume, the paper's Figs. 9-11 sweep
# converged (a subset), and every bad input with its message.
find_program(MPIRUN NAMES mpirun mpiexec)
set(mpirun "")
if(MPI_C_FOUND AND MPIRUN)
  set(mpirun ${MPIRUN})
  if(TTB_SANITIZE)
    # Under the sanitizers the ranks unwind every allocation fully: Open MPI's
    # components are loaded with dlopen and allocate at MPI_Init, and only a
    # full stack names the library that LeakSanitizer's suppressions match
    # (tests/sanitize/lsan.supp). Everything else unwinds fast (sanitize.sh).
    configure_file(${CMAKE_SOURCE_DIR}/tests/sanitize/mpirun_full_unwind.sh.in
      ${CMAKE_CURRENT_BINARY_DIR}/mpirun_full_unwind.sh @ONLY)
    set(mpirun ${CMAKE_CURRENT_BINARY_DIR}/mpirun_full_unwind.sh)
  endif()
endif()
add_test(NAME sweep_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_cli.sh
  $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/tmp_cli ${mpirun})
# MPI ranks started with other arguments are refused (test_sweep_mpi_ranks.sh).
add_test(NAME sweep_mpi_ranks COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_mpi_ranks.sh
  $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/tmp_mpi_ranks ${mpirun})

# A C test: the program PROGRAM.c linked to the library LIB, run as test NAME.
function(c_test name program lib)
  add_executable(${program} ${program}.c)
  set_target_properties(${program} PROPERTIES C_EXTENSIONS OFF)
  target_link_libraries(${program} PRIVATE ${lib})
  target_include_directories(${program} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  add_test(NAME ${name} COMMAND ${program})
endfunction()

# The study's tolerances against a hundredth of them on a subset of its grid.
c_test(sweep_convergence test_sweep_convergence ttbi_sweep)

add_test(NAME sweep_montecarlo_cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_montecarlo_cli.sh
  $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/tmp_montecarlo_cli ${mpirun})

# The Monte Carlo over seeds against closed forms: sample statistics, the
# groups, the rail at a point, a linear model's mean-square response.
c_test(sweep_montecarlo test_montecarlo "ttb_sweep;ttb_models")

# Each bad input: a message naming what is wrong, a non-zero exit, no crash.
set(expect_failure ${CMAKE_SOURCE_DIR}/tests/expect_failure.sh)
set(out ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/a_file "not a folder\n")
function(bad_sweep name pattern)
  add_test(NAME sweep_bad_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> sweep ${ARGN})
endfunction()
bad_sweep(empty "--vary v=: no values" moving_force --vary v= --out ${out})
bad_sweep(empty_value "--vary v=1,,2: an empty value" moving_force --vary v=1,,2 --out ${out})
bad_sweep(reversed "--vary v=3:1:0.5: the range runs backwards \\(3 > 1\\)"
  moving_force --vary v=3:1:0.5 --out ${out})
bad_sweep(zero_step "--vary v=1:3:0: the step must be positive, not 0"
  moving_force --vary v=1:3:0 --out ${out})
bad_sweep(not_a_range "--vary v=1:3: a range is a:b:step" moving_force --vary v=1:3 --out ${out})
bad_sweep(unknown_parameter "--vary vv=1,2: model moving_force has no parameter 'vv'; did you mean 'v'"
  moving_force --vary vv=1,2 --out ${out})
bad_sweep(unknown_report "--vary v=1,2\\*vcr: model moving_force has no report 'vcr'"
  moving_force --vary v=1,2*vcr --out ${out})
bad_sweep(unknown_output "--collect dafx:max_abs: model moving_force has no output 'dafx'; did you mean 'daf'"
  moving_force --vary v=1,2 --collect dafx:max_abs --out ${out})
bad_sweep(unknown_statistic "--collect daf:peak: unknown statistic 'peak' \\(max_abs, max, min, rms"
  moving_force --vary v=1,2 --collect daf:peak --out ${out})
bad_sweep(not_finite "--vary v=1,nan: 'nan' is not a finite number" moving_force --vary v=1,nan --out ${out})
bad_sweep(infinite "--vary v=1:inf:1: 'inf' is not a finite number" moving_force --vary v=1:inf:1 --out ${out})
bad_sweep(repeated_value "--vary v=1,2,1: the value 1 is given twice" moving_force --vary v=1,2,1 --out ${out})
bad_sweep(varied_twice "--vary v=3: v is varied twice" moving_force --vary v=1,2 --vary v=3 --out ${out})
bad_sweep(set_and_varied "--vary v=1,2: v is also given by --set"
  moving_force --set v=5 --vary v=1,2 --out ${out})
bad_sweep(too_many "the grid has 20000 points, more than 10000: check the --vary ranges, or pass --yes"
  moving_force --vary v=1:200:1 --vary c=1:100:1 --out ${out})
bad_sweep(unwritable "cannot create directory .*a_file/out: Not a directory"
  moving_force --vary v=10,20 --out ${CMAKE_CURRENT_BINARY_DIR}/a_file/out)
bad_sweep(no_vary "nothing to sweep: give --vary" moving_force --out ${out})
bad_sweep(threads "--threads 0: a whole number from 1 to 256" moving_force --vary v=1,2 --threads 0)

# The sweep engine's units over the hand-written models of tests/lib
# (ttb_sweep_run.h: threads, the resumable file, statistics).
ttb_runtime_test(sweep)
