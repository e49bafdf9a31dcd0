#!/bin/sh
# approach_static.sh TTB MODEL DIR: the static rail deflection of the
# approach track (ttb.approach_track on the subgrade, approach_static.lua)
# under one wheel load P, far from the line's ends, against
#  - the beam on an elastic foundation (Winkler; Hetenyi):
#      w(d) = P beta / (2 k) exp(-beta |d|) (cos beta d + sin beta |d|),
#      beta = (k / (4 EI))^(1/4),
#    the rail (EI) on the pads, the ballast and the subgrade in series per
#    rail seat: k = 1 / (1/k_p + 1/k_b + 1/k_g) / l_s per length;
#  - the same beam pinned at the line's ends in n sine modes, the model's
#    own discretisation, solved mode by mode (the layers couple mode by mode
#    and the quadrature of the subgrade is exact to rounding for the modes'
#    products):  w(d) = sum_i (2/L) sin(k_i x_P) sin(k_i (x_P + d)) P / (EI k_i^4 + k).
# The model must match the second to 1e-8 (rounding of the static solve)
# and the first to within what n modes leave out, bounded by
#   sum_{i>n} 2 P / (L EI k_i^4) <= 2 P L^3 / (3 pi^4 EI n^3),
# plus the ends' influence, 2 w(0) exp(-beta x_P).
ttb=$1 model=$2 dir=$3
set -e
rm -rf "$dir"
"$ttb" run "$model" --t-end 1e-6 --method rk4 --dt 1e-6 --no-plot --out "$dir" > "$dir.log"
awk -F, -v n=64 '
  NR == 2 { for (c = 2; c <= NF; c++) w[c - 2] = -$c }
  END {
    L = 24; xP = 12; P = 1e5; EI = 2.059e11 * 3.217e-5; ls = 0.6
    k = 1 / (1 / 6.5e7 + 1 / 1.3775e8 + 1 / 7.75e7) / ls
    beta = (k / (4 * EI)) ^ 0.25; pi = atan2(0, -1)
    tail = 2 * P * L ^ 3 / (3 * pi ^ 4 * EI * n ^ 3)
    ends = 2 * P * beta / (2 * k) * exp(-beta * xP)
    bad = 0
    for (d = 0; d <= 3; d++) {
      boef = P * beta / (2 * k) * exp(-beta * d) * (cos(beta * d) + sin(beta * d))
      series = 0
      for (i = 1; i <= n; i++) {
        ki = i * pi / L
        series += 2 / L * sin(ki * xP) * sin(ki * (xP + d)) * P / (EI * ki ^ 4 + k)
      }
      printf "d = %g m: model %.6e m, %d modes %.6e m, Winkler %.6e m (allowed %.2e)\n", \
        d, w[d], n, series, boef, tail + ends
      if ((w[d] - series) ^ 2 > (1e-8 * series) ^ 2) bad = 1
      if ((w[d] - boef) ^ 2 > (tail + ends) ^ 2) bad = 1
    }
    printf "beta = %.4f 1/m, foundation %.4g N/m^2\n", beta, k
    exit bad
  }' "$dir/approach_static.csv"
