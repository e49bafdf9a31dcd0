#!/bin/sh
# check_progress.sh TTBGEN TTB SOURCE_DIR: the progress lines of a long
# generation (generator/progress.h), made to appear on a quick one by
# TTB_PROGRESS_SECONDS=0, without timing anything:
#  - ttbgen writes them to stderr only, never to stdout, in the order of the
#    stages (loaded, derived, emitting, emitted, wrote, compiling, compiled,
#    verified), their counts and sizes those of its own report on stdout and
#    of the files it wrote (wc -c);
#  - with a threshold no generation reaches (1e9 s) it writes nothing to stderr;
#  - ttb, generating a model file into its cache, passes the same lines on to
#    its stderr after one naming the file, and none to stdout.
ttbgen=$1 ttb=$2 src=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
export TTB_LIB="$src/models"
fail() { echo "check_progress: $*"; exit 1; }

TTB_PROGRESS_SECONDS=0 "$ttbgen" "$src/models/three_mass.lua" --out "$tmp/gen" >"$tmp/out" 2>"$tmp/err" ||
  fail "ttbgen failed: $(cat "$tmp/err")"
cat "$tmp/err"
grep -q 'ttbgen: \[' "$tmp/out" && fail "a progress line on stdout"
grep -v 'ttbgen: \[[0-9.]* s\] ' "$tmp/err" | grep . && fail "stderr holds more than progress lines"
c=$(wc -c < "$tmp/gen/three_mass.c") h=$(wc -c < "$tmp/gen/three_mass.h")
awk -v c="$c" -v h="$h" -v report="$(cat "$tmp/out")" '
  function size(n) { return n >= 1e6 ? sprintf("%.1f MB", n / 1e6) : n >= 1000 ? int((n + 500) / 1000) " KB" : n " bytes" }
  BEGIN {
    split("loaded derived emitting emitted wrote compiling compiled verified", order, " ")
    match(report, /three_mass: [0-9]+ coordinates, [0-9]+ parameters/)
    split(substr(report, RSTART, RLENGTH), w, " "); nq = w[2]; np = w[4]
    match(report, /code: [0-9]+ bytes/); split(substr(report, RSTART, RLENGTH), w, " "); code = w[2]
    want["loaded"] = "loaded model three_mass: " nq " coordinates, " np " parameters in "
    want["derived"] = "derived " nq " equations in "
    want["emitted"] = "emitted " size(code) " of C in "
    want["wrote"] = "wrote three_mass.c (" c " bytes) and three_mass.h (" h " bytes)"
    want["compiling"] = "compiling " size(c) " of C"
    k = 1
  }
  { sub(/^ttbgen: \[[0-9.]* s\] /, "") }
  /^still in the / { next }
  {
    stage = $1; sub(/:$/, "", stage)
    if (stage != order[k] && stage != order[++k]) {
      print "out of order or unknown: " $0 " (expected " order[k] ")"; bad = 1
    }
    if (stage in want && index($0, want[stage]) != 1) { print "got  " $0 "\nwant " want[stage]; bad = 1 }
    seen[stage] = 1
  }
  END {
    for (i = 1; i <= 8; i++) if (!(order[i] in seen)) { print "missing: " order[i]; bad = 1 }
    exit bad
  }' "$tmp/err" || fail "the stage lines are wrong"

TTB_PROGRESS_SECONDS=1e9 "$ttbgen" "$src/models/three_mass.lua" --out "$tmp/gen2" >/dev/null 2>"$tmp/err2" ||
  fail "ttbgen failed"
[ -s "$tmp/err2" ] && fail "lines below the threshold: $(cat "$tmp/err2")"

XDG_CACHE_HOME="$tmp/cache" TTB_GEN="$ttbgen" TTB_PROGRESS_SECONDS=0 \
  "$ttb" info "$src/models/three_mass.lua" >"$tmp/info" 2>"$tmp/ttberr" || fail "ttb info failed"
grep -q 'ttbgen: \[' "$tmp/info" && fail "ttb wrote a progress line on stdout"
head -1 "$tmp/ttberr" | grep -qx "ttb: generating $src/models/three_mass.lua into the cache" ||
  fail "ttb's first line: $(head -1 "$tmp/ttberr")"
grep 'ttbgen: \[' "$tmp/ttberr" | sed 's/^ttbgen: \[[0-9.]* s\] //; s/ in [0-9.]* s$//' > "$tmp/passed"
grep -v '^still in' "$tmp/err" | sed 's/^ttbgen: \[[0-9.]* s\] //; s/ in [0-9.]* s$//' > "$tmp/direct"
grep -v '^still in' "$tmp/passed" | cmp -s - "$tmp/direct" || {
  diff "$tmp/direct" "$tmp/passed"; fail "ttb passed on other lines than ttbgen writes"
}
echo "check_progress: $(wc -l < "$tmp/passed") stage lines in order, sizes as written, passed on by ttb"
