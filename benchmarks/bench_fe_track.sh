#!/bin/sh
# bench_fe_track.sh: the coach over a finite-element track with a bridge
# (models/fe_coach.lua; docs/substructures.md), the field's standard case:
# 51.6 m of track, a 50.1 m simply supported bridge, 63.9 m of track, rail
# in 0.3 m elements on sleepers every 0.6 m, an FRA class 6 profile, 120 km/h.
# Prints, each measured here:
#   generation and compilation: wall time, the generator's and the C
#     compiler's peak memory, the code's size (from ttbgen's own report);
#   the cached crossing: wall time and peak memory of `ttb run`;
#   convergence: the deck's midspan acceleration and deflection peaks (every
#     step written) as the rail elements (0.6 to 0.075 m) and the step (1 to
#     0.25 ms) are refined;
#   growth: the same figures for a track of 100 m to 2 km and elements of
#     0.6 to 0.15 m, the runs over the crossing's first second (a longer
#     track's whole crossing is longer too: its cost per second of motion
#     is what grows with the track).
# Usage: benchmarks/bench_fe_track.sh [BUILD_DIR] (default build).
set -eu
build=${1:-build}
ttb=$build/bin/ttb
gen=$build/bin/ttbgen
src=$(cd "$(dirname "$0")/.." && pwd)
model=$src/models/fe_coach.lua
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM
export XDG_CACHE_HOME=$work/cache TTB_LIB=$src/models

# A seeded FRA class 6 profile over 2.2 km (the longest track below).
"$ttb" irregularity --spectrum fra6 --length 2200 --names zeta --seed 6 \
  --out "$work/fra6.csv" --no-plot > /dev/null

# generate ARGS...: wall time, code bytes, generator and compiler MiB.
generate() {
  out=$work/gen.$$
  mkdir -p "$out"
  start=$(date +%s.%N)
  "$gen" "$model" --out "$out" "$@" > "$work/gen.log" 2>&1
  end=$(date +%s.%N)
  bytes=$(sed -n 's/.*code: \([0-9]*\) bytes.*/\1/p' "$work/gen.log")
  mem=$(sed -n 's/.*generator \([0-9]*\) MiB, C compiler \([0-9]*\) MiB.*/\1 \2/p' "$work/gen.log")
  rm -rf "$out"
  echo "$(echo "$end - $start" | bc) $bytes $mem"
}

# run ARGS...: wall time [s] and peak memory [MiB] of a cached crossing, and
# the summary's max |.| of deck_mid_acc and deck_mid.
run() {
  "$ttb" run "$model" --input zeta="$work/fra6.csv" --method newmark --no-plot \
    --out "$work/out" "$@" > /dev/null 2>&1 # fills the cache
  /usr/bin/time -f "%e %M" -o "$work/time" "$ttb" run "$model" --input zeta="$work/fra6.csv" \
    --method newmark --no-plot --out "$work/out" "$@" > "$work/run.log" 2>&1
  acc=$(awk -F, '$1 == "deck_mid_acc" { print $7 }' "$work/out/fe_coach_summary.csv")
  disp=$(awk -F, '$1 == "deck_mid" { print $7 }' "$work/out/fe_coach_summary.csv")
  set -- $(cat "$work/time")
  echo "$1 $(($2 / 1024)) $acc $disp"
}

echo "== the standard case (165.6 m, 0.3 m rail elements, newmark, dt 1 ms, every step written)"
set -- $(generate)
echo "generation + compilation: $1 s wall, code $2 bytes, generator $3 MiB, C compiler $4 MiB"
set -- $(run --dt 1e-3 --out-dt 1e-3)
echo "cached crossing: $1 s wall, $2 MiB peak; deck midspan |a| max $3 m/s^2, |w| max $4 m"

echo
echo "== the first second of the crossing, the track as it is and 10 times longer"
echo "   (1656 m: 516 m before the bridge, 1089.9 m after): the cost of a second of motion"
set -- $(run --dt 1e-3 --t-end 1)
echo "165.6 m: $1 s wall, $2 MiB peak"
set -- $(generate --arg APPROACH=516 --arg AFTER=1089.9)
echo "1656 m: generation + compilation $1 s wall, code $2 bytes, generator $3 MiB, C compiler $4 MiB"
set -- $(run --dt 1e-3 --t-end 1 --arg APPROACH=516 --arg AFTER=1089.9)
echo "1656 m: $1 s wall, $2 MiB peak"

echo
echo "== convergence of the deck's midspan response (165.6 m)"
printf "%-10s %-8s %16s %14s\n" "rail elem" "dt [ms]" "|a|max [m/s^2]" "|w|max [m]"
for rail in 1 2 4 8; do
  for ms in 1 0.5 0.25; do
    dt=$(echo "$ms / 1000" | bc -l)
    set -- $(run --dt "$dt" --out-dt "$dt" --arg RAIL=$rail)
    printf "%-10s %-8s %16s %14s\n" "$(echo "scale=3; 0.6 / $rail" | bc) m" "$ms" "$3" "$4"
  done
done

echo
echo "== growth (newmark, dt 1 ms, the first second of the crossing)"
printf "%-8s %-10s %10s %10s %10s %10s %10s\n" "track" "rail elem" "gen [s]" "code [B]" \
  "gen MiB" "run [s]" "run MiB"
for length in 100 500 2000; do
  approach=$(echo "($length - 50.1) / 2" | bc -l | xargs printf "%.1f")
  for rail in 1 2 4; do
    g=$(generate --arg APPROACH="$approach" --arg AFTER="$approach" --arg RAIL=$rail)
    r=$(run --dt 1e-3 --t-end 1 --arg APPROACH="$approach" --arg AFTER="$approach" --arg RAIL=$rail)
    set -- $g
    gt=$1 bytes=$2 gm=$(($3 + $4))
    set -- $r
    printf "%-8s %-10s %10s %10s %10s %10s %10s\n" "$length m" "$(echo "scale=3; 0.6 / $rail" | bc) m" \
      "$gt" "$bytes" "$gm" "$1" "$2"
  done
done
