#!/bin/sh
# cache_key.sh TTB MODEL.lua VARIANT.lua TMP: a cached model is used only when
# everything its code depends on is as it was, and the cache's folders and
# temporaries cannot be turned against it. MODEL takes its stiffness k from
# the user's block my.block; `ttb info` shows the k of the model it loaded,
# which must be the k of the block the model file resolves to now. VARIANT is
# a model whose C compiler runs long enough to kill ttb while it compiles.
ttb=$1 model=$2 variant=$3 tmp=$4
fails=0 checks=0
rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
export XDG_CACHE_HOME="$tmp/cache"
unset TTB_PATH
root=$tmp/cache/ttb
fail() { echo "cache_key.sh: $*"; cat "$tmp/log"; fails=$((fails + 1)); }
info() { timeout -s KILL 120 "$ttb" info "$1" >"$tmp/log" 2>&1; }
expect_param() { # expect_param MODEL NAME VALUE WHAT: ttb info MODEL succeeds, shows NAME = VALUE
  checks=$((checks + 1))
  info "$1" || { fail "$4: exit $?"; return; }
  got=$(awk -v n="$2" '$1 == n && $2 == "=" { print $3 }' "$tmp/log")
  [ "$got" = "$3" ] || fail "$4: $2 = $got, expected $3"
}
expect_k() { expect_param "$1" k "$2" "$3"; } # expect_k MODEL K WHAT
block() { mkdir -p "$1/my" && printf 'return { k = %s }\n' "$2" > "$1/my/block.lua"; }
entry_of() { sed -n 's|^ttb: generated \(.*\)/m.so$|\1|p' "$tmp/log"; }

# Two model folders, each with its own block of one name.
mkdir -p "$tmp/A" "$tmp/B" && cp "$model" "$tmp/A/m.lua" && cp "$model" "$tmp/B/m.lua"
block "$tmp/A" 4; block "$tmp/B" 9
expect_k "$tmp/A/m.lua" 4 "A's block"
a=$(entry_of)
expect_k "$tmp/B/m.lua" 9 "B's block of the same name, the model file the same"
b=$(entry_of)
expect_k "$tmp/A/m.lua" 4 "A's block again"
checks=$((checks + 1))
[ -n "$a" ] && [ -n "$b" ] && [ "$a" != "$b" ] || fail "A and B share an entry ($a, $b)"

# A block on TTB_PATH, then shadowed by one beside the model, then not.
mkdir -p "$tmp/C" && cp "$model" "$tmp/C/m.lua" && block "$tmp/P" 5
export TTB_PATH="$tmp/P"
expect_k "$tmp/C/m.lua" 5 "the block on TTB_PATH"
block "$tmp/C" 7
expect_k "$tmp/C/m.lua" 7 "a block beside the model shadows the one on TTB_PATH"
rm -r "$tmp/C/my"
expect_k "$tmp/C/m.lua" 5 "the block on TTB_PATH once the shadow is gone"
printf 'return { k = 6 }\n' > "$tmp/P/my/block.lua"
expect_k "$tmp/C/m.lua" 6 "the block on TTB_PATH changed"
unset TTB_PATH

# An entry's shared object and sum copied from another entry: D is A with
# another mass.
mkdir -p "$tmp/D" && sed 's/{ 1, "kg"/{ 2, "kg"/' "$model" > "$tmp/D/m.lua" && block "$tmp/D" 4
expect_param "$tmp/D/m.lua" m 2 "D's mass"
d=$(entry_of)
if [ -n "$a" ] && [ -n "$d" ]; then
  cp "$a/m.so" "$d/m.so" && cp "$a/m.so.sum" "$d/m.so.sum"
  expect_param "$tmp/D/m.lua" m 2 "D's entry holding A's shared object and sum"
  checks=$((checks + 1))
  grep -q "generated" "$tmp/log" || fail "D's entry with A's code was not made again"
  cp "$a/m.so" "$a/m.deps" "$d/" && cp "$a/m.so.sum" "$d/m.so.sum"
  expect_param "$tmp/D/m.lua" m 2 "D's entry holding A's shared object, sum and block list"
fi

