/*
 * three_mass_fig3.c: a three-mass vehicle crossing a simply supported beam,
 * the validation case of the paper's Section 4.1, Fig. 3 a-d (after Yang &
 * Sun, Eng. Struct. 224 (2020) 111248).
 *
 * Problem.
 *   A simply supported Euler-Bernoulli beam of span L, bending stiffness EI and
 *   mass mu per length, undamped, in n = 3 sine modes:
 *     w(x, t) = sum_{i=1..3} phi_i(x) q_i(t),  phi_i(x) = sqrt(2/L) sin(i pi x / L)
 *   on 0 <= x <= L, w = 0 off the span. A vehicle body (the paper's "bogie") of
 *   mass Mv and pitch inertia Iv, bounce yv (up) and pitch th (nose up), rests
 *   on two suspension springs k (dampers c = 0) at +-d/2 from its centre; under
 *   each spring a wheel of mass Mw stays in contact with the beam:
 *     w_1 = w(x_1, t), w_2 = w(x_2, t),  x_1 = v t (front), x_2 = v t - d (rear).
 *   Coordinates q = (yv, th, q_1, q_2, q_3). With the spring elongations
 *   e_1,2 = yv +- d/2 th - w_1,2:
 *     T = 1/2 Mv yv'^2 + 1/2 Iv th'^2 + 1/2 Mw (w_1'^2 + w_2'^2)
 *         + 1/2 mu sum q_i'^2
 *     V = 1/2 k (e_1^2 + e_2^2) + g (Mv yv + Mw (w_1 + w_2))
 *         + 1/2 EI sum (i pi / L)^4 q_i^2
 *     D = 1/2 c (e_1'^2 + e_2'^2)
 *   where w_k' = dw/dt + v dw/dx is the total derivative along the moving
 *   contact point; Lagrange's equations give M(t) q'' = f(t, q, q') (model
 *   file models/three_mass.lua, generated code generated/three_mass.c).
 *
 * Parameters (paper, Section 4.1): L = 30 m, E = 27.5 GPa, I = 0.175 m^4,
 *   mu = 1000 kg/m, Mv = 1500 kg, Iv = 2738 kg m^2, Mw = 15 kg, k = 85 kN/m,
 *   c = 0, d = 2.5 m, v = 5 m/s, g = 9.81 m/s^2. Beam modes 3.83, 15.3,
 *   34.5 Hz; body bounce about 1.7 Hz, pitch about 1.6 Hz.
 *
 * Computed. From the static equilibrium with the front wheel at x = 0 (both
 *   wheels on rigid ground) to t = (L + d) / v = 6.5 s, when the rear wheel
 *   leaves the span: the body's vertical displacement and pitch (measured from
 *   t = 0), vertical velocity and acceleration, (a) to (d) of Fig. 3, with
 *     - RK4 at the paper's step dt = 0.01 s, and
 *     - RK4 at dt = 1e-4 s, the converged solution, checked against RK4 at
 *       dt = 2e-4 s and adaptive Dormand-Prince 5(4) at rtol = 1e-10; the
 *       largest differences on the output grid, relative to each output's
 *       peak, are printed.
 *   All runs report every 0.01 s.
 *
 * Usage: three_mass_fig3 [output directory]   (default out/three_mass_fig3)
 *   writes fig3.csv (t and the eight series), fig3.png (four panels, both
 *   steps in each) and prints the peak |value| of every output for both steps.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "three_mass.h"
#include "ttb_csv.h"
#include "ttb_figure.h"
#include "ttb_fs.h"
#include "study.h"
#include "ttb_integrate.h"
#include "ttb_parallel.h"
#include "ttb_recorder.h"
#include "ttb_summary.h"

#define NOUT 4          /* the outputs of Fig. 3 */
#define DT_PAPER 0.01   /* the paper's step, also the output interval */
#define DT_FINE 1e-4    /* the converged step */
#define RTOL_CHECK 1e-10

static const char *const fig_outputs[NOUT] = {"body_disp", "body_vel", "body_acc",
                                              "body_pitch"};
static const char *const fig_quantity[NOUT] = {"vertical displacement", "vertical velocity",
                                               "vertical acceleration", "pitch rotation"};

/* The model at its defaults (the paper's), in static equilibrium, and the
   output indices of fig_outputs. */
typedef struct problem {
  ttb_instance *in;
  int cols[NOUT];
} problem;

