/*
 * bench_implicit: the implicit methods (bdf; newmark and hht, fixed step)
 * against RK4 and DOPRI5 at equal accuracy, on the paper model and on
 * stiffer variants of it. Prints figures, asserts nothing.
 *
 * Accuracy: the peaks max_t |y| of the car body (car_disp, car_acc) and of
 * both bridge midspans (midspan_right, midspan_left), sampled every 1 ms,
 * within 0.1 % of the reference's: RK4 at a step far below the others' (the
 * case's ref_dt), on the same output times. Each method's knob runs from
 * cheap to expensive (RK4, newmark, hht: the step; DOPRI5 and bdf: rtol,
 * with atol = rtol x 1e-3 m or m/s); the first setting meeting the accuracy
 * is the one reported, with its steps, right-hand sides, Jacobians,
 * factorisations of the Newton matrix and wall time (best of three runs,
 * integration and outputs only). Settings that fail are skipped.
 *
 * Cases: ttbi at its defaults (v = 0.1 v_cr, 13.8 s) and at v = v_cr
 * (1.4 s); ttbi with the Hertz contact 100 and 1000 times stiffer (towards
 * the rigid contact of ttbi_rigid); and trains over the paper's track and
 * bridge (models/ttbi_train.lua with its arguments CARS and MODES,
 * bench_train.h, generated and cached on first use): one car with 16 sine
 * modes per track layer (the paper's system with more modes, 304 states),
 * the shipped 3 cars with 4 modes, and 8 cars with 16 modes (640 states) at
 * the defaults and with a 100 and 1000 times stiffer contact. The train's
 * peaks are those of the first car body and of both midspans.
 *   bench_implicit [case ...]   (default: all; names as printed)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_instance.h"
#include "ttb_integrate.h"
#include "ttb_names.h"
#include "ttb_parallel.h"
#include "ttb_registry.h"
#include "ttb_shipped.h"
#include "bench_train.h"

#ifndef BENCH_SOURCE_MODELS
#define BENCH_SOURCE_MODELS "models"
#endif

#define OUT_DT 1e-3   /* output interval [s] */
#define ACCURACY 1e-3 /* relative, on every peak */
#define REPEATS 3
#define NPEAK 4
#define NMETHOD 5 /* rk4, dopri5 (explicit), bdf, newmark, hht (implicit) */

typedef struct bench_case {
  const char *name, *model; /* a shipped name, or "" for a train of `cars` and `modes` */
  int cars, modes;
  const char *sets[2];      /* overrides, NULL-terminated */
  double ref_dt;            /* RK4 step of the reference */
  const char *car;          /* the car body's outputs: <car>_disp, <car>_acc */
} bench_case;

static const bench_case cases[] = {
    {"ttbi", "ttbi", 0, 0, {NULL}, 1e-5, "car"},
    {"ttbi_vcr", "ttbi", 0, 0, {"v=72.32", NULL}, 1e-5, "car"},
    {"ttbi_kH100", "ttbi", 0, 0, {"k_H=1.3e11", NULL}, 5e-6, "car"},
    {"ttbi_kH1000", "ttbi", 0, 0, {"k_H=1.3e12", NULL}, 2e-6, "car"},
    {"train1x16", "", 1, 16, {NULL}, 1e-5, "car1"},
    {"ttbi_train", "ttbi_train", 0, 0, {NULL}, 1e-5, "car1"},
    {"train8x16", "", 8, 16, {NULL}, 1e-5, "car1"},
    {"train8x16_kH100", "", 8, 16, {"k_H=1.3e11", NULL}, 5e-6, "car1"},
    {"train8x16_kH1000", "", 8, 16, {"k_H=1.3e12", NULL}, 2e-6, "car1"},
};
#define NCASE ((int)(sizeof cases / sizeof cases[0]))

/* The peaks of one run: max |y_k| over the output times (relative outputs
   from their value at t = 0) of the car body and both midspans. */
static char peak_names[NPEAK][64];

typedef struct peaks {
  const ttb_instance *in;
  int col[NPEAK];
  double *y, y0[NPEAK], max[NPEAK];
  long n;
} peaks;

