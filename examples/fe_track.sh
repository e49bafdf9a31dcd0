#!/bin/sh
# fe_track.sh: a coach over 200 m of finite-element track with a 50.1 m
# finite-element bridge in it (models/fe_coach.lua, docs/substructures.md).
#
# The track: a UIC60 rail in 0.3 m Hermite elements on pads every 0.6 m,
# sleepers, ballast masses on the subgrade, tied by shear springs (Zhai's
# ballasted track, per rail seat); over the bridge, the sleepers on the
# ballast bed on the deck (sleeper - ballast spring - ballast mass - deck
# spring - deck), the deck 50.1 m of Hermite elements pinned at both ends.
# The coach (its half on one rail): car body, two bogies, four wheels on
# Hertz's unilateral contact, at 120 km/h over a seeded FRA class 6 profile.
# Newmark's average acceleration at dt = 1 ms; then the same model
# quasi-statically (the static equilibrium every 10 ms), and the deck's
# dynamic amplification factor, the ratio of the two midspan peaks.
# Writes into OUT (default out/fe_track):
#   dynamic/fe_coach.png  the four wheel-rail contact forces P1 .. P4 [N], the
#                         rail's deflection under each wheel [m] and the deck's
#                         midspan deflection, against time
#   dynamic/fe_coach.csv  every output (and the summary beside it)
#   static/               the quasi-static run
#   fra6.csv              the profile;  daf.txt  the DAF
# Usage: examples/fe_track.sh [OUT] (build/bin/ttb, or TTB=...).
set -eu
out=${1:-out/fe_track}
here=$(cd "$(dirname "$0")" && pwd)
ttb=${TTB:-$here/../build/bin/ttb}
model=$here/../models/fe_coach.lua
mkdir -p "$out"
args="--arg APPROACH=75 --arg AFTER=74.9"   # 75 + 50.1 + 74.9 = 200 m
"$ttb" irregularity --spectrum fra6 --length 210 --names zeta --seed 6 --out "$out/fra6.csv"
run() {
  dir=$1
  shift
  "$ttb" run "$model" $args --input zeta="$out/fra6.csv" --out "$out/$dir" "$@"
}
run dynamic --method newmark --dt 1e-3 --out-dt 1e-3 \
  --plot P1,P2,P3,P4,rail_w1,rail_w2,rail_w3,rail_w4,deck_mid
run static --quasi-static --out-dt 1e-2 --plot deck_mid
dyn=$(awk -F, '$1 == "deck_mid" { print $7 }' "$out/dynamic/fe_coach_summary.csv")
sta=$(awk -F, '$1 == "deck_mid" { print $7 }' "$out/static/fe_coach_summary.csv")
echo "deck midspan: dynamic $dyn m, quasi-static $sta m, DAF $(echo "$dyn / $sta" | bc -l)" |
  tee "$out/daf.txt"
