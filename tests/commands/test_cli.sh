#!/bin/sh
# test_cli.sh TTB FAKE_TTBGEN TMPDIR: the ttb command's exit codes (0 ok,
# 2 bad usage, 1 failure) and a run of a model file through the fake generator.
ttb=$1 gen=$2 tmp=$3
fails=0
expect() { # expect CODE ARGS...: run ttb ARGS, compare the exit code
  want=$1; shift
  "$ttb" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  got=$?
  if [ "$got" != "$want" ]; then
    echo "test_cli.sh: ttb $*: exit $got, expected $want; stderr:" >&2
    cat "$tmp/stderr" >&2
    fails=$((fails + 1))
  fi
}
rm -rf "$tmp" && mkdir -p "$tmp/lib" || exit 1
echo '-- model' > "$tmp/cli_osc.lua"
export XDG_CACHE_HOME="$tmp/cache" TTB_LIB="$tmp/lib" TTB_GEN="$gen"

expect 0 --help
grep -q 'ttb run MODEL' "$tmp/stdout" || { echo "test_cli.sh: --help lacks usage" >&2; fails=$((fails + 1)); }
expect 2
expect 2 frobnicate
expect 2 run
expect 2 run cli_osc --method euler
expect 2 run "$tmp/cli_osc.lua" --method rk4
expect 2 run "$tmp/cli_osc.lua" --dt abc
expect 2 run "$tmp/cli_osc.lua" --bogus 1
expect 2 info
expect 0 list
expect 1 run no_such_model
grep -q "unknown model 'no_such_model'" "$tmp/stderr" || { echo "test_cli.sh: no unknown-model message" >&2; fails=$((fails + 1)); }
expect 1 run "$tmp/cli_osc.lua" --set omegaa=2 --out "$tmp/out"
grep -q "did you mean 'omega'" "$tmp/stderr" || { echo "test_cli.sh: no suggestion" >&2; fails=$((fails + 1)); }
expect 0 info "$tmp/cli_osc.lua"
grep -q 'damping ratio' "$tmp/stdout" || { echo "test_cli.sh: info lacks parameters" >&2; fails=$((fails + 1)); }
expect 0 run "$tmp/cli_osc.lua" --set T=1 --method rk4 --dt 0.01 --out-dt 0.1 --out "$tmp/out"
for f in cli_osc.csv cli_osc_summary.csv cli_osc.png; do
  [ -s "$tmp/out/$f" ] || { echo "test_cli.sh: $f missing" >&2; fails=$((fails + 1)); }
done
rows=$(wc -l < "$tmp/out/cli_osc.csv")
[ "$rows" -eq 12 ] || { echo "test_cli.sh: $rows lines in the CSV, expected 12" >&2; fails=$((fails + 1)); }
expect 0 run "$tmp/cli_osc.lua" --set T=1 --method bdf --linear-solver sparse --max-order 3 --out-dt 0.1 --out "$tmp/out"
grep -q 'Jacobians' "$tmp/stdout" || { echo "test_cli.sh: bdf run reports no Jacobians" >&2; fails=$((fails + 1)); }
rows=$(wc -l < "$tmp/out/cli_osc.csv")
[ "$rows" -eq 12 ] || { echo "test_cli.sh: bdf: $rows lines in the CSV, expected 12" >&2; fails=$((fails + 1)); }
expect 2 run "$tmp/cli_osc.lua" --method bdf --linear-solver klu
grep -q "unknown linear solver 'klu'" "$tmp/stderr" || { echo "test_cli.sh: no linear-solver message" >&2; fails=$((fails + 1)); }
expect 2 run "$tmp/cli_osc.lua" --method newmark --dt 0.01 --linear-solver dense
grep -q "method newmark solves by KLU: --linear-solver auto" "$tmp/stderr" || { echo "test_cli.sh: newmark takes --linear-solver dense" >&2; fails=$((fails + 1)); }
expect 2 run "$tmp/cli_osc.lua" --method bdf --max-order 7
grep -q "order 1 to 5" "$tmp/stderr" || { echo "test_cli.sh: no max-order message" >&2; fails=$((fails + 1)); }
expect 2 run "$tmp/cli_osc.lua" --method euler
grep -q "rk4, dopri5, bdf, newmark or hht" "$tmp/stderr" || { echo "test_cli.sh: unknown method lists no methods" >&2; fails=$((fails + 1)); }
echo "test_cli.sh: $fails failed"
[ "$fails" -eq 0 ]
