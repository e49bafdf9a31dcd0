#!/bin/sh
# bridge_modes_run.sh TTB DIR: ttb bridge-modes writes the finite-element
# modes of modal_crossing's beam (one span, its EI and mu, undamped) and
# ttb run --modes reads them: the modal bridge's peak and RMS of midspan
# deflection and body acceleration match the built-in beam's (sine modes,
# exact) to 1e-5 (the finite elements' frequency error at 50 elements,
# (beta l)^4 / 1440 = 3e-8 for mode 1, 7e-6 for mode 4). Twice: over the
# model's duration (1.2 s, the load on the deck), and to 2.4 s, the load
# running on as far beyond the deck, where the mode shapes are zero beyond
# their samples as the built-in beam's are beyond its span (docs/bridges.md).
ttb=$1 dir=$2
set -e
rm -rf "$dir"
"$ttb" bridge-modes --spans 30 --EI 4.8125e9 --mu 1000 --modes 4 --lines C --zeta 0 \
  --out "$dir/modes"
for t_end in duration 2.4; do
  end=""
  [ $t_end = duration ] || end="--t-end $t_end"
  "$ttb" run modal_crossing --set c_b=0 --modes bridge="$dir/modes/modes.csv,$dir/modes/shapes.csv" \
    $end --rtol 1e-10 --atol 1e-14 --no-plot --out "$dir/run$t_end" > "$dir/run$t_end.log"
  echo "to $t_end:"
  awk -F, '
    NR > 1 { peak[$1] = $7; rms[$1] = $9 }
    function near(a, b) { d = (a - b) / b; return d < 1e-5 && d > -1e-5 }
    END {
      bad = 0
      split("midspan body_acc", what, " ")
      for (i in what) {
        b = what[i] "_beam"; m = what[i] "_modal"
        printf "%s: peak %s (beam %s), rms %s (beam %s)\n", what[i], peak[m], peak[b], rms[m], rms[b]
        if (!near(peak[m], peak[b]) || !near(rms[m], rms[b])) bad = 1
      }
      exit bad
    }' "$dir/run$t_end/modal_crossing_summary.csv"
done
