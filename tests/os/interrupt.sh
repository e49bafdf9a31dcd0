#!/bin/sh
# interrupt.sh TTB TMP: a run stopped by SIGTERM or SIGINT while it writes its
# results leaves the previous run's CSV, summary and plot as they were (the
# set is replaced together or not at all) and no temporary file behind.
ttb=$1 tmp=$2
fails=0
rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
"$ttb" run three_mass --out "$tmp/out" >/dev/null 2>&1 || { echo "interrupt.sh: the first run failed"; exit 1; }
(cd "$tmp/out" && md5sum three_mass.csv three_mass_summary.csv three_mass.png) > "$tmp/before"
for sig in TERM INT; do
  for delay in 0.3 0.8 1.5; do
    # A run at the default speed (5 m/s) lasts about 1.5 s on this machine: the
    # later signals come while it writes. On a faster machine it may be over
    # before the signal; then slower crossings (a longer run) are tried.
    for v in 5 2.5 1.25 0.6; do
      "$ttb" run three_mass --method rk4 --dt 1e-5 --out-dt 1e-5 --set v=$v --out "$tmp/out" \
        >/dev/null 2>&1 &
      pid=$!
      sleep "$delay"
      kill -"$sig" "$pid" 2>/dev/null
      wait "$pid"
      status=$?
      [ "$status" -eq 0 ] || break
      (cd "$tmp/out" && md5sum three_mass.csv three_mass_summary.csv three_mass.png) > "$tmp/before"
    done
    if [ "$status" -eq 0 ]; then
      echo "interrupt.sh: every run finished before SIG$sig at $delay s; measure with a slower run"
      fails=$((fails + 1))
      continue
    fi
    (cd "$tmp/out" && md5sum -c --quiet "$tmp/before") || { echo "interrupt.sh: SIG$sig at $delay s changed the previous results"; fails=$((fails + 1)); }
    left=$(ls -A "$tmp/out" | grep -v -x -e three_mass.csv -e three_mass_summary.csv -e three_mass.png)
    [ -z "$left" ] || { echo "interrupt.sh: SIG$sig at $delay s left: $left"; fails=$((fails + 1)); }
  done
done
echo "interrupt.sh: $fails failed"
[ "$fails" -eq 0 ]
