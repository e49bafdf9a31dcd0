/*
 * sub_test_util.h: what the substructure tests (test_substructure.c,
 * test_track2.c) share: a substructure built or refused, its assembled work
 * array, a block as a dense matrix, the static solution by a dense LU, a DOF
 * by name, a reproducible random number, the mass a deck's supports hold,
 * the dampers-alone check of C.
 * Include after test_util.h (the checks count there).
 */
#ifndef SUB_TEST_UTIL_H
#define SUB_TEST_UTIL_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_dense.h"
#include "ttb_substructure.h"

static ttb_sub *make(const ttb_sub_spec *s) {
  ttb_error err;
  ttb_sub *sub = ttb_sub_new(s, &err);
  if (!sub) fprintf(stderr, "ttb_sub_new: %s\n", err.msg);
  CHECK(sub != NULL);
  return sub;
}

/* The assembled work array of sub (NULL when refused). */
static double *assemble(const ttb_sub *sub, const ttb_sub_props *pr) {
  double *w = malloc(sizeof *w * (size_t)ttb_sub_nwork(sub));
  int rc = ttb_sub_assemble(sub, pr, w);
  CHECK_INT(rc, 0);
  if (rc) free(w), w = NULL;
  return w;
}

/* The dense n x n (column-major) block b of w, colmax its column scales. */
static double *dense(const ttb_sub *sub, const double *w, ttb_sub_block b, double *colmax) {
  const int n = ttb_sub_ndof(sub);
  double *a = malloc(sizeof *a * (size_t)n * (size_t)n), *cm = colmax;
  if (!cm) cm = malloc(sizeof *cm * (size_t)n);
  ttb_csc_to_dense(ttb_sub_pattern(sub), w + ttb_sub_w_offset(sub, b), a, cm);
  if (!colmax) free(cm);
  return a;
}

/* u = the static solution of sub under the forces r (K u = f_g + r), by
   ttb_sub_static's residual at u = 0 and a dense LU; the residual at u is
   then checked to vanish. */
static double *static_solution(const ttb_sub *sub, const double *w, const double *r) {
  const int n = ttb_sub_ndof(sub);
  double *colmax = malloc(sizeof *colmax * (size_t)n), *u = calloc((size_t)n, sizeof *u);
  double *g = malloc(sizeof *g * (size_t)n), *K = dense(sub, w, TTB_SUB_K, colmax), gmax = 0;
  int *piv = malloc(sizeof *piv * (size_t)n), i;
  ttb_sub_static(sub, w, u, r, g);
  for (i = 0; i < n; i++) u[i] = -g[i], gmax = fmax(gmax, fabs(g[i]));
  CHECK_INT(ttb_lu_factor(n, K, piv, colmax, 1e-14), -1);
  ttb_lu_solve(n, K, piv, u);
  ttb_sub_static(sub, w, u, r, g);
  for (i = 0; i < n; i++) CHECK(fabs(g[i]) <= 1e-7 * gmax);
  free(colmax), free(g), free(K), free(piv);
  return u;
}

/* The DOF named `name`, -1 if none. */
static int dof_named(const ttb_sub *sub, const char *name) {
  char buf[64];
  int i;
  for (i = 0; i < ttb_sub_ndof(sub); i++)
    if (!strcmp(ttb_sub_dof_name(sub, i, buf, sizeof buf), name)) return i;
  return -1;
}

static double lcg(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return (*state >> 8) / 16777216.0;
}

/* The mass deck d's supports hold: half of each element beside them. */
static double held_deck_mass(const ttb_sub_deck *d, double mu, double l_s, double offset) {
  double sup[TTB_SUB_MAX_INNER + 2], held = 0;
  int i, ns = d->ninner + 2;
  sup[0] = d->from, sup[ns - 1] = d->to;
  for (i = 0; i < d->ninner; i++) sup[i + 1] = d->inner[i];
  for (i = 0; i < ns; i++) {
    /* the nearest sleepers: below and above the support */
    double below = offset + floor((sup[i] - offset) / l_s) * l_s, above = below + l_s;
    if (i > 0) held += mu * (sup[i] - fmax(below, sup[i - 1])) / 2;
    if (i < ns - 1) held += mu * (fmin(above, sup[i + 1]) - sup[i]) / 2;
  }
  return held;
}

/* The dampers alone, each tau times its spring (no bending, no Rayleigh
   damping on the rail or the first ndeck decks of pr): C = tau K entry by
   entry, to rounding. */
static void check_dampers_alone(const ttb_sub *sub, ttb_sub_props pr, int ndeck, double tau) {
  const ttb_sparsity *sp = ttb_sub_pattern(sub);
  double *w, worst = 0;
  int k, p;
  pr.EI = 0, pr.a = pr.b = 0;
  pr.c_p = tau * pr.k_p, pr.c_b = tau * pr.k_b, pr.c_f = tau * pr.k_f, pr.c_w = tau * pr.k_w;
  for (k = 0; k < ndeck; k++) {
    pr.deck[k].EI = 0, pr.deck[k].a = pr.deck[k].b = 0;
    pr.deck[k].c_d = tau * pr.deck[k].k_d;
  }
  if (!(w = assemble(sub, &pr))) return;
  for (p = 0; p < sp->colind[ttb_sub_ndof(sub)]; p++) {
    const double K = w[ttb_sub_w_offset(sub, TTB_SUB_K) + p];
    const double C = w[ttb_sub_w_offset(sub, TTB_SUB_C) + p];
    worst = fmax(worst, fabs(C - tau * K) / (tau * fabs(K) + 1e-300));
  }
  fprintf(stderr, "dampers: C = tau K entrywise to %.2e relative\n", worst);
  CHECK(worst < 1e-14);
  free(w);
}

static void refused(const ttb_sub_spec *s, const char *message) {
  ttb_error err;
  ttb_sub *sub;
  memset(&err, 0, sizeof err);
  sub = ttb_sub_new(s, &err);
  CHECK(sub == NULL);
  CHECK_INT(err.status, TTB_EINVAL);
  CHECK_CONTAINS(err.msg, message);
  ttb_sub_free(sub);
}

#endif
