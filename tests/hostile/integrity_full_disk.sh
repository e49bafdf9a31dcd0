#!/bin/sh
# integrity_full_disk.sh TTB DIR: a plot cut short, as gnuplot leaves one on
# a full disk (the stand-in integrity_gnuplot.sh as TTB_GNUPLOT): ttb run
# exits non-zero naming the PNG, and the previous set of CSV, summary and PNG
# is kept byte for byte (the second run, at another damping, would have
# changed every one), with no temporary left.
ttb=$1 dir=$2
here=$(cd "$(dirname "$0")" && pwd)
fails=0
fail() { echo "integrity_full_disk.sh: $*" >&2; fails=$((fails + 1)); }
rm -rf "$dir" && mkdir -p "$dir" || exit 1
cd "$dir" || exit 1
run() { TTB_GNUPLOT="$here/integrity_gnuplot.sh" timeout 120 "$ttb" run three_mass --method rk4 \
  --dt 1e-3 --out out "$@" >log 2>&1; }
set_files="three_mass.csv three_mass_summary.csv three_mass.png"
run || fail "the first run failed: $(cat log)"
mkdir before && for f in $set_files; do cp "out/$f" before/ || fail "no $f"; done
INTEGRITY_PNG=short run --set c=500 && fail "a short PNG was taken: $(cat log)"
grep -q "the PNG lacks its end (IEND chunk)" log || fail "no message naming the PNG: $(cat log)"
for f in $set_files; do cmp -s "before/$f" "out/$f" || fail "$f was replaced"; done
left=$(find out -name '.ttb.*' | head -3)
[ -z "$left" ] || fail "temporaries left: $left"
[ "$fails" -eq 0 ] && echo "integrity_full_disk.sh: all passed"
exit "$fails"