# The folders above the cache: writable by others, or links in a loop.
mkdir -p "$tmp/open" && chmod 0777 "$tmp/open"
checks=$((checks + 1))
XDG_CACHE_HOME="$tmp/open/cache" timeout -s KILL 120 "$ttb" info "$tmp/A/m.lua" >"$tmp/log" 2>&1
[ $? -eq 1 ] && grep -q "open.* is writable by group or others" "$tmp/log" || fail "a cache under a folder others can write to"
[ -e "$tmp/open/cache/ttb" ] && fail "a cache was made under a folder others can write to"
mkdir -p "$tmp/sticky" && chmod 1777 "$tmp/sticky"
checks=$((checks + 1))
XDG_CACHE_HOME="$tmp/sticky/cache" timeout -s KILL 120 "$ttb" info "$tmp/A/m.lua" >"$tmp/log" 2>&1 ||
  fail "a cache under a sticky folder (as /tmp)"
ln -s "$tmp/loop2" "$tmp/loop1" && ln -s "$tmp/loop1" "$tmp/loop2"
checks=$((checks + 1))
XDG_CACHE_HOME="$tmp/loop1/cache" timeout -s KILL 120 "$ttb" info "$tmp/A/m.lua" >"$tmp/log" 2>&1
[ $? -eq 1 ] && grep -q "loop1/cache.*symbolic links" "$tmp/log" || fail "a cache under links in a loop"

# Temporaries: one a live run holds (locked, as a run in another container
# whose pid this one cannot see), one nobody holds (a run that was killed).
held="$root/0123456789abcdef.tmp.999998.HeLdXx" dead="$root/0123456789abcdef.tmp.999999.DeAdXx"
mkdir -p "$held" "$dead" && chmod 0700 "$held" "$dead" && block "$tmp/A" 3
(exec 9<"$held" && flock -x 9 && exec sleep 60) & locker=$! # the lock dies with this one process
n=0 # until the locker holds it
while flock -n "$held" true 2>/dev/null && [ $n -lt 200 ]; do sleep 0.05; n=$((n + 1)); done
expect_k "$tmp/A/m.lua" 3 "A's block changed, next to temporaries"
checks=$((checks + 1))
[ -d "$held" ] || fail "a temporary a live run holds was removed"
checks=$((checks + 1))
[ -d "$dead" ] && fail "a temporary nobody holds was kept"
kill "$locker"; wait "$locker" 2>/dev/null
info "$tmp/A/m.lua"
checks=$((checks + 1))
[ -d "$held" ] && fail "a temporary whose run ended was kept"

# ttb killed by SIGKILL while its C compiler runs: the generator, the compiler
# and its passes die with it, no temporary is left outside the cache, and the
# next run removes what is left inside it.
mkdir -p "$tmp/V" "$tmp/sys" && cp "$variant" "$tmp/V/v.lua"
TMPDIR="$tmp/sys" "$ttb" info "$tmp/V/v.lua" >/dev/null 2>&1 &
pid=$!
n=0
until pgrep -f "cc1 .*$tmp/cache" >/dev/null || [ $n -ge 1200 ]; do sleep 0.05; n=$((n + 1)); done
checks=$((checks + 1))
pgrep -f "cc1 .*$tmp/cache" >/dev/null || fail "the compiler of $tmp/V/v.lua was never seen running"
kill -9 "$pid"; wait "$pid" 2>/dev/null
n=0
while pgrep -f "$tmp/(cache|V)" >/dev/null && [ $n -lt 200 ]; do sleep 0.05; n=$((n + 1)); done
checks=$((checks + 1))
left=$(pgrep -af "$tmp/(cache|V)")
[ -z "$left" ] || { echo "$left" > "$tmp/log"; fail "processes outlived the ttb that started them"; }
checks=$((checks + 1))
[ -z "$(ls -A "$tmp/sys")" ] || { ls -la "$tmp/sys" > "$tmp/log"; fail "temporaries left outside the cache"; }
info "$tmp/A/m.lua"
checks=$((checks + 1))
left=$(ls -d "$root"/*.tmp.* 2>/dev/null)
[ -z "$left" ] || { echo "$left" > "$tmp/log"; fail "the killed generation's temporary stayed"; }

echo "cache_key.sh: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
