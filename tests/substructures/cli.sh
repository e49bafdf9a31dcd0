#!/bin/sh
# cli.sh TTB DIR: ttb run --quasi-static and ttb sweep on a model with a
# substructure (fe_force.lua, a force P over a simply supported beam of
# finite elements). The quasi-static midspan peak is P L^3 / (48 EI) =
# 2.8125e-3 m (the force at midspan at t = 0.5 s, Hermite elements exact for
# a load at a node); the sweep's point at v = 30 m/s has the peak of the
# dynamic run at the same speed; --quasi-static with --from-rest is refused.
set -eu
ttb=$1 dir=$2 here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
"$ttb" run "$here/fe_force.lua" --quasi-static --out-dt 0.01 --no-plot --out "$dir/static" > /dev/null
peak=$(awk -F, '$1 == "mid" { print $7 }' "$dir/static/fe_force_summary.csv")
awk -v p="$peak" 'BEGIN { e = p / 2.8125e-3 - 1; if (e < 0) e = -e; if (e > 1e-9) { print "quasi-static peak " p ", P L^3/(48 EI) = 2.8125e-3"; exit 1 } }'
"$ttb" run "$here/fe_force.lua" --set v=30 --rtol 1e-9 --atol 1e-13 --no-plot --out "$dir/run" > /dev/null
"$ttb" sweep "$here/fe_force.lua" --vary v=10:30:20 --rtol 1e-9 --atol 1e-13 --out "$dir/sweep" > /dev/null
run=$(awk -F, '$1 == "mid" { print $7 }' "$dir/run/fe_force_summary.csv")
grep -v '^#' "$dir/sweep/fe_force_sweep.csv" > "$dir/sweep.csv" # the table without its comments
col=$(head -1 "$dir/sweep.csv" | tr ',' '\n' | grep -n '^mid:max_abs' | cut -d: -f1)
vcol=$(head -1 "$dir/sweep.csv" | tr ',' '\n' | grep -n '^v ' | head -1 | cut -d: -f1)
swept=$(awk -F, -v c="$col" -v vc="$vcol" 'NR > 1 && $vc + 0 == 30 { print $c }' "$dir/sweep.csv")
awk -v a="$run" -v b="$swept" 'BEGIN { e = a / b - 1; if (e < 0) e = -e; if (!(e < 1e-6)) { print "run " a ", sweep " b; exit 1 } }'
if "$ttb" run "$here/fe_force.lua" --quasi-static --from-rest --out "$dir/bad" 2> "$dir/err" > /dev/null; then
  echo "--quasi-static --from-rest was accepted"
  exit 1
fi
grep -q "cannot start from rest" "$dir/err"
echo "quasi-static peak $peak m; run and sweep at v = 30 m/s: $run, $swept m"
