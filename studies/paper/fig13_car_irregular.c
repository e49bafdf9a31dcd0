/*
 * fig13_car_irregular.c: the paper's Fig. 13 (Section 4.4), the car body's
 * vertical displacement (a) and acceleration (b) at v = v_cr over the random
 * rails of Fig. 12, one curve per H_m = 0, 5, 10, 20, 30, against
 * x_1(t)/L from 0 to 2.
 * Model: ttbi (models/ttbi.lua; the problem in ttbi_study.c) with the rails
 * as its inputs zeta_R, zeta_L (ttbi_irregular.h), RK4, dt = 1e-4 s.
 * Table: body_acc_rms, the RMS of car_acc over the crossing at H_m = 0,
 *   beside the paper's 0.3665 m/s^2; and its ratio to smooth rails, the
 *   paper's "about 2.6 times".
 *
 * Usage: fig13_car_irregular [output directory [published CSV]] (default
 *   out/fig13) writes fig13.png, fig13.csv (t, x1_over_L, car_disp and
 *   car_acc per H_m), irregular_summary.csv and fig13_published.csv.
 */
#include "ttbi_irregular.h"

int main(int argc, char **argv) {
  static const ttbi_irregular_study st = {"fig13_car_irregular", "out/fig13", 13, 13,
                                          "fig13_published.csv", 0};
  return ttbi_irregular_main(&st, argc, argv);
}
