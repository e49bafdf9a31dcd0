/*
 * ttbi_study.c: the paper's Section 4.2, Figs. 4-11: a high-speed train
 * crossing a two-beam steel bridge in a longitudinal magnetic field.
 *
 * Problem (docs/model.md, model models/ttbi.lua, generated/ttbi.c).
 *   One vehicle (car body, two bogies, four wheelsets: 24 DOF) on a layered
 *   track (rail, sleepers, ballast) over two simply supported bridge beams of
 *   span L = 50 m (right and left, 4 sine modes per layer: 32 DOF), linearised
 *   Hertz wheel-rail springs, smooth rails: M q'' = f(t, q, q'), 56 coordinates.
 *   The field adds kappa_m int w_b,x^2 dx / 2 to the potential of each beam,
 *     kappa_m = H_m D_b / L^2,  D_b = E_b h^3 / (12 (1 - nu^2)),
 *   so that the bare beam's omega_j^2 = [E_b I_b (j pi/L)^4 + kappa_m (j pi/L)^2] / mu_b.
 *   Speeds v = 0.1, 0.25, 0.5, 1 v_cr with v_cr = v_cr,2 = d f_2 of the right
 *   beam without field (d = 20 m; the model's report vcr_R2), intensities
 *   H_m = 0, 5, 10, 20, 30: 20 crossings, each from the static equilibrium
 *   with the front wheelset at x = 0 (t = 0) to x_1 / L = v t / L = 2, with
 *   classical RK4 at the paper's step dt = 1e-4 s, outputs at every step.
 *
 * Computed, against the horizontal axis x_1(t) / L, one curve per H_m, four
 *   panels (a)-(d) for the four speeds:
 *     Fig. 4 car body vertical displacement (from the initial equilibrium),
 *     Fig. 5 its vertical acceleration, Fig. 6 pitch, Fig. 7 roll,
 *     Fig. 8 the right beam's midspan deflection over w_st = F L^3 / (48 E_b I_b)
 *            (signed; DAF = max_t |.| in the legend).
 *   Per crossing: max |car_disp|, RMS and max |car_acc|, max |car_pitch|,
 *   max |car_roll|, DAF of the right beam; and, for every smooth-rail row of
 *   figures 4-8 in examples/data/published-responses.csv, the published value,
 *   ours and their ratio. The parameters are the reconstruction of docs/model.md (the
 *   paper's Tables 2-3 are lost): the ratios measure the distance from the
 *   paper, nothing is tuned to it.
 * Then Figs. 9-11 (fig9_11_speed.c, ttbi_speed.c): 1480 crossings at
 *   mu = v / v_cr = 0.05 .. 3 step 0.01 for the same five H_m, adaptive
 *   Dormand-Prince 5(4) per crossing: max |.| of the car body's displacement,
 *   acceleration, pitch and roll and the right beam's DAF against mu, and the
 *   peaks over mu the paper quotes (value and location) in the same table.
 *
 * Usage: ttbi_study [output directory [published CSV]]
 *   (defaults out/ttbi_study and the source tree's examples/data copy)
 *   writes fig4.png .. fig8.png, fig4a.csv .. fig8d.csv (one per panel:
 *   t, x1_over_L, one column per H_m), fig9.png .. fig11.png,
 *   fig9_11_sweep.csv (a row per crossing of the speed sweep), summary.csv
 *   (the quantities of every Figs. 4-8 crossing) and
 *   published_vs_computed.csv, and prints the tables. The sweeps and the
 *   writers are ttbi_sweep.c's and ttbi_speed.c's, shared with fig4_*.c ..
 *   fig8_*.c (one figure each) and fig9_11_speed.c.
 *   Then Section 4.4, Figs. 12-14 (ttbi_irregular.h): the crossing at v_cr over
 *   random rails of the paper's eq. 10 for the five H_m (fig12.png .. fig14.png,
 *   their CSVs, irregular_summary.csv), its rows added to
 *   published_vs_computed.csv, and the ratios to smooth rails the paper states.
 */
#include "ttbi_irregular.h"
#include "ttbi_sweep.h"

int main(int argc, char **argv) {
  static const ttbi_sweep_study st = {"ttbi_study", "out/ttbi_study", 4, 5, "summary.csv",
                                      "published_vs_computed.csv", 1};
  static const ttbi_irregular_study irregular = {"ttbi_study", "out/ttbi_study", 12, 14,
                                                 "published_vs_computed.csv", 1};
  int rc = ttbi_sweep_main(&st, argc, argv);
  return rc ? rc : ttbi_irregular_main(&irregular, argc, argv);
}
