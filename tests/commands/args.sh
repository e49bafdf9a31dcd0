#!/bin/sh
# args.sh TTB TMP: structural arguments, arg() in a model file, through the
# ttb command line (README "Writing a model"), in a fresh cache under TMP.
#  - args_chain.lua at N = 3 and N = 7: as many coordinates, ttb info lists
#    the argument with its value, its default N = 2 without --arg, and the
#    lowest natural frequencies match the chain's closed form; the cache keeps
#    one entry per value (three), found again (no generation) on a second open;
#  - the shipped ttbi_train with --arg CARS=2 --arg MODES=4, generated from
#    its file in the block library: 24 CARS + 8 MODES coordinates (the model
#    file's formula), and a run of it writes its results.
ttb=$1 tmp=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
cd "$tmp" || exit 1
XDG_CACHE_HOME=$tmp/cache
export XDG_CACHE_HOME
fail() { echo "args.sh: $*"; exit 1; }
entries() { find "$tmp/cache/ttb" -mindepth 1 -maxdepth 1 -type d ! -name '*.tmp.*' | wc -l; }

for n in 3 7; do
  out=$(timeout 300 "$ttb" info "$here/args_chain.lua" --arg N=$n 2>&1) || fail "info N=$n: $out"
  echo "$out" | grep -q "sizes  nq $n," || fail "N=$n: not $n coordinates: $out"
  echo "$out" | grep -Eq "^  N +=  ?$n +masses in the chain" || fail "N=$n: argument not listed: $out"
  modes=$(timeout 300 "$ttb" modes "$here/args_chain.lua" --arg N=$n --count 3 2>&1) || fail "modes N=$n: $modes"
  echo "$modes" | awk -v N=$n '
    $1 ~ /^[0-9]+$/ && NF >= 3 {
      j = $1; want = 2 * sqrt(100) * sin((2 * j - 1) * 3.141592653589793 / (2 * (2 * N + 1)))
      # omega is printed in 6 significant digits: within half a unit of the 6th
      if ((($3 - want) / want) ^ 2 > 2.5e-11) { print "mode " j ": omega " $3 ", closed form " want; bad = 1 }
      seen++
    }
    END { exit bad || seen != 3 }' || fail "N=$n: frequencies against the closed form: $modes"
done
out=$(timeout 300 "$ttb" info "$here/args_chain.lua" 2>&1) || fail "info without --arg: $out"
echo "$out" | grep -q "sizes  nq 2," || fail "default N = 2: $out"
[ "$(entries)" -eq 3 ] || fail "$(entries) cache entries for N = 3, 7 and the default, not 3"
out=$(timeout 300 "$ttb" info "$here/args_chain.lua" --arg N=3.0 2>&1) || fail "info N=3.0: $out"
echo "$out" | grep -q "generated" && fail "N=3.0 is N=3, found again, yet generated: $out"
[ "$(entries)" -eq 3 ] || fail "N=3.0 made another entry"

out=$(timeout 600 "$ttb" info ttbi_train --arg CARS=2 --arg MODES=4 2>&1) || fail "ttbi_train info: $out"
echo "$out" | grep -q "sizes  nq 80," || fail "ttbi_train CARS=2 MODES=4: not 24*2 + 8*4 = 80 coordinates: $out"
echo "$out" | grep -q "^  source .*ttbi_train.lua" || fail "ttbi_train not generated from its file: $out"
echo "$out" | grep -Eq "^  CARS +=  ?2 " || fail "CARS not listed: $out"
out=$(timeout 600 "$ttb" run ttbi_train --arg CARS=2 --arg MODES=4 --method rk4 --dt 1e-3 \
      --t-end 0.01 --no-plot --out res 2>&1) || fail "ttbi_train run: $out"
echo "$out" | grep -q "generated" && fail "the run generated ttbi_train again: $out"
[ -s res/ttbi_train.csv ] || fail "no res/ttbi_train.csv"
head -1 res/ttbi_train.csv | grep -q "car2_disp" && ! head -1 res/ttbi_train.csv | grep -q "car3_" ||
  fail "res/ttbi_train.csv: not the outputs of two cars"
echo "args.sh: ok"
