/*
 * ttb_events.c: locating the zero crossings of event functions inside a
 * step, on the stepper's interpolant g(tau), by the Illinois variant of
 * regula falsi (as CVODE's root finder): the secant point of the bracket
 * [a, b] (g(a), g(b) on either side of the switch between g > 0 and
 * g <= 0), with the value kept at the end that stays twice in a row halved,
 * which makes the convergence superlinear where plain regula falsi would
 * creep from one side; the bracket shrinks below tol in a few evaluations.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_stepper.h"

#define MAX_ITER 200

static int positive(double g) { return g > 0.0; }

int ttb_crossings_init(ttb_crossings *c, const ttb_events *ev, double t0, double t_end,
                       const double *x0, const double *xdot0, ttb_error *err) {
  memset(c, 0, sizeof *c);
  if (!ev || ev->n <= 0) return 0;
  c->ev = ev;
  c->tol = ev->tol > 0.0 ? ev->tol : 1e-10 * (t_end - t0);
  c->g0 = malloc(sizeof(double) * 4 * (size_t)ev->n);
  c->order = malloc(sizeof(int) * (size_t)ev->n);
  if (!c->g0 || !c->order) {
    ttb_crossings_free(c);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for %d event functions", ev->n);
  }
  c->g1 = c->g0 + ev->n;
  c->g = c->g1 + ev->n;
  c->when = c->g + ev->n;
  return ev->eval(ev->ctx, t0, x0, xdot0, c->g0, err);
}

void ttb_crossings_free(ttb_crossings *c) {
  free(c->g0);
  free(c->order);
  memset(c, 0, sizeof *c);
}

/* The crossing of function i in [a, b], ga = g_i(a) and gb = g_i(b) on
   either side: when[i] = the end of the final bracket past the switch. */
static int locate(ttb_crossings *c, int i, double a, double b, double ga, double gb,
                  ttb_crossing_at at, void *ctx, ttb_error *err) {
  int side = 0, iter, rc;
  for (iter = 0; iter < MAX_ITER && b - a > c->tol; iter++) {
    double m = b - gb * (b - a) / (gb - ga), gm;
    if (!(m > a && m < b)) m = 0.5 * (a + b); /* flat or rounded: bisect */
    if ((rc = at(ctx, m, c->g, err))) return rc;
    gm = c->g[i];
    if (positive(gm) == positive(gb)) {
      b = m, gb = gm;
      if (side == 1) ga *= 0.5;
      side = 1;
    } else {
      a = m, ga = gm;
      if (side == -1) gb *= 0.5;
      side = -1;
    }
  }
  c->when[i] = b;
  return 0;
}

int ttb_crossings_step(ttb_crossings *c, double t0, double t1, const double *x1,
                       const double *xdot1, ttb_crossing_at at, void *ctx, int *changed,
                       double *t_past, ttb_error *err) {
  int i, rc;
  *changed = 0;
  *t_past = t1;
  if (!c->ev) return 0;
  if ((rc = c->ev->eval(c->ev->ctx, t1, x1, xdot1, c->g1, err))) return rc;
  for (i = 0; i < c->ev->n; i++) {
    c->when[i] = NAN;
    if (positive(c->g0[i]) == positive(c->g1[i])) continue;
    if ((rc = locate(c, i, t0, t1, c->g0[i], c->g1[i], at, ctx, err))) return rc;
    c->order[(*changed)++] = i;
    if (c->when[i] < *t_past) *t_past = c->when[i];
  }
  return 0;
}

int ttb_crossings_report(ttb_crossings *c, ttb_error *err) {
  int i, j, n = 0, rc;
  if (!c->ev) return 0;
  for (i = 0; i < c->ev->n; i++) /* the crossed ones by time (a few: insertion) */
    if (positive(c->g0[i]) != positive(c->g1[i])) {
      double ti = isnan(c->when[i]) ? INFINITY : c->when[i];
      for (j = n++; j > 0 && (isnan(c->when[c->order[j - 1]]) ? INFINITY
                                                               : c->when[c->order[j - 1]]) > ti;
           j--)
        c->order[j] = c->order[j - 1];
      c->order[j] = i;
    }
  for (j = 0; j < n; j++) {
    i = c->order[j];
    if ((rc = c->ev->crossed(c->ev->ctx, i, c->when[i], positive(c->g1[i]) ? 1 : -1, err)))
      return rc;
  }
  memcpy(c->g0, c->g1, sizeof(double) * (size_t)c->ev->n);
  return 0;
}
