# Bridges given by their modes (ttb run --modes): each malformed mode or
# shape file, a message naming file and line, a non-zero exit.
set(expect_failure ${CMAKE_SOURCE_DIR}/tests/expect_failure.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)
function(bad_modes name files pattern)
  add_test(NAME bridges_bad_modes_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> run modal_crossing
      --modes bridge=${files} --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out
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
    --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out
  WORKING_DIRECTORY ${bad})

# Modes of continuous beams by finite elements against closed forms.
add_executable(test_fe_beam test_fe_beam.c)
set_target_properties(test_fe_beam PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_fe_beam PRIVATE libttb)
target_include_directories(test_fe_beam PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME bridges_fe_beam COMMAND test_fe_beam)
add_executable(test_band test_band.c)
set_target_properties(test_band PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_band PRIVATE libttb)
target_include_directories(test_band PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME bridges_band COMMAND test_band)

# ttb bridge-modes writes what ttb run --modes reads: the beam's FE modes
# against its sine modes.
add_test(NAME bridges_bridge_modes_run COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bridge_modes_run.sh
  $<TARGET_FILE:ttb> ${CMAKE_CURRENT_BINARY_DIR}/bridge_modes_run)

# Each bad option of ttb bridge-modes: a message naming it, exit 2 (or 1
# for a beam that cannot be solved).
function(bad_bridge name pattern)
  add_test(NAME bridges_bad_option_${name}
    COMMAND ${expect_failure} "${pattern}" $<TARGET_FILE:ttb> bridge-modes ${ARGN}
      --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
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

# The approach track's static rail deflection under one wheel against the
# beam on an elastic foundation (and the model's own modal solution).
add_test(NAME bridges_approach_static
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${TTB_TEST_CACHE}
    sh ${CMAKE_CURRENT_SOURCE_DIR}/approach_static.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_SOURCE_DIR}/approach_static.lua ${CMAKE_CURRENT_BINARY_DIR}/approach_static)
