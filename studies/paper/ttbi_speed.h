/*
 * ttbi_speed.h: the speed sweep behind the paper's Figs. 9-11 (Section 4.2),
 * shared by ttbi_study.c (with Figs. 4-8), fig9_11_speed.c (alone) and
 * benchmarks/bench_sweep.c.
 *
 * The sweep: ttbi crossing the bridge (from the static equilibrium to
 * x_1/L = 2) at mu = v / v_cr = 0.05, 0.06, ..., 3 with v_cr = vcr_R2 =
 * 72.31 m/s, the right beam's second critical speed without field (the
 * report at the defaults, H_m = 0, as the paper's v_cr = 72.32 m/s is for
 * every curve), for H_m = 0, 5, 10, 20, 30: 296 x 5 = 1480 crossings, each
 * with adaptive Dormand-Prince 5(4) at TTBI_SPEED_RTOL, TTBI_SPEED_ATOL,
 * sampled at every step and at most 1 / TTBI_SPEED_SAMPLES of the crossing
 * apart (converged to 0.1 %: benchmarks/bench_sweep.c compares with a
 * hundredth of the tolerances and twice the samples), on every core, through
 * the sweep engine of `ttb sweep` (ttb_sweep.h). Collected per crossing:
 * max |.| of the car body's vertical displacement, acceleration, pitch and
 * roll and of the right beam's midspan deflection over its static value (the
 * DAF).
 */
#ifndef TTBI_SPEED_H
#define TTBI_SPEED_H

#include "published.h"
#include "ttb_sweep.h"

#define TTBI_SPEED_RTOL 1e-4
#define TTBI_SPEED_ATOL 1e-7
#define TTBI_SPEED_SAMPLES 2000 /* samples at most x_1/L = 0.001 apart (5 cm) */

/* The statistics, in the order collected. */
enum { TTBI_SPEED_DISP, TTBI_SPEED_ACC, TTBI_SPEED_PITCH, TTBI_SPEED_ROLL, TTBI_SPEED_DAF,
       TTBI_SPEED_NSTAT };

typedef struct ttbi_speed {
  ttb_sweep sweep;
  double *results; /* npoints x TTBI_SPEED_NSTAT */
  double seconds;  /* wall time of the crossings */
} ttbi_speed;

/* The Figs. 9-11 sweep into s (ttb_sweep_free it) at tolerances rtol, atol
   and `samples` (ttb_sweep.h); mu NULL for the paper's speeds, else the
   values of mu as --vary writes them ("0.05,1,3"; "0.05:3:0.01" is the
   paper's). */
int ttbi_speed_define(ttb_sweep *s, const char *mu, double rtol, double atol, long samples,
                      ttb_error *err);

/*
 * Defines and runs the sweep (at TTBI_SPEED_RTOL, TTBI_SPEED_ATOL) into sp and
 * writes into dir: fig9_11_sweep.csv (the sweep's file: a row per crossing),
 * fig9.png (car body displacement, acceleration), fig10.png (pitch, roll) and
 * fig11.png (DAF) against mu, one curve per H_m in the paper's colours (a
 * warning without gnuplot). Prints what it does.
 */
int ttbi_speed_run(ttbi_speed *sp, const char *dir, ttb_error *err);

/* For a published row of Fig. 9a or 11 (the peak of a curve over mu): 1 with
   our peak value and its mu; 0 for a row of another figure. */
int ttbi_speed_quote(const ttbi_speed *sp, const published_row *r, double *value, double *mu);

void ttbi_speed_free(ttbi_speed *sp);

#endif
