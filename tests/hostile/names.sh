#!/bin/sh
# names.sh TTB SRC TMP: file names, paths and names inside files that would be
# code or markup where ttb writes them: gnuplot scripts (a newline ends
# gnuplot's command and starts the next), Markdown and HTML reports (a
# backtick, a space, brackets), the terminal (ESC, BEL). Each must be refused
# with a message naming it, or written so that it means itself, and nothing
# else may run: no file PWNED appears anywhere under TMP.
ttb=$1 src=$2 tmp=$3
fails=0
fail() { echo "names.sh: $*" >&2; fails=$((fails + 1)); }
rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
cd "$tmp" || exit 1
export XDG_CACHE_HOME="$tmp/cache"
nl='
'
evil="evil${nl}system(\"touch PWNED\")${nl}#"

# run CODE PATTERN ARGS...: ttb ARGS exits CODE and prints a line matching PATTERN.
run() {
  want=$1 pattern=$2
  shift 2
  out=$("$ttb" "$@" 2>&1)
  got=$?
  [ "$got" -eq "$want" ] || fail "ttb $*: exit $got, expected $want: $out"
  printf '%s\n' "$out" | grep -Eq -- "$pattern" || fail "ttb $*: no line matches '$pattern': $out"
}

bridge() { # bridge FILE NAME: a small bridge checked at three speeds (it fails: exit 3)
  cat >"$1" <<EOF
bridge { name = "$2", span = 20, EI = 6e10, mass = 25000, structure = "prestressed_concrete",
         ballasted = true, line_speed = 200, lowest_speed = 200, speed_step = 20 }
EOF
}

# gnuplot: an output folder, a bridge file and a fit file whose names hold
# newlines are refused as arguments (exit 2), before anything is written.
run 2 'control character' run three_mass --out "$tmp/$evil"
bridge "$tmp/$evil.lua" "plain"
run 2 'control character' check "$tmp/$evil.lua" --out "$tmp/check"
sed "s|\"fit_two_mass_chain|\"$src/examples/fit_two_mass_chain|" \
  "$src/examples/fit_two_mass_chain.lua" >"$tmp/$evil.lua"
run 2 'control character' fit "$tmp/$evil.lua" --out "$tmp/fit"
# ... and a data file named so, named inside a plain fit file.
cp "$src/examples/fit_two_mass_chain_y1.csv" "$tmp/$evil.csv"
printf '%s\n' 'model "two_mass_chain"' \
  'fit { "c1", start = 1.5, lower = 1e-3, upper = 100, log = true }' \
  'data { "evil\nsystem(\"touch PWNED\")\n#.csv", output = "y1" }' >"$tmp/data.lua"
run 1 'data.lua:3: .*control character' fit "$tmp/data.lua" --out "$tmp/fit_data"

# The terminal and the report's title: a bridge named with ESC and BEL.
printf 'bridge { name = "\\27]0;pwned\\7", span = 20, EI = 6e10, mass = 25000, structure = "prestressed_concrete", ballasted = true, line_speed = 200 }\n' >"$tmp/esc.lua"
run 1 'esc.lua:1: bridge: name must be one line of text' check "$tmp/esc.lua" --out "$tmp/check"

# Markdown and HTML: markup in the bridge's name, a backtick and an image in
# its file's name, a space that must not cut the figures' links.
bridge "$tmp/markup.lua" "<script>alert(1)</script> *bold* [link](http://example.invalid/)"
run 3 'wrote .*markup_check.html' check "$tmp/markup.lua" --out "$tmp/report"
html="$tmp/report/markup_check.html"
grep -q '<script>' "$html" && fail "$html: the name's <script> reached the HTML as markup"
grep -q '&lt;script&gt;alert(1)&lt;/script&gt;' "$html" || fail "$html: the name is not in the page as text"
grep -q 'href="http://example.invalid/"' "$html" && fail "$html: the name's link became a link"
name='a`b ![x](http:x.png) c'
bridge "$tmp/$name.lua" "plain"
run 3 'wrote .*_check.html' check "$tmp/$name.lua" --out "$tmp/report"
html="$tmp/report/${name}_check.html"
grep -q 'src="http' "$html" && fail "$html: the file name injected a remote image"
# The page shows exactly the two figures written beside it, each linked by
# its percent-encoded file name (RFC 3986: every byte but A-Z a-z 0-9 - . _).
enc() {
  printf '%s' "$1" | od -An -v -tx1 | tr -s ' ' '\n' | grep . | while read -r h; do
    case $h in
    2d | 2e | 5f | 3[0-9] | 4[1-9a-f] | 5[0-9a] | 6[1-9a-f] | 7[0-9a]) printf "\\$(printf '%03o' "0x$h")" ;;
    *) printf '%%%s' "$(echo "$h" | tr a-f A-F)" ;;
    esac
  done
}
[ "$(grep -o '<img ' "$html" | wc -l)" -eq 2 ] || fail "$html: not two images"
for fig in acc disp; do
  [ -s "$tmp/report/${name}_check_$fig.png" ] || fail "no figure ${name}_check_$fig.png"
  grep -qF "src=\"$(enc "${name}_check_$fig.png")\"" "$html" || fail "$html: figure $fig not linked"
done

found=$(find "$tmp" -name PWNED | head -1)
[ -z "$found" ] || fail "something ran: $found"
[ ! -e "$tmp/PWNED" ] || fail "something ran: $tmp/PWNED"
[ "$fails" -eq 0 ] && echo "names.sh: every hostile name refused or written as itself"
exit "$fails"
