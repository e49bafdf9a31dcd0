/*
 * fig7_car_roll.c: the paper's Fig. 7 (Section 4.2), roll of the car body
 * (rotation about the track axis) on the magnetic two-beam bridge.
 *
 * Plotted: theta_cx(t) - theta_cx(0) (output car_roll, rad) over x_1(t)/L
 *   from 0 to 2, for H_m = 0, 5, 10, 20, 30 (curves) and v = 0.1, 0.25, 0.5,
 *   1 v_cr (panels a-d; v_cr = vcr_R2 = 72.31 m/s). With smooth rails and a
 *   symmetric vehicle the roll comes from the difference between the right
 *   and left beams (I_b = 0.1774 and 0.1906 m^4).
 * Model: ttbi (models/ttbi.lua, full statement in ttbi_study.c): 24-DOF
 *   vehicle, rail-sleeper-ballast track and two 50 m beams (4 modes each),
 *   the field adding kappa_m int w_b,x^2 dx / 2 to each beam's potential;
 *   RK4, dt = 1e-4 s.
 * Table: body_roll_max = max_t |car_roll| at v = v_cr, H_m = 0.
 *
 * Usage: fig7_car_roll [output directory [published CSV]]
 *   (default out/fig7) writes fig7.png, fig7a.csv .. fig7d.csv and
 *   fig7_published.csv, and prints the table.
 */
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"fig7_car_roll", "out/fig7", 7, 1, NULL,
                                      "fig7_published.csv", 0};
  return ttbi_sweep_main(&st, argc, argv);
}
