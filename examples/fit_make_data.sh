#!/bin/sh
# Regenerates the synthetic records of the fit examples (seeded, so the files
# are reproducible): fit_make_data.sh [BUILD_DIR] (default ../build).
set -e
cd "$(dirname "$0")"
G=${1:-../build}/runtime/fit/fit_make_data
# two_mass_chain, true dampers c1 = 0.5, c2 = 0.2 N s/m, noise 0.2 mm
$G two_mass_chain y1 10 0.01 2e-4 1 fit_two_mass_chain_y1.csv c1=0.5 c2=0.2
$G two_mass_chain y2 10 0.01 2e-4 2 fit_two_mass_chain_y2_W12.csv c1=0.5 c2=0.2 W=12
# three_mass, true suspension damping c = 2000 N s/m
$G three_mass body_acc 6.5 0.005 2e-3 3 fit_three_mass_body_acc.csv c=2000
$G three_mass midspan 6.5 0.005 2e-5 4 fit_three_mass_midspan.csv c=2000
