/*
 * fig8_bridge_daf.c: the paper's Fig. 8 (Section 4.2), midspan deflection of
 * the right bridge beam under the crossing train, as a dynamic amplification
 * factor, for several magnetic field intensities.
 *
 * Plotted: w_b(L/2, t) / w_st with w_st = F L^3 / (48 E_b I_b), F the right
 *   beam's share of the train's weight (output daf_signed_right; up is
 *   positive, so the loaded beam is negative), against x_1(t)/L in [0, 2];
 *   one curve per H_m = 0, 5, 10, 20, 30, its DAF in the legend; panels
 *   (a)-(d) for v = 0.1, 0.25, 0.5, 1 v_cr, v_cr = vcr_R2 = 72.31 m/s.
 * Model: ttbi (models/ttbi.lua; see ttbi_study.c): the train on a layered
 *   track over two simply supported beams, L = 50 m, in a field that gives
 *   omega_j^2 = [E_b I_b (j pi/L)^4 + kappa_m (j pi/L)^2] / mu_b for the bare
 *   beam, kappa_m = H_m D_b / L^2; RK4 at dt = 1e-4 s.
 * Table: daf = max_t |w_b(L/2, t)| / w_st at v = v_cr, H_m = 0 and 30.
 *
 * Usage: fig8_bridge_daf [output directory [published CSV]]
 *   (default out/fig8) writes fig8.png, fig8a.csv .. fig8d.csv and
 *   fig8_published.csv, and prints the table.
 */
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"fig8_bridge_daf", "out/fig8", 8, 1, NULL,
                                      "fig8_published.csv", 0};
  return ttbi_sweep_main(&st, argc, argv);
}
