#!/bin/sh
# sanitize.sh: the whole test suite again, built with AddressSanitizer,
# UndefinedBehaviorSanitizer (float-cast-overflow included) and LeakSanitizer,
# into build-sanitize/. Any report fails the test it comes from.
#
# The generator's own tests (tests/hostile, the bad models, generated/, the
# symbolic and property tests) run the instrumented ttbgen. The models that
# every other test and example only uses (ten coupled HSLM trains, the
# approach track up to 24 modes, ...) are made by the uninstrumented ttbgen
# of build/ (TTB_MODEL_GENERATOR, exported as TTB_GEN), into the model cache
# ./test's run filled (TTB_TEST_CACHE), where they are found made: generating
# them under AddressSanitizer took over an hour of CI's 90 minutes and tests
# nothing the generator's own tests do not. Run ./test (or scripts/setup.sh)
# first; without build/bin/ttbgen every model is made by the instrumented one.
set -eu
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
gen=""
[ -x build/bin/ttbgen ] && gen=$(pwd)/build/bin/ttbgen
cache=""
[ -n "$gen" ] && cache=$(pwd)/build/test-cache
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DTTB_SANITIZE=ON \
  -DTTB_MODEL_GENERATOR="$gen" -DTTB_TEST_CACHE="${cache:-$(pwd)/build-sanitize/test-cache}" >/dev/null
cmake --build build-sanitize -j "$jobs"
[ -n "$gen" ] && export TTB_GEN="$gen"
supp=$(pwd)/tests/sanitize/lsan.supp
# The instrumented ttbgen runs several times slower than the normal one (every
# GiNaC allocation goes through AddressSanitizer) and holds shadow memory.
# The limits stay a guard against runaway generation; the hostile cases that
# test them set their own.
export TTB_GEN_MAX_SECONDS="${TTB_GEN_MAX_SECONDS:-3600}"
export TTB_GEN_MAX_MEMORY="${TTB_GEN_MAX_MEMORY:-16384}"
# Stacks are unwound by frame pointers (fast; full unwinding of every
# allocation made the instrumented ttbgen 4 times slower), except in the MPI
# ranks, which need full stacks for the suppressions (tests/sweep).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
LSAN_OPTIONS=suppressions=$supp:print_suppressions=0 \
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
