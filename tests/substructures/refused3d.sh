#!/bin/sh
# refused3d.sh TTBGEN DIR: the generator's refusals of a 3D track (substructure
# kind "track2") that is not one, each message naming the item.
set -eu
gen=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
fails=0
# expect NAME MESSAGE LUA: ttbgen on the model LUA fails with MESSAGE
expect() {
  printf '%s\n' "$3" > "$dir/$1.lua"
  if "$gen" "$dir/$1.lua" --out "$dir/out" > "$dir/$1.out" 2> "$dir/$1.err"; then
    echo "$1: accepted"; fails=$((fails + 1)); return
  fi
  if ! grep -qF -- "$2" "$dir/$1.err"; then
    echo "$1: expected '$2', got:"; cat "$dir/$1.err"; fails=$((fails + 1)); return
  fi
  echo "$1: refused: $(head -1 "$dir/$1.err")"
}
props='props = { EI = 6.4e6, mu = 60, k_p = 1e8, m_s = 250, k_b = 2e8, m_b = 500, k_f = 6e7'
expect b_r_on_2d "b_r and b_b (the rails' and the ballast's lateral offsets) belong to kind = \"track2\"" \
  "local s = substructure { name = 't', kind = 'track', x_a = 0, x_b = 6, l_s = 0.6, b_r = 0.75, $props } }
load(1, field(s, 0, 0, 3)) duration(1)"
expect b_r_zero "substructure 't': substructure: half the rail spacing b_r = 0 m must be positive" \
  "local s = substructure { name = 't', kind = 'track2', x_a = 0, x_b = 6, l_s = 0.6, b_r = 0, $props, I_s = 100 } }
load(1, field(s, 0, 0, 3)) duration(1)"
expect b_r_missing "substructure 't': b_r must be given as a finite number" \
  "local s = substructure { name = 't', kind = 'track2', x_a = 0, x_b = 6, l_s = 0.6, $props, I_s = 100 } }
load(1, field(s, 0, 0, 3)) duration(1)"
expect I_s_missing "substructure 't' at the parameters' defaults: substructure: I_s = 0 kg m^2 must be positive" \
  "local s = substructure { name = 't', kind = 'track2', x_a = 0, x_b = 6, l_s = 0.6, b_r = 0.75, $props } }
load(1, field(s, 0, 0, 3)) duration(1)"
expect I_s_on_2d "props.I_s (the sleeper's roll inertia) belongs to kind = \"track2\"" \
  "local s = substructure { name = 't', kind = 'track', x_a = 0, x_b = 6, l_s = 0.6, $props, I_s = 100 } }
load(1, field(s, 0, 0, 3)) duration(1)"
expect deck_props "props.deck lists 1 decks, the layout 2 (right and left for each of its decks)" \
  "local s = substructure { name = 't', kind = 'track2', x_a = 0, x_b = 6, l_s = 0.6, b_r = 0.75,
  decks = { { from = 2, to = 4 } }, $props, I_s = 100, deck = { { EI = 1e9, mu = 5000 } } } }
load(1, field(s, 0, 0, 3)) duration(1)"
expect line_range "field: substructure 't' has lines 0 to 3" \
  "local s = substructure { name = 't', kind = 'track2', x_a = 0, x_b = 6, l_s = 0.6, b_r = 0.75,
  decks = { { from = 2, to = 4 } }, $props, I_s = 100,
  deck = { { EI = 1e9, mu = 5000 }, { EI = 1e9, mu = 5000 } } } }
load(1, field(s, 4, 0, 3)) duration(1)"
expect five_decks "substructure: 5 decks: give 0 to 4 on a 3D track" \
  "local s = substructure { name = 't', kind = 'track2', x_a = 0, x_b = 6, l_s = 0.6, b_r = 0.75,
  decks = { { from = 0.2, to = 0.4 }, { from = 1.4, to = 1.6 }, { from = 2.6, to = 2.8 },
            { from = 3.8, to = 4 }, { from = 5, to = 5.2 } }, $props, I_s = 100 } }
load(1, field(s, 0, 0, 3)) duration(1)"
[ "$fails" -eq 0 ]
