# The ttb program end to end (runtime/commands): each command with the real
# generator and the shipped models, its options and the files it reads, a
# message for each mistake. (The hostile command lines are cases of
# tests/hostile.)
set(expect_failure ${CMAKE_SOURCE_DIR}/tests/expect_failure.sh)

# The exit codes of every command (0 ok, 2 bad usage, 1 failure) and a run of
# a model file through the fake generator (tests/fake_ttbgen.sh.in).
add_test(NAME runtime_cli COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh"
  $<TARGET_FILE:ttb> "${FAKE_TTBGEN}" "${CMAKE_CURRENT_BINARY_DIR}/tmp_cli")

# ---- ttb run: a user's model file, structural arguments, bad overrides ----
set(ttb_cache ${CMAKE_CURRENT_BINARY_DIR}/cli_cache)
add_test(NAME cli_user_model_file
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${ttb_cache}
          $<TARGET_FILE:ttb> run ${CMAKE_CURRENT_SOURCE_DIR}/variant.lua --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
set_tests_properties(cli_user_model_file PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*variant.csv")
# Structural arguments (arg()) through the command line: closed forms, the
# cache's entries, the shipped ttbi_train generated with other arguments.
add_test(NAME cli_args COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/args.sh $<TARGET_FILE:ttb>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_args)
# a negative suspension stiffness: the body falls off the unstable equilibrium
# at a step the modes allow, until the state is beyond 1e100
add_test(NAME cli_blowup
  COMMAND ${expect_failure} "solution diverged at step [0-9]+, t = .*: state component (yv|th).*try a smaller step, e.g. --dt"
  $<TARGET_FILE:ttb> run three_mass --set k=-1e7 --method rk4 --dt 0.001 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME cli_negative_mass_override
  COMMAND ${expect_failure} "mass matrix not positive definite at coordinate yv"
  $<TARGET_FILE:ttb> run three_mass --set Mv=-5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME cli_unknown_parameter
  COMMAND ${expect_failure} "has no parameter 'Mvv'; did you mean 'Mv'"
  $<TARGET_FILE:ttb> run three_mass --set Mvv=5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
add_test(NAME cli_model_file_error
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${ttb_cache}
          ${expect_failure} "^ttbgen: .*unknown_name.lua:5: unknown name 'sinn'"
          $<TARGET_FILE:ttb> run ${CMAKE_SOURCE_DIR}/tests/hostile/bad_models/unknown_name.lua --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overrides.txt "# as ttb fit writes them\nc = 1234\nv=7\nnot an override\n")
add_test(NAME cli_set_file_bad_line
  COMMAND ${expect_failure} "overrides.txt:4: expected name=value, got 'notanoverride'"
  $<TARGET_FILE:ttb> run three_mass --set-file ${CMAKE_CURRENT_BINARY_DIR}/overrides.txt --out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

# ---- ttb run --modes: bridges given by their modes ----
# Each malformed mode or
# shape file, a message naming file and line, a non-zero exit.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad_modes)
function(bad_modes name files pattern)
  add_test(NAME bridges_bad_modes_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> run modal_crossing
      --modes bridge=${files} --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/bridges/bad_out
    WORKING_DIRECTORY ${bad})
endfunction()
bad_modes(negative_mass modes_negative_mass.csv,shapes.csv
  "^ttb: modes_negative_mass.csv:5: column 3 \\(m \\[kg\\]\\): modal mass -15000 kg must be positive")
bad_modes(zero_frequency modes_zero_frequency.csv,shapes.csv
  "^ttb: modes_zero_frequency.csv:3: column 2 \\(f \\[Hz\\]\\): natural frequency 0 Hz must be positive")
bad_modes(damping modes_damping.csv,shapes.csv
  "^ttb: modes_damping.csv:4: column 4 \\(zeta \\[1\\]\\): damping ratio 1.5 must lie in \\[0, 1\\)")
bad_modes(order modes_order.csv,shapes.csv
  "^ttb: modes_order.csv:4: column 1 \\(mode\\): mode 3 where mode 2 belongs")
bad_modes(too_many modes_too_many.csv,shapes.csv
  "^ttb: modes_too_many.csv:7: mode 5, but bridge bridge of model modal_crossing has 4 modes")
bad_modes(missing_mass modes_missing_mass.csv,shapes.csv
  "^ttb: modes_missing_mass.csv:2: no column for the modal mass of each mode")
bad_modes(mass_unit modes_mass_unit.csv,shapes.csv
  "^ttb: modes_mass_unit.csv:2: column 3 \\(m \\[t\\]\\): in t, but modal mass is in kg")
bad_modes(short_row modes_short_row.csv,shapes.csv
  "^ttb: modes_short_row.csv:6: 3 fields, the header has 4")
bad_modes(fewer_modes modes_two.csv,shapes.csv
  "^ttb: shapes.csv:1: column 4 \\(C_3 \\[1\\]\\): a shape of mode 3, but modes_two.csv lists 2 modes")
bad_modes(extra_mode modes.csv,shapes_extra_mode.csv
  "^ttb: shapes_extra_mode.csv:1: column 6 \\(C_5 \\[1\\]\\): a shape of mode 5, but modes.csv lists 4 modes")
bad_modes(missing_shape modes.csv,shapes_missing.csv
  "^ttb: shapes_missing.csv:1: no column for the shape of mode 4 along line C")
bad_modes(unknown_line modes.csv,shapes_line.csv
  "^ttb: shapes_line.csv:1: column 5 \\(R_4 \\[1\\]\\): not a shape column: call it LINE_MODE")
bad_modes(unsorted modes.csv,shapes_unsorted.csv
  "^ttb: shapes_unsorted.csv:8: column 1 \\(x \\[m\\]\\): position 14 m is below line 7's 15 m")
bad_modes(one_file modes.csv "^ttb: --modes takes NAME=MODES.csv,SHAPES.csv: two files")
add_test(NAME bridges_bad_modes_name
  COMMAND ${expect_failure} "^ttb: model modal_crossing has no bridge 'deck' given by modes"
    $<TARGET_FILE:ttb> run modal_crossing --modes deck=modes.csv,shapes.csv --no-plot
    --out ${CMAKE_CURRENT_BINARY_DIR}/bridges/bad_out
  WORKING_DIRECTORY ${bad})

# ---- ttb bridge-modes ----
# It writes what ttb run --modes reads: the beam's FE modes
# against its sine modes.
add_test(NAME bridges_bridge_modes_run COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bridge_modes_run.sh
  $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/bridges/bridge_modes_run)

# Each bad option of ttb bridge-modes: a message naming it, exit 2 (or 1
# for a beam that cannot be solved).
function(bad_bridge name pattern)
  add_test(NAME bridges_bad_option_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> bridge-modes ${ARGN}
      --out ${CMAKE_CURRENT_BINARY_DIR}/bridges/bad_out)
endfunction()
bad_bridge(no_beam "give the bridge: --spans" --spans 30)
bad_bridge(span "span 2: length -5 m must be positive" --spans 30,-5 --EI 1e10 --mu 1e4)
bad_bridge(supports "--supports: 2 given, but 2 spans have 3 supports" --spans 30,30 --EI 1e10
  --mu 1e4 --supports pinned,fixed)
bad_bridge(support_kind "--supports takes pinned, fixed, free or elastic:KV\\[:KR\\]" --spans 30
  --EI 1e10 --mu 1e4 --supports pinned,hinged)
bad_bridge(rigid "free to move as a rigid body" --spans 30 --EI 1e10 --mu 1e4 --supports free,free)
bad_bridge(modes "41 modes: the beam has 40 unknowns" --spans 30 --EI 1e10 --mu 1e4 --elements 20
  --modes 41)
bad_bridge(rayleigh "Rayleigh damping gives mode 3 .* the ratio .*, not below 1" --spans 30
  --EI 1e10 --mu 1e4 --rayleigh 0.5:3:4)
bad_bridge(rayleigh_form "--rayleigh takes ZETA:F1:F2" --spans 30 --EI 1e10 --mu 1e4
  --rayleigh 0.02:3)
bad_bridge(zeta "damping ratio 1.5: must lie in \\[0, 1\\)" --spans 30 --EI 1e10 --mu 1e4 --zeta 1.5)

# ---- ttb run --input and ttb irregularity: track profiles ----
# Each malformed profile: a message naming file and line, a non-zero exit.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad_profiles)
function(bad_profile name pattern)
  add_test(NAME irregularity_bad_profile_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> run profile_follower
      --input zeta=${name}.csv --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/irregularity/bad_out
    WORKING_DIRECTORY ${bad})
endfunction()
bad_profile(unsorted "^ttb: unsorted.csv:5: column 1 \\(x \\[m\\]\\): position 1 m is below line 4's 1.5 m")
bad_profile(repeated "^ttb: repeated.csv:5: column 1 \\(x \\[m\\]\\): position 0.5 m repeats line 4's")
bad_profile(nan_position "^ttb: nan_position.csv:3: column 1 \\(x \\[m\\]\\): 'nan' is not a finite number")
bad_profile(inf_value "^ttb: inf_value.csv:3: column 2 \\(zeta \\[m\\]\\): 'inf' is not a finite number")
bad_profile(millimetres "^ttb: millimetres.csv:1: column 2 \\(zeta \\[mm\\]\\): in mm, but input zeta is in m")
bad_profile(kilometres "^ttb: kilometres.csv:1: column 1 \\(x \\[km\\]\\): in km, but the position is in m")
bad_profile(no_unit "^ttb: no_unit.csv:1: column 1 \\(x\\): no unit")
bad_profile(one_row "^ttb: one_row.csv:2: one sample only")
bad_profile(no_column "^ttb: no_column.csv:1: no column for input zeta")
bad_profile(short "^ttb: short.csv:2002: the profile of input zeta ends at x = 90 m, but model profile_follower reads it up to x = 200 m \\(at t = 10 s\\)")
bad_profile(missing "^ttb: input zeta: cannot read data file missing.csv")
add_test(NAME irregularity_bad_input_name
  COMMAND ${expect_failure} "model profile_follower has no input 'zeta_R'; did you mean 'zeta'" $<TARGET_FILE:ttb>
    run profile_follower --input zeta_R=short.csv --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/irregularity/bad_out
  WORKING_DIRECTORY ${bad})

# Each bad option of ttb irregularity: a message naming it, exit 2.
function(bad_option name pattern)
  add_test(NAME irregularity_bad_option_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> irregularity ${ARGN}
      --out ${CMAKE_CURRENT_BINARY_DIR}/irregularity/bad_out/p.csv)
endfunction()
bad_option(amplitude_zero "spectrum german-low: the amplitude A_v = 0 must be positive" --amplitude 0)
bad_option(amplitude_negative "spectrum paper: the amplitude A_r = -1e-06 must be positive" --spectrum paper --amplitude -1e-6)
bad_option(band_reversed "band 120 to 1 m: the wavelengths must be positive, the shortest first" --band 120:1)
bad_option(band_zero "band 0 to 50 m" --band 0:50)
bad_option(band_form "--band takes A:B" --band 1-120)
bad_option(spacing "spacing 0.6 m: must be positive and below half the shortest wavelength \\(1 m\\)" --dx 0.6)
bad_option(correlation "correlation 2 of the rails: must lie in \\[-1, 1\\]" --correlation 2)
bad_option(spectrum "unknown spectrum 'fra7' \\(paper, german-low" --spectrum fra7)
bad_option(seed "--seed takes a whole number" --seed -3)
bad_option(names "--names takes one or two identifiers" --names "a,b,c")
