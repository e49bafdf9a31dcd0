#!/bin/sh
# cache_tamper.sh TTB MODEL.lua TMP: the model cache trusts nothing it did not
# write itself. Each check tampers with a fresh or a generated cache and says
# what ttb must do: make the entry again, or refuse it naming why; never load
# a changed shared object, never crash or hang.
ttb=$1 model=$2 tmp=$3
fails=0 checks=0
rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
cp "$model" "$tmp/m.lua" || exit 1
export XDG_CACHE_HOME="$tmp/cache"
root=$tmp/cache/ttb
run() { timeout -s KILL 120 "$ttb" run "$tmp/${1:-m}.lua" --no-plot --out "$tmp/out" >"$tmp/log" 2>&1; }
entry() { ls -d "$root"/*/ 2>/dev/null | grep -v '\.tmp\.' | head -1; }
expect() { # expect NAME STATUS PATTERN: the last run ended with STATUS, its log matches PATTERN
  got=$1; checks=$((checks + 1))
  if [ "$got" != "$2" ] || ! grep -Eq -- "$3" "$tmp/log"; then
    echo "cache_tamper.sh: $4: exit $got (expected $2), log:"; cat "$tmp/log"; fails=$((fails + 1))
  fi
}
fresh() { chmod -R u+w "$tmp/cache" 2>/dev/null; rm -rf "$tmp/cache"; run; }

fresh; expect $? 0 "generated .*m.so" "first generation"
run; expect $? 0 "wrote" "cache hit"
grep -q generated "$tmp/log" && { echo "cache_tamper.sh: a valid entry was made again"; fails=$((fails + 1)); }
so=$(entry)m.so
head -c 100 "$so" > "$so.cut" && mv "$so.cut" "$so"; chmod 755 "$so"
run; expect $? 0 "generated .*m.so" "a truncated shared object is made again"
printf 'X' | dd of="$(entry)m.so" bs=1 seek=4000 conv=notrunc 2>/dev/null
run; expect $? 0 "generated .*m.so" "a patched shared object is made again"
rm -f "$(entry)m.so"
run; expect $? 0 "generated .*m.so" "a deleted shared object is made again"
rm -f "$(entry)m.so.sum"
run; expect $? 0 "generated .*m.so" "a shared object without its checksum is made again"
e=$(entry); mv "$e/m.so" "$tmp/elsewhere.so"; ln -s "$tmp/elsewhere.so" "$e/m.so"
run; expect $? 0 "generated .*m.so" "a linked shared object is made again"
chmod g+w "$(entry)"
run; expect $? 1 "writable by group or others: ttb does not load code from it" "a group-writable entry is refused"
chmod g-w "$(entry)"
chmod 0777 "$root"
run; expect $? 1 "cache .*ttb is writable by group or others" "a world-writable cache root is refused"
chmod 0700 "$root"
if [ "$(id -u)" -eq 0 ]; then
  chown nobody "$(entry)"
  run; expect $? 1 "belongs to another user" "an entry of another user is refused"
  chown root "$(entry)"
  e=$(entry); cp -a "$e/m.so" "$e/m.so.keep"; chown nobody "$e/m.so"
  run; expect $? 0 "generated .*m.so" "a shared object of another user is never loaded"
else
  echo "cache_tamper.sh: not root: the checks of another user's files are left out"
fi
fresh
mv "$root" "$tmp/realroot" && ln -s "$tmp/realroot" "$root"
run; expect $? 1 "is a symbolic link: ttb does not load code from it" "a linked cache root is refused"
rm "$root"; mv "$tmp/realroot" "$root"
cp "$tmp/m.lua" "$tmp/twin.lua"
run twin; expect $? 0 "generated .*twin.so" "the same content under another name"
run; expect $? 0 "wrote" "the first name still works"
mkdir -p "$root/0123456789abcdef.tmp.999999.AbCdEf"
run twin; run; expect $? 0 "wrote" "a run next to a dead run's temporary"
touch "$tmp/m.lua"; printf -- '-- changed\n' >> "$tmp/m.lua"
run; [ -d "$root/0123456789abcdef.tmp.999999.AbCdEf" ] && { echo "cache_tamper.sh: a dead run's temporary stayed"; fails=$((fails + 1)); }
checks=$((checks + 1))
printf -- '-- changed again\n' >> "$tmp/m.lua"
"$ttb" run "$tmp/m.lua" --no-plot --out "$tmp/out" >/dev/null 2>&1 &
pid=$!
sleep 0.3; kill -9 "$pid" 2>/dev/null; wait "$pid"; sleep 1
pgrep -f "ttbgen $tmp/m.lua" >/dev/null && { echo "cache_tamper.sh: ttbgen outlived the ttb that started it"; fails=$((fails + 1)); }
checks=$((checks + 1))
run; expect $? 0 "wrote" "a run after one killed during generation"
left=$(ls -d "$root"/*.tmp.* 2>/dev/null | head -1)
[ -z "$left" ] || { echo "cache_tamper.sh: temporaries left: $left"; fails=$((fails + 1)); }
odd="$tmp/o'brien \$(touch $tmp/PWNED) \`touch $tmp/PWNED\`"
mkdir -p "$odd" && cp "$tmp/m.lua" "$odd/m.lua"
XDG_CACHE_HOME="$odd/cache" timeout -s KILL 120 "$ttb" run "$odd/m.lua" --no-plot --out "$odd/out" >"$tmp/log" 2>&1
expect $? 0 "wrote" "a cache and a model file under a folder named with quotes and commands"
[ -e "$tmp/PWNED" ] && { echo "cache_tamper.sh: a command in a path ran"; fails=$((fails + 1)); }
checks=$((checks + 1))
echo "cache_tamper.sh: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
