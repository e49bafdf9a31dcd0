/*
 * fig12_profiles.c: the paper's Fig. 12 (Section 4.4), the random vertical
 * irregularity of the right and left rails, from its eq. 10,
 *   r(x) = sum_k sqrt(4 A_r (w_k/w_0)^-2 dw) cos(w_k x - phi_k),  w_k = k dw,
 * with the values the paper leaves open chosen in ttbi_irregular.h (A_r =
 * 7.959e-6 m^2/(rad/m), w_0 = 1/(2 pi) rad/m, wavelengths 1 to 120 m, N = 953
 * lines, dw = 2 pi / 960 m, seed 1, independent rails), against the position
 * x/L the train reaches (x from the bridge's entry, L = 50 m).
 *
 * Usage: fig12_profiles [output directory] (default out/fig12) writes
 *   fig12.png, fig12.csv (x [m], x/L, zeta_R, zeta_L) and fig12_spectrum.png
 *   (each rail's periodogram over eq. 10's spectrum); it runs the crossings
 *   of Figs. 13-14 too, whose tables it prints.
 */
#include "ttbi_irregular.h"

int main(int argc, char **argv) {
  static const ttbi_irregular_study st = {"fig12_profiles", "out/fig12", 12, 12,
                                          "fig12_published.csv", 0};
  return ttbi_irregular_main(&st, argc, argv);
}
