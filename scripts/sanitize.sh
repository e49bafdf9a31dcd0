#!/bin/sh
# sanitize.sh: the whole test suite again, built with AddressSanitizer,
# UndefinedBehaviorSanitizer (float-cast-overflow included) and LeakSanitizer,
# into build-sanitize/. Any report fails the test it comes from.
set -eu
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DTTB_SANITIZE=ON >/dev/null
cmake --build build-sanitize -j "$jobs"
supp=$(pwd)/tests/sanitize/lsan.supp
# The instrumented ttbgen runs several times slower than the normal one (every
# GiNaC allocation goes through AddressSanitizer) and holds shadow memory: the
# approach track's 24-mode copy took over 600 s of CPU, beyond the default
# 120 s. The limits stay a guard against runaway generation; the hostile cases
# that test them set their own.
export TTB_GEN_MAX_SECONDS="${TTB_GEN_MAX_SECONDS:-3600}"
export TTB_GEN_MAX_MEMORY="${TTB_GEN_MAX_MEMORY:-16384}"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:fast_unwind_on_malloc=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
LSAN_OPTIONS=suppressions=$supp:print_suppressions=0 \
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
