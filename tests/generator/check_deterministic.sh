#!/bin/sh
# check_deterministic.sh TTBGEN SOURCE_DIR MODEL...: ttbgen writes the same
# bytes every time. Each model is generated twice, by two processes (with
# address-space layout randomisation, as the system has it, GiNaC's own term
# order differs between them), and both results must equal generated/.
ttbgen=$1
src=$2
shift 2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
status=0
for model in "$@"; do
  for run in 1 2; do
    mkdir -p "$tmp/$run"
    "$ttbgen" "$src/models/$model.lua" --out "$tmp/$run" --lib "$src/models" >/dev/null || exit 1
  done
  for ext in c h; do
    for run in 1 2; do
      if ! cmp -s "$tmp/$run/$model.$ext" "$src/generated/$model.$ext"; then
        echo "$model.$ext of run $run differs from generated/$model.$ext"
        status=1
      fi
    done
  done
done
[ "$status" -eq 0 ] && echo "byte-identical in two runs and to generated/: $*"
exit "$status"
