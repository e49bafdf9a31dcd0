#!/bin/sh
# car2d_ground.sh TTB MODEL DIR: ttb.vehicles.car2d on a rigid ground line
# (car2d_ground.lua, rigid contact: the wheels stay on the ground) against
# closed forms. Car body m_c, I_c on two secondaries k_s at +-l_b, bogies
# m_b, I_b on two primaries k_p at +-l_w each:
#  - bounce (r_b1 = r_b2 = r_b):  m_c r_c'' + 2 k_s (r_c - r_b) = 0,
#      m_b r_b'' + k_s (r_b - r_c) + 2 k_p r_b = 0, so omega^2 solves
#      m_c m_b w^2 - (m_c (k_s + 2 k_p) + 2 k_s m_b) w + 4 k_s k_p = 0;
#  - pitch (r_b1 = -r_b2 = r_a):  I_c th'' + 2 k_s l_b (l_b th - r_a) = 0,
#      m_b r_a'' + k_s (r_a - l_b th) + 2 k_p r_a = 0:
#      I_c m_b w^2 - (I_c (k_s + 2 k_p) + 2 k_s l_b^2 m_b) w + 4 k_s k_p l_b^2 = 0;
#  - each bogie's pitch:  omega^2 = 2 k_p l_w^2 / I_b (twice);
# the six natural frequencies `ttb modes` prints (6 significant digits) must
# be the closed forms rounded: within half a unit of their last digit. At the
# static equilibrium (the run's first row, 10 digits, to 1e-9): the leading
# wheel's load (ttb.contact.rigid's force from the wheel's own equation)
# against its share of the weight, P = (m_c / 4 + m_b / 2 + m_w) g, and the
# car body's sag, secondary and primary in series,
#   r_c = -m_c g / (2 k_s) - (m_c / 4 + m_b / 2) g / k_p.
ttb=$1 model=$2 dir=$3
set -e
rm -rf "$dir"
mkdir -p "$dir"
"$ttb" modes "$model" --count 6 > "$dir/modes.txt"
"$ttb" run "$model" --t-end 1e-6 --method rk4 --dt 1e-6 --no-plot --out "$dir" > "$dir/run.log"
cat "$dir/modes.txt"
awk -v csv="$dir/car2d_ground.csv" '
  function root(a, b, c, s) { return (b + s * sqrt(b * b - 4 * a * c)) / (2 * a) }
  BEGIN {
    mc = 16000; Ic = 0.985e6; mb = 1307.5; Ib = 738; mw = 906.5; lb = 9.5; lw = 1.28
    ks = 4.3e5; kp = 1.22e6; g = 9.81; pi = atan2(0, -1)
    w[1] = root(mc * mb, mc * (ks + 2 * kp) + 2 * ks * mb, 4 * ks * kp, -1)
    w[2] = root(mc * mb, mc * (ks + 2 * kp) + 2 * ks * mb, 4 * ks * kp, 1)
    w[3] = root(Ic * mb, Ic * (ks + 2 * kp) + 2 * ks * lb * lb * mb, 4 * ks * kp * lb * lb, -1)
    w[4] = root(Ic * mb, Ic * (ks + 2 * kp) + 2 * ks * lb * lb * mb, 4 * ks * kp * lb * lb, 1)
    w[5] = w[6] = 2 * kp * lw * lw / Ib
    for (i = 1; i <= 6; i++) f[i] = sqrt(w[i]) / (2 * pi)
    for (i = 1; i <= 6; i++) for (j = i + 1; j <= 6; j++) if (f[j] < f[i]) { x = f[i]; f[i] = f[j]; f[j] = x }
  }
  # a mode line: its number, then its frequency in Hz
  $1 ~ /^[0-9]+$/ && $2 ~ /^[0-9.eE+-]+$/ && n < 6 { got[++n] = $2 }
  END {
    bad = n != 6
    for (i = 1; i <= n; i++) {
      half = 10 ^ (int(log(f[i]) / log(10) + 100) - 100 - 5) / 2
      printf "mode %d: %s Hz, closed form %.12g Hz (within %.1e)\n", i, got[i], f[i], half
      if ((got[i] - f[i]) ^ 2 > (half * (1 + 1e-9)) ^ 2) bad = 1
    }
    FS = ","
    getline header < csv
    nc = split(header, h, ",")
    for (c = 1; c <= nc; c++) {
      if (h[c] ~ /^"?P1 /) col = c
      if (h[c] ~ /^"?body /) cb = c
    }
    getline row < csv
    split(row, r, ",")
    P = (mc / 4 + mb / 2 + mw) * g
    sag = -mc * g / (2 * ks) - (mc / 4 + mb / 2) * g / kp
    printf "P1 %.12g N, (m_c/4 + m_b/2 + m_w) g = %.12g N\n", r[col], P
    printf "r_c %.12g m, closed form %.12g m\n", r[cb], sag
    if (!col || (r[col] - P) ^ 2 > (1e-9 * P) ^ 2) bad = 1
    if (!cb || (r[cb] - sag) ^ 2 > (1e-9 * sag) ^ 2) bad = 1
    exit bad
  }' "$dir/modes.txt"