static int problem_init(problem *pb, const ttb_model *m, ttb_error *err) {
  int k;
  memset(pb, 0, sizeof *pb);
  for (k = 0; k < NOUT; k++)
    if ((pb->cols[k] = study_output(m, fig_outputs[k], err)) < 0) return pb->cols[k];
  return (pb->in = study_instance(m, NULL, NULL, 0, 1, err)) ? 0 : err->status;
}

/* One run with RK4 at step dt (dt = 0: Dormand-Prince at RTOL_CHECK) into r->rec,
   reporting every DT_PAPER; *wall = its wall-clock time [s]. */
static int run(const problem *pb, double dt, ttb_recorder *r, double *wall, ttb_error *err) {
  ttb_integrate_opts o;
  ttb_system sys;
  double t0;
  int rc;
  ttb_integrate_defaults(&o);
  if (dt > 0.0) {
    o.method = ttb_rk4;
    o.dt = dt;
    o.out_every = (long)floor(DT_PAPER / dt + 0.5);
  } else {
    o.rtol = RTOL_CHECK;
    o.atol = 1e-14;
    o.out_dt = DT_PAPER;
  }
  if ((rc = ttb_recorder_init(r, pb->in, pb->cols, NOUT, (long)(pb->in->t_end / DT_PAPER) + 2,
                              err)))
    return rc;
  sys = ttb_instance_system(pb->in);
  t0 = ttb_now();
  rc = ttb_integrate(&sys, 0.0, pb->in->x0, pb->in->t_end, &o, ttb_recorder_output, r, NULL, err);
  *wall = ttb_now() - t0;
  return rc;
}

/* Largest |a - b| over the common output times, relative to the peak |b|, per output. */
static int max_rel_diff(const ttb_history *a, const ttb_history *b, double *diff,
                        ttb_error *err) {
  ttb_summary_stat st[NOUT];
  long i;
  int k;
  if (a->nrow != b->nrow)
    return ttb_fail(err, TTB_EINVAL, "runs with %ld and %ld output times", a->nrow, b->nrow);
  ttb_summary_compute(b, st);
  for (k = 0; k < NOUT; k++) diff[k] = 0.0;
  for (i = 0; i < a->nrow; i++)
    for (k = 0; k < NOUT; k++)
      diff[k] = fmax(diff[k], fabs(TTB_HISTORY_AT(a, i, k) - TTB_HISTORY_AT(b, i, k)) /
                                  st[k].max_abs);
  return 0;
}

/* The two runs side by side: columns k (paper step) and NOUT + k (converged). */
static int merge(const ttb_history *paper, const ttb_history *fine, const char *const *names,
                 const char *const *units, ttb_history *both, ttb_error *err) {
  double y[2 * NOUT];
  long i;
  int rc;
  if ((rc = ttb_history_init(both, 2 * NOUT, names, units, paper->nrow, err))) return rc;
  for (i = 0; i < paper->nrow && i < fine->nrow; i++) {
    if (fabs(TTB_HISTORY_AT(paper, i, -1) - TTB_HISTORY_AT(fine, i, -1)) > 1e-9)
      return ttb_fail(err, TTB_EINVAL, "output times differ at row %ld", i);
    memcpy(y, &TTB_HISTORY_AT(paper, i, 0), NOUT * sizeof(double));
    memcpy(y + NOUT, &TTB_HISTORY_AT(fine, i, 0), NOUT * sizeof(double));
    if ((rc = ttb_history_append(both, TTB_HISTORY_AT(paper, i, -1), y, err))) return rc;
  }
  return 0;
}

static int write_figure(const char *path, const ttb_history *both, ttb_error *err) {
  ttb_curve curves[NOUT][2];
  ttb_panel panels[NOUT];
  char ylabel[NOUT][64], title[NOUT][64];
  int k, s;
  memset(curves, 0, sizeof curves);
  for (k = 0; k < NOUT; k++) {
    for (s = 0; s < 2; s++) {
      curves[k][s].label = s ? "RK4, Δt = 1e-4 s (converged)" : "RK4, Δt = 0.01 s (paper)";
      curves[k][s].x = &TTB_HISTORY_AT(both, 0, -1);
      curves[k][s].y = &TTB_HISTORY_AT(both, 0, s * NOUT + k);
      curves[k][s].n = both->nrow;
      curves[k][s].stride = both->ncol + 1;
    }
    snprintf(title[k], sizeof title[k], "(%c) body %s", 'a' + k, fig_quantity[k]);
    snprintf(ylabel[k], sizeof ylabel[k], "%s [%s]", fig_outputs[k], both->units[k]);
    panels[k].title = title[k];
    panels[k].xlabel = "t [s]";
    panels[k].ylabel = ylabel[k];
    panels[k].curves = curves[k];
    panels[k].ncurves = 2;
  }
  return ttb_figure(path, panels, NOUT, 2, "Three-mass vehicle on a 30 m beam, v = 5 m/s "
                    "(paper Fig. 3)", err);
}

