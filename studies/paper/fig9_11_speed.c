/*
 * fig9_11_speed.c: the paper's Figs. 9-11 (Section 4.2), the largest
 * responses of a crossing against the train's speed, for several magnetic
 * field intensities.
 *
 * Model: ttbi (models/ttbi.lua; see ttbi_study.c): the 24-DOF train on a
 *   layered track over two simply supported steel beams, L = 50 m, in a
 *   longitudinal field that stiffens each beam like an axial tension,
 *   omega_j^2 = [E_b I_b (j pi/L)^4 + kappa_m (j pi/L)^2] / mu_b for the bare
 *   beam, kappa_m = H_m D_b / L^2.
 * Sweep: speed parameter mu = v / v_cr = 0.05, 0.06, .., 3 with the fixed
 *   v_cr = vcr_R2 = d f_2 = 72.31 m/s of the right beam without field (the
 *   paper's 72.32 m/s for all curves, so a curve's resonance moves along the
 *   axis as the field stiffens the beam), H_m = 0, 5, 10, 20, 30: 1480
 *   crossings from the static equilibrium to x_1/L = v t / L = 2, each with
 *   adaptive Dormand-Prince 5(4) (rtol 1e-4, atol 1e-7), the responses sampled
 *   at every step and at most x_1/L = 0.001 apart (2000 samples a crossing),
 *   their peaks refined between samples (within 0.1 % of their values at a
 *   hundredth of the tolerances and twice the samples:
 *   benchmarks/bench_sweep.c), on every core.
 * Plotted against mu, one curve per H_m (red, green, blue, magenta, cyan as in
 *   the paper): Fig. 9 max_t |car body vertical displacement| (a) and
 *   acceleration (b); Fig. 10 max_t |pitch| (a) and |roll| (b) of the car
 *   body; Fig. 11 the right beam's DAF = max_t |w_b(L/2, t)| / w_st,
 *   w_st = F L^3 / (48 E_b I_b).
 * Table: the peaks over mu the paper quotes (Fig. 9a: 0.029 m at mu = 0.79
 *   for H_m = 0, 0.0165 m at mu = 1.05 for H_m = 30; Fig. 11: DAF above 1.3
 *   at mu = 0.9, 0.73 at mu = 1.27), value and location, beside ours.
 *
 * Usage: fig9_11_speed [output directory [published CSV]]
 *   (default out/fig9_11) writes fig9.png, fig10.png, fig11.png,
 *   fig9_11_sweep.csv (the sweep's file, as `ttb sweep` writes it: a row per
 *   crossing) and fig9_11_published.csv, and prints the table. The same
 *   sweep from the command line:
 *     ttb sweep ttbi --vary v=0.05:3:0.01*vcr_R2 --vary H_m=0,5,10,20,30 \
 *       --collect car_disp:max_abs --collect car_acc:max_abs \
 *       --collect car_pitch:max_abs --collect car_roll:max_abs \
 *       --collect daf_signed_right:max_abs --rtol 1e-4 --atol 1e-7 --samples 2000
 */
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"fig9_11_speed", "out/fig9_11", 4, 0, NULL,
                                      "fig9_11_published.csv", 1};
  return ttbi_sweep_main(&st, argc, argv);
}
