/*
 * ttbi_irregular.h: the paper's Section 4.4, Figs. 12-14: the train at v_cr
 * over randomly irregular rails, shared by ttbi_study.c (the main job) and
 * fig12_profiles.c, fig13_car_irregular.c, fig14_pitch_roll_irregular.c.
 *
 * Rails: the paper's eq. 10 (ttb_irregularity.h, spectrum "paper"),
 *   r(x) = sum_k sqrt(4 A_r (w_k/w_0)^-2 dw) cos(w_k x - phi_k),  w_k = k dw,
 * with w_0 = 1/(2 pi) rad/m as the paper gives it and what it does not give
 * chosen here: A_r = 7.959e-6 m^2/(rad/m), the German low-interference level
 * of a high-speed line (the spectrum of an ICE's track) where both spectra
 * fall as w^-2; wavelengths 1 to 120 m (from the shortest the 24-DOF
 * vehicle resolves to beyond the car body's bounce at v_cr, 72 m at 1 Hz);
 * dw = 2 pi / 960 m (the band from its 8th line), N = 953 lines; right and
 * left rails independent, seed 1; sampled every 5 cm from x = -30 to 120 m
 * (the wheelsets read x = -20 .. 100 m over the crossing).
 * Crossings: ttbi (Hertz contact) at v = v_cr (the report vcr_R2) for
 * H_m = 0, 5, 10, 20, 30 on these rails, and at H_m = 0 on smooth rails
 * for the paper's ratios; RK4, dt = 1e-4 s, from the static equilibrium to
 * x_1 / L = 2, on every core.
 */
#ifndef TTBI_IRREGULAR_H
#define TTBI_IRREGULAR_H

typedef struct ttbi_irregular_study {
  const char *name;            /* the program, for its messages */
  const char *dir;             /* the output directory when argv[1] is not given */
  int first, last;             /* figures first .. last of 12 .. 14 */
  const char *table;           /* the published-vs-computed file */
  int append;                  /* add to the table a study wrote before (the main job) */
} ttbi_irregular_study;

/*
 * The program `name [output directory [published CSV]]`: generates the
 * rails, runs the crossings and writes into the directory per figure N
 * figN.png and figN.csv (fig12: x, x/L and both rails, and
 * fig12_spectrum.png, their realised spectra over eq. 10's; fig13: car body
 * displacement and acceleration, fig14: pitch and roll, per H_m against
 * x_1/L at the steps that keep every curve's extrema at 1000 columns),
 * irregular_summary.csv (per crossing: RMS and max |car_acc|, max |car_disp|,
 * |car_pitch|, |car_roll|), the published rows of these figures (13b, 14a,
 * 14b: v_cr, H_m = 0) beside ours, and prints the ratios to smooth rails the
 * paper states. Returns the exit status (0, or 1 after printing the error).
 */
int ttbi_irregular_main(const ttbi_irregular_study *st, int argc, char **argv);

#endif
