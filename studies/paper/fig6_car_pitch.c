/*
 * fig6_car_pitch.c: the paper's Fig. 6 (Section 4.2), pitch of the car body
 * (rotation about the lateral axis, nose-up positive) on the magnetic
 * two-beam bridge.
 *
 * Plotted: theta_cz(t) - theta_cz(0) (output car_pitch, rad) against
 *   x_1(t)/L in [0, 2]; five curves, H_m = 0, 5, 10, 20, 30; four panels,
 *   v / v_cr = 0.1, 0.25, 0.5, 1 (v_cr = 72.31 m/s, report vcr_R2 of ttbi).
 *   Pitch follows from the front and rear bogies meeting the deflected beam
 *   at different points (bogie centres 2 l_b apart).
 * Model: ttbi, models/ttbi.lua (ttbi_study.c states it in full): vehicle,
 *   track and two simply supported 50 m bridge beams, each in a magnetic
 *   field of dimensionless intensity H_m; the crossing starts from the static
 *   equilibrium with the front wheelset at x = 0; RK4, dt = 1e-4 s.
 * Table: body_pitch_max = max_t |car_pitch| at v = v_cr, H_m = 0 and 30.
 *
 * Usage: fig6_car_pitch [output directory [published CSV]]
 *   (default out/fig6) writes fig6.png, fig6a.csv .. fig6d.csv and
 *   fig6_published.csv, and prints the table.
 */
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"fig6_car_pitch", "out/fig6", 6, 1, NULL,
                                      "fig6_published.csv", 0};
  return ttbi_sweep_main(&st, argc, argv);
}
