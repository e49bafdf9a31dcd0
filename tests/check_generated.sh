#!/bin/sh
# check_generated.sh TTBGEN SOURCE_DIR MODEL...: generated/ must be exactly what
# the generator emits now from models/ (it is committed, never edited by hand).
ttbgen=$1
src=$2
shift 2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
stale=0
for model in "$@"; do
  "$ttbgen" "$src/models/$model.lua" --out "$tmp" >/dev/null || exit 1
  for ext in c h; do
    if ! cmp -s "$tmp/$model.$ext" "$src/generated/$model.$ext"; then
      echo "generated/$model.$ext is stale (or missing)"
      stale=1
    fi
  done
done
if [ "$stale" -ne 0 ]; then
  echo "regenerate with: cmake --build build --target regenerate"
  exit 1
fi
echo "generated/ is fresh for: $*"
