#!/bin/sh
# test_sweep_mpi_ranks.sh TTB TMPDIR [MPIRUN]: MPI ranks started with other
# arguments (mpirun's MPMD form, -n 1 ttb ... : -n 1 ttb ...) are refused
# before any point is handed out, naming the rank: another --set (its rows
# would be mixed in) and a shorter axis (it would read beyond it). The same
# arguments on both ranks give the threaded run's file byte for byte.
# Without MPIRUN (a build without MPI) there is nothing to test: skipped.
ttb=$1 tmp=$2 mpirun=$3
[ -n "$mpirun" ] || { echo "no MPI: skipped"; exit 0; }
fails=0
fail() { echo "test_sweep_mpi_ranks.sh: $*" >&2; fails=$((fails + 1)); }
rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
grid="--collect midspan:max_abs --no-plot"
mpmd() { # OUT ARGS0 -- ARGS1: rank 0 with ARGS0, rank 1 with ARGS1
  out=$1; shift
  a0=""; while [ "$1" != "--" ]; do a0="$a0 $1"; shift; done; shift
  # shellcheck disable=SC2086
  timeout 300 "$mpirun" --oversubscribe --allow-run-as-root \
    -n 1 "$ttb" sweep three_mass $a0 $grid --threads 1 --out "$tmp/$out" : \
    -n 1 "$ttb" sweep three_mass "$@" $grid --threads 1 --out "$tmp/$out" >"$tmp/$out.log" 2>&1
}
want="MPI rank 1 was started with another sweep than rank 0's"

mpmd set --vary v=5,10 -- --vary v=5,10 --set c=500 && fail "another --set was run: $(cat "$tmp/set.log")"
grep -q "$want" "$tmp/set.log" || fail "another --set: no message: $(cat "$tmp/set.log")"
mpmd axis --vary v=5,10,15 -- --vary v=5,10 && fail "a shorter axis was run: $(cat "$tmp/axis.log")"
grep -q "$want" "$tmp/axis.log" || fail "a shorter axis: no message: $(cat "$tmp/axis.log")"

mpmd same --vary v=5,10,15 -- --vary v=5,10,15 || fail "the same arguments: $(cat "$tmp/same.log")"
grep -q "x 2 ranks" "$tmp/same.log" || fail "did not run on 2 ranks: $(cat "$tmp/same.log")"
# shellcheck disable=SC2086
"$ttb" sweep three_mass --vary v=5,10,15 $grid --threads 2 --out "$tmp/threads" >/dev/null 2>&1 ||
  fail "the threaded run failed"
cmp -s "$tmp/same/three_mass_sweep.csv" "$tmp/threads/three_mass_sweep.csv" ||
  fail "2 MPI ranks and the threaded run differ"
[ "$fails" -eq 0 ] && echo "test_sweep_mpi_ranks.sh: all passed"
exit "$fails"
