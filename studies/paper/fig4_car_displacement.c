/*
 * fig4_car_displacement.c: the paper's Fig. 4 (Section 4.2), vertical
 * displacement of the car body while a high-speed train crosses a two-beam
 * bridge in a longitudinal magnetic field.
 *
 * Plotted: r_cy(t) - r_cy(0), the car body's vertical displacement from the
 *   static equilibrium (output car_disp, m), against x_1(t)/L = v t / L from
 *   0 to 2, one curve per H_m = 0, 5, 10, 20, 30, panels (a)-(d) for
 *   v = 0.1, 0.25, 0.5, 1 v_cr (v_cr = d f_2 of the right beam without field,
 *   the model's report vcr_R2 = 72.31 m/s).
 * Model: ttbi (models/ttbi.lua; problem statement in ttbi_study.c): a 24-DOF
 *   vehicle on rail, sleepers and ballast over two simply supported beams,
 *   L = 50 m, 4 modes per layer, Hertz contact, smooth rails; the field
 *   stiffens each beam by kappa_m = H_m D_b / L^2. RK4, dt = 1e-4 s.
 * Table: body_disp_max = max_t |car_disp| over the crossing, beside the
 *   paper's values for H_m = 0 and 30 at each speed.
 *
 * Usage: fig4_car_displacement [output directory [published CSV]]
 *   (default out/fig4) writes fig4.png, fig4a.csv .. fig4d.csv (t, x1_over_L,
 *   one column per H_m) and fig4_published.csv, and prints the table.
 */
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"fig4_car_displacement", "out/fig4", 4, 1, NULL,
                                      "fig4_published.csv", 0};
  return ttbi_sweep_main(&st, argc, argv);
}
