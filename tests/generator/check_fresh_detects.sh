#!/bin/sh
# check_fresh_detects.sh TTBGEN SOURCE_DIR: the freshness check itself fails
# on a hand-edited generated file and on a model changed since generation.
ttbgen=$1
src=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/gen" "$tmp/models"
cp "$src/generated/two_mass_chain.c" "$src/generated/two_mass_chain.h" "$tmp/gen/"
"$ttbgen" "$src/models/two_mass_chain.lua" --check "$tmp/gen" || { echo "a faithful copy was refused"; exit 1; }
sed 's/9.81/9.80/' "$src/generated/two_mass_chain.c" > "$tmp/gen/two_mass_chain.c"
cmp -s "$src/generated/two_mass_chain.c" "$tmp/gen/two_mass_chain.c" && { echo "the edit changed nothing"; exit 1; }
if "$ttbgen" "$src/models/two_mass_chain.lua" --check "$tmp/gen" 2>"$tmp/err"; then
  echo "a hand edit went unnoticed"; exit 1
fi
grep -q "edited by hand" "$tmp/err" || { cat "$tmp/err"; exit 1; }
sed 's/k1 = { 400,/k1 = { 410,/' "$src/models/two_mass_chain.lua" > "$tmp/models/two_mass_chain.lua"
cmp -s "$src/models/two_mass_chain.lua" "$tmp/models/two_mass_chain.lua" && { echo "the model edit changed nothing"; exit 1; }
if "$ttbgen" "$tmp/models/two_mass_chain.lua" --check "$src/generated" 2>"$tmp/err"; then
  echo "a changed model went unnoticed"; exit 1
fi
grep -q "stale" "$tmp/err" || { cat "$tmp/err"; exit 1; }
echo "hand edits and stale sources are detected"
