# ttbgen: the model compiler (C++17, GiNaC, embedded Lua 5.4).
add_library(ttbgen_core STATIC
  functions.cpp lua_frontend.cpp lagrange.cpp dag.cpp cwriter.cpp ldl.cpp emit.cpp verify.cpp
  ${CMAKE_SOURCE_DIR}/runtime/ttb_spline.c)
target_include_directories(ttbgen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ttbgen_core PUBLIC PkgConfig::GINAC PkgConfig::LUA ${CMAKE_DL_LIBS})

add_executable(ttbgen main.cpp)
target_link_libraries(ttbgen PRIVATE ttbgen_core)
target_compile_definitions(ttbgen PRIVATE
  TTB_MODELS_DIR="${CMAKE_SOURCE_DIR}/models"
  TTB_RUNTIME_DIR="${CMAKE_SOURCE_DIR}/runtime")

# cmake --build build --target regenerate: re-emit generated/ from models/.
set(regenerate_commands)
foreach(name IN LISTS TTB_SHIPPED_MODELS)
  list(APPEND regenerate_commands COMMAND ttbgen ${CMAKE_SOURCE_DIR}/models/${name}.lua
       --out ${CMAKE_SOURCE_DIR}/generated)
endforeach()
add_custom_target(regenerate ${regenerate_commands}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DEPENDS ttbgen VERBATIM)