static void print_table(const ttb_history *both, const double *d_half, const double *d_dopri,
                        double wall) {
  ttb_summary_stat st[2 * NOUT];
  int k;
  ttb_summary_compute(both, st);
  printf("0 <= t <= %g s from the static equilibrium, outputs every %g s\n",
         TTB_HISTORY_AT(both, both->nrow - 1, -1), DT_PAPER);
  printf("  %-32s %15s  %15s  %10s\n", "peak |value|", "RK4 dt = 0.01 s", "RK4 dt = 1e-4 s",
         "difference");
  for (k = 0; k < NOUT; k++) {
    char name[64];
    snprintf(name, sizeof name, "%s [%s]", fig_outputs[k], both->units[k]);
    printf("  %-32s %15.6e  %15.6e  %+9.2f%%\n", name, st[k].max_abs, st[NOUT + k].max_abs,
           100.0 * (st[k].max_abs / st[NOUT + k].max_abs - 1.0));
  }
  printf("  %-32s %15s  %15s\n", "dt = 1e-4 s: max |diff| / peak", "vs RK4 dt = 2e-4",
         "vs DOPRI5 1e-10");
  for (k = 0; k < NOUT; k++)
    printf("  %-32s %15.2e  %15.2e\n", fig_outputs[k], d_half[k], d_dopri[k]);
  printf("converged run (RK4 dt = 1e-4 s, %.0f steps): %.3f s wall time\n",
         TTB_HISTORY_AT(both, both->nrow - 1, -1) / DT_FINE, wall);
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "out/three_mass_fig3";
  static const char *const steps[2] = {"dt0.01", "dt1e-4"};
  char names[2 * NOUT][48], path[4096];
  const char *name_ptr[2 * NOUT], *unit_ptr[2 * NOUT];
  ttb_recorder paper, fine, half, dopri;
  ttb_history both;
  problem pb;
  ttb_error err;
  double d_half[NOUT], d_dopri[NOUT], wall, unused;
  int k, rc;

  memset(&paper, 0, sizeof paper);
  fine = half = dopri = paper;
  memset(&both, 0, sizeof both);
  if ((rc = problem_init(&pb, &three_mass_model, &err)) ||
      (rc = run(&pb, DT_PAPER, &paper, &unused, &err)) ||
      (rc = run(&pb, DT_FINE, &fine, &wall, &err)) ||
      (rc = run(&pb, 2 * DT_FINE, &half, &unused, &err)) ||
      (rc = run(&pb, 0.0, &dopri, &unused, &err)) ||
      (rc = max_rel_diff(&half.rec, &fine.rec, d_half, &err)) ||
      (rc = max_rel_diff(&dopri.rec, &fine.rec, d_dopri, &err)))
    goto done;
  for (k = 0; k < 2 * NOUT; k++) {
    snprintf(names[k], sizeof names[k], "%s_%s", fig_outputs[k % NOUT], steps[k / NOUT]);
    name_ptr[k] = names[k];
    unit_ptr[k] = pb.in->model->output_units[pb.cols[k % NOUT]];
  }
  if ((rc = merge(&paper.rec, &fine.rec, name_ptr, unit_ptr, &both, &err)) ||
      (rc = ttb_mkdirs(dir, &err)))
    goto done;
  snprintf(path, sizeof path, "%s/fig3.csv", dir);
  if ((rc = ttb_csv_write(path, &both, &err))) goto done;
  printf("wrote %s (%ld rows)\n", path, both.nrow);
  snprintf(path, sizeof path, "%s/fig3.png", dir);
  rc = write_figure(path, &both, &err);
  if (rc == TTB_ENOGNUPLOT) {
    fprintf(stderr, "warning: %s\n", err.msg);
    rc = 0;
  } else if (rc == 0) {
    printf("wrote %s\n", path);
  } else {
    goto done;
  }
  print_table(&both, d_half, d_dopri, wall);
done:
  if (rc) fprintf(stderr, "three_mass_fig3: %s\n", err.msg);
  ttb_recorder_free(&paper);
  ttb_recorder_free(&fine);
  ttb_recorder_free(&half);
  ttb_recorder_free(&dopri);
  ttb_history_free(&both);
  ttb_instance_free(pb.in);
  return rc ? 1 : 0;
}
