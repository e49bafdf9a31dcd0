#!/bin/sh
# check_generated.sh TTBGEN SOURCE_DIR MODEL...: generated/ holds what the
# generator makes of models/ now (its banner names the current hash of the
# model, the building blocks and the generator) and nobody edited it by hand
# (its checksum line holds).
ttbgen=$1
src=$2
shift 2
stale=0
for model in "$@"; do
  "$ttbgen" "$src/models/$model.lua" --check "$src/generated" || stale=1
done
if [ "$stale" -ne 0 ]; then
  echo "regenerate with: cmake --build build --target regenerate"
  exit 1
fi
echo "generated/ is fresh for: $*"
