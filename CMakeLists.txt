cmake_minimum_required(VERSION 3.18)
project(ttb VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-Wall -Wextra)

# scripts/sanitize.sh builds with -DTTB_SANITIZE=ON: AddressSanitizer,
# UndefinedBehaviorSanitizer (with float-cast-overflow) and LeakSanitizer,
# at -O1 (the sanitizers' usual level: ttbgen at -O0 under ASan takes minutes
# for a model it generates in seconds, e.g. the coupled HSLM trains).
option(TTB_SANITIZE "build with the sanitizers" OFF)
if(TTB_SANITIZE)
  set(TTB_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
      -fno-omit-frame-pointer -O1)
  add_compile_options(${TTB_SANITIZE_FLAGS})
  add_link_options(${TTB_SANITIZE_FLAGS})
endif()

# The generator that makes the models of every test and example that is not a
# test of the generator itself (ttb run, ttb check, ttb fit, the registry, the
# examples): this build's ttbgen, unless TTB_MODEL_GENERATOR names another.
# scripts/sanitize.sh names the uninstrumented ttbgen of build/: its
# instrumented twin runs the generator's own tests (tests/hostile, bad models,
# generated/), while ten coupled HSLM trains and the approach track at 24
# modes, generated under AddressSanitizer, took over an hour of CI.
set(TTB_MODEL_GENERATOR "" CACHE FILEPATH
  "ttbgen for the models of tests that do not test the generator (default: this build's)")

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
# SUNDIALS' parts libttb's bdf method links (runtime/lib).
set(TTB_SUNDIALS_COMPONENTS cvode nvecserial sunmatrixdense sunmatrixsparse sunlinsoldense
  sunlinsolklu)
# MPI (Open MPI from Debian: libopenmpi-dev) for sweeps over ranks; without it
# ttb builds and sweeps on one machine.
find_package(MPI COMPONENTS C)

# Models shipped with the project: models/<name>.lua, emitted into generated/.
set(TTB_SHIPPED_MODELS three_mass moving_force pendulum_cart two_mass_chain profile_follower ttbi ttbi_rigid
  ttbi_unilateral hertz_drop modal_crossing
  hslm_bridge ttbi_train)

# The build tree is laid out as an installed tree (runtime/os/ttb_paths.h):
# bin/ttb and bin/ttbgen beside share/ttb/models and include/ttb.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/ttb ${CMAKE_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/models ${CMAKE_BINARY_DIR}/share/ttb/models SYMBOLIC)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/include/ttb ${CMAKE_BINARY_DIR}/include/ttb SYMBOLIC)

# One model cache for every test and example that uses generated models
# without testing the cache itself (those keep caches of their own): each
# model is made once a suite. scripts/sanitize.sh points its run at build/'s,
# where the same ttbgen (TTB_MODEL_GENERATOR) has made them already.
set(TTB_TEST_CACHE "${CMAKE_BINARY_DIR}/test-cache" CACHE PATH
  "the model cache (XDG_CACHE_HOME) of the tests and examples that only use models")

if(TTB_MODEL_GENERATOR)
  set(TTB_TEST_GEN ${TTB_MODEL_GENERATOR})
else()
  set(TTB_TEST_GEN $<TARGET_FILE:ttbgen>)
endif()

enable_testing()
add_subdirectory(generator)
add_subdirectory(runtime)
add_subdirectory(tests)
add_subdirectory(benchmarks)
include(cmake/ttb_study_program.cmake)
add_subdirectory(studies)
add_subdirectory(examples)
include(cmake/install.cmake)
