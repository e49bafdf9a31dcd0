#!/bin/sh
# test_check_fe_cli.sh TTB DIR: `ttb check --deck fe`, the span as a beam of
# finite elements (models/hslm_fe_bridge.lua), against the modal check of the
# same bridge (sine modes, models/hslm_bridge.lua), and end to end.
#
# Convergence: a 20 m span (n0 = 3.79 Hz, 3 modes), one speed (290 km/h,
# HSLM-A4's resonance there), the ten trains, tolerances rtol 1e-5, atol
# 1e-10 (the figures change by 1e-4 of themselves at 1e-6, 1e-11). The peak
# dynamic deflection of the fe check at 4, 8 and 16 elements differs from the
# modal one by -10.2 %, -2.1 % and -0.49 %: each refinement must divide the
# difference by at least 3 (the lumped-mass elements' frequencies converge as
# l^2: 4 expected). The peak deck acceleration differs by -10.5 %, -1.6 % and
# -0.04 %: the first refinement must divide it by 3 and the finest lie within
# 0.5 %. (Its limit is not the modal check's to the last digit: the beam of
# elements has modes 5, 7, ... that the three sine modes leave out, damped
# by Rayleigh's law; at 32 elements it lies 0.25 % above; HSLM-A1 alone at
# 250 km/h: 0.11 and 0.23 % above at 48 and 96 elements.)
#
# End to end: the default element count (4 per half-wave of the top mode:
# 12) and tolerances on two speeds; the exit status of a failing bridge (3),
# the report and the sweep file naming the deck, the bridge file's deck and
# elements keys, and --deck modal overriding them.
set -eu
ttb=$1 dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cat > "$dir/span20.lua" <<'B'
bridge { name = "20 m span", span = 20, EI = 1.4e10, mass = 15000,
         structure = "prestressed_concrete", ballasted = true,
         line_speed = 250, lowest_speed = 290, speed_step = 20 }
B
# run NAME ARGS...: ttb check of span20.lua into $dir/NAME, its stdout kept; exit status 3
run() {
  name=$1
  shift
  status=0
  "$ttb" check "$dir/span20.lua" --out "$dir/$name" "$@" > "$dir/$name.out" || status=$?
  [ "$status" -eq 3 ] || { cat "$dir/$name.out"; echo "$name: exit status $status, not 3"; exit 1; }
}
acc() { sed -n 's/.*peak deck acceleration \([0-9.]*\) m.*/\1/p' "$dir/$1.out"; }
disp() { sed -n 's/.*dynamic deflection \([0-9.]*\) mm.*/\1/p' "$dir/$1.out"; }
tol="--rtol 1e-5 --atol 1e-10"
run modal $tol
for n in 4 8 16; do run fe$n --deck fe --elements $n $tol; done
awk -v m="$(acc modal)" -v a4="$(acc fe4)" -v a8="$(acc fe8)" -v a16="$(acc fe16)" \
    -v dm="$(disp modal)" -v d4="$(disp fe4)" -v d8="$(disp fe8)" -v d16="$(disp fe16)" 'BEGIN {
  e4 = (d4 - dm) / dm; e8 = (d8 - dm) / dm; e16 = (d16 - dm) / dm
  f4 = (a4 - m) / m; f8 = (a8 - m) / m; f16 = (a16 - m) / m
  printf "deflection: modal %s mm, fe 4/8/16 elements %s %s %s mm: %.3g %.3g %.3g\n", dm, d4, d8, d16, e4, e8, e16
  printf "acceleration: modal %s m/s^2, fe 4/8/16 elements %s %s %s: %.3g %.3g %.3g\n", m, a4, a8, a16, f4, f8, f16
  abs4 = e4 < 0 ? -e4 : e4; abs8 = e8 < 0 ? -e8 : e8; abs16 = e16 < 0 ? -e16 : e16
  g4 = f4 < 0 ? -f4 : f4; g8 = f8 < 0 ? -f8 : f8; g16 = f16 < 0 ? -f16 : f16
  if (!(abs8 * 3 <= abs4 && abs16 * 3 <= abs8)) { print "deflection: no l^2 convergence"; exit 1 }
  if (!(g8 * 3 <= g4 && g16 <= 0.005)) { print "acceleration: not converging to the modal check"; exit 1 }
}'
# end to end: the default elements and tolerances, two speeds
sed 's/lowest_speed = 290/lowest_speed = 270/' "$dir/span20.lua" > "$dir/span20_two.lua"
mv "$dir/span20_two.lua" "$dir/span20.lua"
run default --deck fe
grep -q "deck: 12 finite elements, Rayleigh damping" "$dir/default.out" ||
  { echo "the summary does not give the deck"; exit 1; }
grep -q "20 crossings (moving forces, finite-element deck)" "$dir/default.out" ||
  { echo "the summary does not count 20 crossings over the finite-element deck"; exit 1; }
grep -q "as a beam of 12 finite elements" "$dir/default/span20_check.md" ||
  { echo "the report does not name the deck"; exit 1; }
grep -q "| deck | a beam of 12 finite elements" "$dir/default/span20_check.md" ||
  { echo "the report's bridge table does not give the deck"; exit 1; }
head -1 "$dir/default/span20_check_sweep.csv" | grep -q "model hslm_fe_bridge" &&
  grep -q "^# arguments SPAN=20, ELEMENTS=12$" "$dir/default/span20_check_sweep.csv" ||
  { echo "the sweep file does not name the deck"; exit 1; }
# the bridge file's keys, and --deck modal winning over them
sed 's/line_speed = 250,/line_speed = 250, deck = "fe", elements = 8,/' "$dir/span20.lua" > "$dir/keys.lua"
mv "$dir/keys.lua" "$dir/span20.lua"
run keys
grep -q "deck: 8 finite elements" "$dir/keys.out" || { echo "the bridge file's deck keys are not used"; exit 1; }
status=0
"$ttb" check "$dir/span20.lua" --deck modal --elements 8 --out "$dir/bad" > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || { echo "--elements with --deck modal: exit status $status, not 2 (usage)"; exit 1; }
status=0
"$ttb" check "$dir/span20.lua" --deck modal --out "$dir/override" > "$dir/override.out" 2>&1 || status=$?
[ "$status" -eq 3 ] && grep -q "modal deck" "$dir/override.out" &&
  head -1 "$dir/override/span20_check_sweep.csv" | grep -q "model hslm_bridge," ||
  { cat "$dir/override.out"; echo "--deck modal does not win over the bridge file's deck"; exit 1; }
echo "ok"
