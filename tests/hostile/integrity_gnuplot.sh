#!/bin/sh
# integrity_gnuplot.sh: a stand-in for gnuplot (TTB_GNUPLOT) that reads the
# commands on its input and writes, at the path of their first `set output`,
# a whole 1 x 1 PNG, or with INTEGRITY_PNG=short one cut before its IEND
# chunk, as gnuplot leaves it on a full disk (and exits 0 all the same).
out=$(sed -n "s/^set output '\(.*\)'\$/\1/p" | head -n 1)
[ -n "$out" ] || exit 1
png='\211\120\116\107\015\012\032\012\000\000\000\015\111\110\104\122\000\000\000\001\000\000\000\001\010\000\000\000\000\072\176\233\125\000\000\000\012\111\104\101\124\170\234\143\140\000\000\000\002\000\001\110\257\244\161'
end='\000\000\000\000\111\105\116\104\256\102\140\202'
if [ "$INTEGRITY_PNG" = short ]; then printf "$png" > "$out"; else printf "$png$end" > "$out"; fi
