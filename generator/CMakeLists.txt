# ttbgen: the model compiler (C++17, GiNaC, embedded Lua 5.4 in the project's
# sandbox). It is built into bin/ beside ttb, as it is installed: it finds the
# block library and the headers relative to itself (runtime/os/ttb_paths.h).
add_library(ttbgen_core STATIC
  functions.cpp symbols.cpp lua_frontend.cpp blame.cpp watchdog.cpp progress.cpp lagrange.cpp dag.cpp derivative.cpp statements.cpp cwriter.cpp ldl.cpp emit.cpp verify.cpp)
target_include_directories(ttbgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttbgen_core PUBLIC PkgConfig::GINAC libttb ttb_sandbox ttb_os ttb_registry
  ${CMAKE_DL_LIBS})

# The generator's identity for the source hash of every emitted file: a change
# to any of these re-configures and so marks generated/ stale.
file(GLOB generator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(APPEND generator_sources ${CMAKE_SOURCE_DIR}/include/ttb/ttb_model.h
     ${CMAKE_SOURCE_DIR}/include/ttb/ttb_spline.h ${CMAKE_SOURCE_DIR}/runtime/lib/inputs/ttb_spline.c)
list(SORT generator_sources)
set(generator_identity "")
foreach(f IN LISTS generator_sources)
  file(SHA1 ${f} h)
  string(APPEND generator_identity ${h})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
endforeach()
string(SHA1 TTB_GENERATOR_HASH "${generator_identity}")

add_executable(ttbgen main.cpp)
set_target_properties(ttbgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(ttbgen PRIVATE ttbgen_core)
target_compile_definitions(ttbgen PRIVATE TTB_GENERATOR_HASH="${TTB_GENERATOR_HASH}")

# cmake --build build --target regenerate: re-emit generated/ from models/.
set(regenerate_commands)
foreach(name IN LISTS TTB_SHIPPED_MODELS)
  list(APPEND regenerate_commands COMMAND ttbgen ${CMAKE_SOURCE_DIR}/models/${name}.lua
       --out ${CMAKE_SOURCE_DIR}/generated)
endforeach()
add_custom_target(regenerate ${regenerate_commands}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DEPENDS ttbgen VERBATIM)
