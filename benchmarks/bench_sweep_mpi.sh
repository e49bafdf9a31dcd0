#!/bin/sh
# bench_sweep_mpi.sh [TTB [OUT]]: the paper's Figs. 9-11 sweep (1480 crossings
# of ttbi, as studies/paper/ttbi_speed.c runs it) with `ttb sweep` on 2 threads and
# with `mpirun -n 2` (one thread a rank, rank 0 also answering the other):
# wall time of each, the process's and the sweep's own (as ttb prints it), and
# whether the two CSVs are identical. Prints figures, asserts nothing.
ttb=${1:-build/bin/ttb} out=${2:-out/bench_sweep_mpi}
sweep="sweep ttbi --vary v=0.05:3:0.01*vcr_R2 --vary H_m=0,5,10,20,30
  --collect car_disp:max_abs --collect car_acc:max_abs --collect car_pitch:max_abs
  --collect car_roll:max_abs --collect daf_signed_right:max_abs
  --rtol 1e-4 --atol 1e-7 --samples 2000 --no-plot"
now() { date +%s.%N; }
mkdir -p "$out" || exit 1
for mode in threads mpi; do
  t0=$(now)
  if [ $mode = threads ]; then
    # shellcheck disable=SC2086
    "$ttb" $sweep --threads 2 --out "$out/$mode" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
  else
    # shellcheck disable=SC2086
    mpirun -n 2 --oversubscribe --allow-run-as-root "$ttb" $sweep --out "$out/$mode" \
      > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
  fi
  t1=$(now)
  printf '%-8s process %.2f s wall; %s\n' $mode "$(awk "BEGIN { print $t1 - $t0 }")" \
    "$(grep -o '[0-9]* points .*rank.*' "$out.log")"
done
if cmp -s "$out/threads/ttbi_sweep.csv" "$out/mpi/ttbi_sweep.csv"; then
  echo "the two CSVs are identical"
else
  echo "the two CSVs differ"
fi