static int on_output(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  peaks *pk = ctx;
  const ttb_model *m = pk->in->model;
  int k, rc;
  if ((rc = m->outputs(t, x, xdot, pk->in->p, pk->in->w, pk->y)))
    return ttb_fail(err, TTB_EMODEL, "outputs failed with code %d", rc);
  for (k = 0; k < NPEAK; k++) {
    double v = pk->y[pk->col[k]];
    if (pk->n == 0) pk->y0[k] = m->output_relative[pk->col[k]] ? v : 0.0;
    pk->max[k] = fmax(pk->max[k], fabs(v - pk->y0[k]));
  }
  pk->n++;
  return 0;
}

typedef struct result {
  int ok;
  double seconds, worst; /* wall time; worst relative peak error */
  ttb_integrate_stats st;
  double max[NPEAK];
} result;

/* One run of o (REPEATS times for the wall time when `timed`). */
static void run(const ttb_instance *in, const ttb_integrate_opts *o, int timed, result *r) {
  ttb_system sys = ttb_instance_system(in);
  ttb_error err;
  peaks pk;
  int k, rep;
  memset(r, 0, sizeof *r);
  memset(&pk, 0, sizeof pk);
  pk.in = in;
  for (k = 0; k < NPEAK; k++) pk.col[k] = ttb_output_index(in->model, peak_names[k]);
  pk.y = malloc(sizeof(double) * (size_t)in->model->ny);
  r->seconds = INFINITY;
  for (rep = 0; rep < (timed ? REPEATS : 1); rep++) {
    double t0 = ttb_now();
    memset(pk.max, 0, sizeof pk.max);
    pk.n = 0;
    if (ttb_integrate(&sys, 0.0, in->x0, in->t_end, o, on_output, &pk, &r->st, &err)) {
      free(pk.y);
      return;
    }
    r->seconds = fmin(r->seconds, ttb_now() - t0);
  }
  memcpy(r->max, pk.max, sizeof r->max);
  r->ok = 1;
  free(pk.y);
}

static double worst_error(const result *r, const result *ref) {
  double w = 0.0;
  int k;
  for (k = 0; k < NPEAK; k++) w = fmax(w, fabs(r->max[k] - ref->max[k]) / ref->max[k]);
  return w;
}

/* The cheapest setting of `method` meeting the accuracy: a fixed-step
   method's steps OUT_DT / d (d = 0.1, 0.2, 0.25, 0.5, 1, 2, 4, 5, 8, 10, ...
   400: the implicit ones' steps may be longer than the output interval),
   DOPRI5's and bdf's rtol 1e-2 .. 1e-9. */
static void cheapest(const ttb_instance *in, const ttb_stepper_type *method, const result *ref,
                     result *best, double *setting) {
  static const double divisors[] = {0.1, 0.2, 0.25, 0.5, 1, 2, 4, 5, 8, 10, 16, 20, 25, 32,
                                    40, 50, 64, 80, 100, 125, 160, 200, 250, 320, 400};
  const int fixed = !ttb_stepper_adaptive(method);
  const int nset = fixed ? (int)(sizeof divisors / sizeof divisors[0]) : 15;
  ttb_integrate_opts o;
  result r;
  int i;
  best->ok = 0;
  for (i = 0; i < nset; i++) {
    ttb_integrate_defaults(&o);
    o.method = method;
    o.out_dt = OUT_DT;
    if (fixed) {
      o.dt = OUT_DT / divisors[i];
    } else {
      o.rtol = pow(10.0, -2.0 - 0.5 * i);
      o.atol = 1e-3 * o.rtol;
    }
    run(in, &o, 0, &r);
    if (!r.ok || worst_error(&r, ref) > ACCURACY) continue;
    run(in, &o, 1, best); /* timed */
    best->worst = worst_error(best, ref);
    *setting = fixed ? o.dt : o.rtol;
    return;
  }
}

