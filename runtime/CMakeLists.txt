# libttb: the C99 runtime library; ttb_shipped: the shipped models' generated
# code and their list; ttb: the command-line program.

get_filename_component(TTB_ROOT "${CMAKE_CURRENT_SOURCE_DIR}" DIRECTORY)

add_library(libttb STATIC
  ttb_status.c ttb_names.c
  ttb_integrate.c ttb_rk4.c ttb_dopri5.c
  ttb_lu.c ttb_static.c ttb_params.c ttb_spline.c ttb_work.c ttb_modes.c ttb_recorder.c
  ttb_fs.c ttb_record.c ttb_csv.c ttb_summary.c
  ttb_gnuplot.c ttb_plot.c ttb_figure.c
  ttb_registry.c ttb_run.c)
set_target_properties(libttb PROPERTIES OUTPUT_NAME ttb C_EXTENSIONS OFF)
target_include_directories(libttb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libttb PUBLIC m ${CMAKE_DL_LIBS})

# Where ttb_registry.c finds the generator and the Lua library by default.
if(TARGET ttbgen)
  set(TTB_GEN_PATH "$<TARGET_FILE:ttbgen>")
else()
  set(TTB_GEN_PATH "${CMAKE_BINARY_DIR}/generator/ttbgen")
endif()
set_property(SOURCE ttb_registry.c APPEND PROPERTY COMPILE_DEFINITIONS
  "TTB_GEN_DEFAULT=\"${TTB_GEN_PATH}\"" "TTB_LIB_DEFAULT=\"${TTB_ROOT}/models\"")

# The shipped models: every name in TTB_SHIPPED_MODELS whose generated/<name>.c
# exists. Adding a generated file re-runs the configuration.
set(TTB_SHIPPED_DECLS "")
set(TTB_SHIPPED_ENTRIES "")
set(TTB_SHIPPED_SOURCES "")
foreach(name IN LISTS TTB_SHIPPED_MODELS)
  if(EXISTS "${TTB_ROOT}/generated/${name}.c")
    string(APPEND TTB_SHIPPED_DECLS "extern const ttb_model ${name}_model;\n")
    string(APPEND TTB_SHIPPED_ENTRIES "    &${name}_model,\n")
    list(APPEND TTB_SHIPPED_SOURCES "${TTB_ROOT}/generated/${name}.c")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${TTB_ROOT}/generated")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ttb_shipped_list.c" @ONLY CONTENT
"/* Written by runtime/CMakeLists.txt from TTB_SHIPPED_MODELS; do not edit. */
#include \"ttb_shipped.h\"

@TTB_SHIPPED_DECLS@
const ttb_model *const ttb_shipped_models[] = {
@TTB_SHIPPED_ENTRIES@    0};
")
add_library(ttb_shipped STATIC "${CMAKE_CURRENT_BINARY_DIR}/ttb_shipped_list.c"
  ${TTB_SHIPPED_SOURCES})
target_include_directories(ttb_shipped PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${TTB_ROOT}/generated)
target_link_libraries(ttb_shipped PUBLIC m)

add_executable(ttb ttb_main.c ttb_cli.c ttb_modes_cmd.c)
set_target_properties(ttb PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(ttb PRIVATE libttb ttb_shipped)
if(TARGET ttbgen)
  add_dependencies(ttb ttbgen) # ttb runs it for model files
endif()
add_subdirectory(fit)
