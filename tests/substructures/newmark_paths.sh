#!/bin/sh
# newmark_paths.sh TTB DIR MODELS: the two ways newmark and hht solve their
# Newton systems give the same steps. models/fe_coach.lua (1 836
# coordinates, the coach with unilateral Hertz contact on the finite-element
# track) over a random rail for 0.6 s, with --rtol 1e-10 --atol 1e-13, once
# by --linear-solver auto (one kept factorisation, the Jacobian's low-rank
# change solved by Woodbury's identity, ttb_lowrank.h) and once by sparse
# (KLU refactorised whenever the modified Newton iteration slows). Both
# solve the same step equations to the same tolerance, so every output at
# every time agrees to 1e-7 of the output's largest value (600 steps, each
# solved to about rtol). That the two are different solvers shows in their
# counts: auto factorises at most twice (the start, the shorter last step),
# sparse hundreds of times.
set -eu
ttb=$1 dir=$2 models=$3
rm -rf "$dir"
mkdir -p "$dir"
"$ttb" irregularity --spectrum fra6 --length 200 --names zeta --seed 6 --out "$dir/rail.csv" \
  --no-plot > /dev/null
for method in newmark hht; do
  for solver in auto sparse; do
    "$ttb" run "$models/fe_coach.lua" --input zeta="$dir/rail.csv" --method $method --dt 1e-3 \
      --t-end 0.6 --rtol 1e-10 --atol 1e-13 --linear-solver $solver --no-plot \
      --out "$dir/$method-$solver" > "$dir/$method-$solver.log"
  done
  fa=$(sed -n 's/.* \([0-9]*\) factorisations.*/\1/p' "$dir/$method-auto.log")
  fs=$(sed -n 's/.* \([0-9]*\) factorisations.*/\1/p' "$dir/$method-sparse.log")
  if [ "$fa" -gt 2 ] || [ "$fs" -lt 100 ]; then
    echo "$method: $fa factorisations by auto, $fs by sparse"
    exit 1
  fi
  paste -d, "$dir/$method-auto/fe_coach.csv" "$dir/$method-sparse/fe_coach.csv" | awk -F, -v m=$method '
    NR == 1 { n = NF / 2; for (j = 1; j <= n; j++) name[j] = $j; next }
    { for (j = 2; j <= n; j++) {
        a = $j + 0; d = a - $(j + n); if (d < 0) d = -d; if (a < 0) a = -a
        if (a > big[j]) big[j] = a; if (d > diff[j]) diff[j] = d } }
    END { worst = 0
      for (j = 2; j <= n; j++) if (big[j] > 0 && diff[j] / big[j] > worst) { worst = diff[j] / big[j]; w = name[j] }
      printf "%s: auto and sparse agree to %.3g of the largest value (%s)\n", m, worst, w
      if (!(worst <= 1e-7)) exit 1 }'
done