static void bench(const bench_case *c) {
  ttb_model_handle h;
  ttb_instance *in = NULL;
  ttb_integrate_opts o;
  ttb_error err;
  result ref, best[NMETHOD];
  const ttb_stepper_type *methods[NMETHOD];
  double setting[NMETHOD], explicit_best = INFINITY;
  ttb_model_arg args[2];
  int i, k, nargs = 0;
  ttb_error_clear(&err);
  methods[0] = ttb_rk4, methods[1] = ttb_dopri5, methods[2] = ttb_bdf;
  methods[3] = ttb_newmark, methods[4] = ttb_hht;
  snprintf(peak_names[0], sizeof peak_names[0], "%s_disp", c->car);
  snprintf(peak_names[1], sizeof peak_names[1], "%s_acc", c->car);
  snprintf(peak_names[2], sizeof peak_names[2], "midspan_right");
  snprintf(peak_names[3], sizeof peak_names[3], "midspan_left");
  if (c->cars > 0) {
    if (bench_train_args(c->cars, c->modes, args, &err)) {
      printf("%s: %s\n", c->name, err.msg);
      return;
    }
    nargs = 2;
  }
  if (ttb_model_open_args(c->cars > 0 ? BENCH_SOURCE_MODELS "/ttbi_train.lua" : c->model, args, nargs,
                          ttb_shipped_models, &h, &err)) {
    printf("%s: %s\n", c->name, err.msg);
    return;
  }
  if (!(in = ttb_instance_new(h.model, &err))) goto done;
  for (i = 0; c->sets[i]; i++)
    if (ttb_instance_assign(in, c->sets[i], &err)) goto done;
  if (ttb_instance_equilibrium(in, 0.0, &err)) goto done;
  ttb_error_clear(&err);
  printf("\n%s: model %s (%d states, Jacobian %d entries)", c->name, h.model->name, h.model->nx,
         h.model->jac_x_sparsity->colind[h.model->nx]);
  for (i = 0; c->sets[i]; i++) printf(" %s", c->sets[i]);
  printf(", t = 0 .. %.4g s; reference RK4 dt %g s\n", in->t_end, c->ref_dt);
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.dt = c->ref_dt;
  o.out_dt = OUT_DT;
  run(in, &o, 0, &ref);
  if (!ref.ok) {
    printf("  the reference failed\n");
    goto done;
  }
  printf("  peaks:");
  for (k = 0; k < NPEAK; k++) printf(" %s %.6g", peak_names[k], ref.max[k]);
  printf("\n  %-7s %-12s %9s %10s %9s %9s %10s %9s\n", "method", "setting", "steps", "rhs",
         "Jacobians", "factoris.", "wall [ms]", "peak err");
  for (i = 0; i < NMETHOD; i++) {
    cheapest(in, methods[i], &ref, &best[i], &setting[i]);
    if (!best[i].ok) {
      printf("  %-7s no setting meets %g\n", ttb_stepper_name(methods[i]), ACCURACY);
      continue;
    }
    printf("  %-7s %-4s %-7.3g %9ld %10ld %9ld %9ld %10.1f %9.1e\n",
           ttb_stepper_name(methods[i]), ttb_stepper_adaptive(methods[i]) ? "rtol" : "dt",
           setting[i], best[i].st.steps,
           best[i].st.nrhs, best[i].st.njac, best[i].st.nsetup, 1e3 * best[i].seconds,
           best[i].worst);
    if (i < 2) explicit_best = fmin(explicit_best, best[i].seconds);
  }
  for (i = 2; i < NMETHOD; i++)
    if (best[i].ok && isfinite(explicit_best))
      printf("  %s against the best explicit method: %.2f times %s\n",
             ttb_stepper_name(methods[i]),
             explicit_best >= best[i].seconds ? explicit_best / best[i].seconds
                                              : best[i].seconds / explicit_best,
             explicit_best >= best[i].seconds ? "faster" : "slower");
done:
  if (err.msg[0]) printf("%s: %s\n", c->name, err.msg);
  ttb_instance_free(in);
  ttb_model_close(&h);
}

int main(int argc, char **argv) {
  int i, j;
  printf("bench_implicit: cheapest setting of each method with every peak within %g of the "
         "reference (outputs every %g s)\n", ACCURACY, OUT_DT);
  for (i = 0; i < NCASE; i++) {
    int wanted = argc < 2;
    for (j = 1; j < argc; j++) wanted = wanted || strcmp(argv[j], cases[i].name) == 0;
    if (wanted) bench(&cases[i]);
  }
  return 0;
}
