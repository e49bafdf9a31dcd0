/*
 * fig14_pitch_roll_irregular.c: the paper's Fig. 14 (Section 4.4), the car
 * body's pitch (a) and roll (b) at v = v_cr over the random rails of
 * Fig. 12, one curve per H_m = 0, 5, 10, 20, 30, against x_1(t)/L.
 * Model: ttbi with the rails as its inputs zeta_R, zeta_L (ttbi_irregular.h),
 * RK4, dt = 1e-4 s.
 * Table: body_pitch_max and body_roll_max at H_m = 0 beside the paper's
 *   1.35e-3 and 3.28e-4 rad; their ratios to smooth rails (the paper's
 *   "about 15 %" and "about 17.5 times").
 *
 * Usage: fig14_pitch_roll_irregular [output directory [published CSV]]
 *   (default out/fig14) writes fig14.png, fig14.csv, irregular_summary.csv
 *   and fig14_published.csv.
 */
#include "ttbi_irregular.h"

int main(int argc, char **argv) {
  static const ttbi_irregular_study st = {"fig14_pitch_roll_irregular", "out/fig14", 14, 14,
                                          "fig14_published.csv", 0};
  return ttbi_irregular_main(&st, argc, argv);
}
