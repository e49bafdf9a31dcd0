/*
 * ttbi_sweep.h: the sweep behind the paper's Figs. 4-8 (Section 4.2) and its
 * writers, shared by ttbi_study.c (every figure) and fig4_*.c .. fig8_*.c
 * (one each).
 *
 * The sweep: 20 crossings of the train-track-bridge model ttbi (RK4 at the
 * paper's dt = 1e-4 s, from the static equilibrium to x_1/L = 2) at
 * v = 0.1, 0.25, 0.5, 1 v_cr (v_cr = the report vcr_R2 without field) and
 * H_m = 0, 5, 10, 20, 30, on every core. Each figure is described once in
 * ttbi_sweep.c: the output it plots, its label and unit, the legend, and the
 * scalars of it the paper quotes (max |.| or RMS over the crossing).
 */
#ifndef TTBI_SWEEP_H
#define TTBI_SWEEP_H

#include <stddef.h> /* NULL, for the optional files */

/* A study: figures first .. first + nfig - 1 (of 4 .. 8; nfig = 0: none) and,
   with speed, Figs. 9-11 (ttbi_speed.h). */
typedef struct ttbi_sweep_study {
  const char *name;    /* the program, for its error messages */
  const char *dir;     /* the output directory when argv[1] is not given */
  int first, nfig;
  const char *summary; /* per-crossing table of the figures' scalars; NULL: none */
  const char *table;   /* the published values beside ours */
  int speed;           /* also the speed sweep of Figs. 9-11 */
} ttbi_sweep_study;

/*
 * The program `name [output directory [published CSV]]` (default: the source
 * tree's examples/data/published-responses.csv): runs the sweep and writes
 * into the directory, per figure N, figN.png (2 x 2 panels, one per speed, one
 * curve per H_m against x_1/L; a warning without gnuplot) and figNa.csv ..
 * figNd.csv (t, x1_over_L, one column per H_m, at the steps that keep every
 * curve's extrema at 1000 columns across x_1/L: ttb_decimate.h); with speed,
 * the files of ttbi_speed_run; then the summary, and the table of every
 * smooth-rail row of these figures in the published CSV: published value and,
 * for Figs. 9-11, its mu, ours (value and mu) and their ratio. Prints the
 * tables. Returns the exit status (0, or 1 after printing the error).
 */
int ttbi_sweep_main(const ttbi_sweep_study *st, int argc, char **argv);

#endif
