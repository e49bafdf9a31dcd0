/*
 * ttb_static.c: Newton iteration for the static equilibrium g(t, q) = 0,
 *
 *     K(q_k) dq = g(q_k),  q_{k+1} = q_k - dq,  K = dg/dq,
 *
 * from the model's static_residual (g and K's values in stiff_sparsity
 * order), until |dq|_inf <= step_tol (1 + |q|_inf) and |g|_inf <= res_tol
 * (1 + |g(q_0)|_inf) or below the residual's own rounding (rounding_level). K is
 * factorised dense (LU with partial pivoting) below
 * sparse_min coordinates and by KLU over its pattern from there on
 * (ttb_klu.h, the pattern analysed once); both refuse a pivot |U_kk| <=
 * 1e-12 of its column's largest entry (KLU: of the row-scaled matrix), and
 * name that column's coordinate: no restoring force, or one that depends on
 * the coordinates before it.
 */
#include "ttb_static.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_dense.h"
#include "ttb_klu.h"

#define PIVOT_RTOL 1e-12

void ttb_static_defaults(ttb_static_opts *o) {
  o->max_iter = 50;
  o->step_tol = 1e-10;
  o->res_tol = 1e-10;
  o->sparse_min = TTB_STATIC_SPARSE_MIN;
}

static double norm_inf(int n, const double *v, int *where) {
  double big = 0.0;
  int i;
  if (where) *where = 0;
  for (i = 0; i < n; i++)
    if (!(fabs(v[i]) <= big)) {
      big = fabs(v[i]);
      if (where) *where = i;
    }
  return big;
}

static int residual(const ttb_model *m, const double *p, const double *w, double t,
                    const double *q, double *g, double *kv, ttb_error *err) {
  int rc = m->static_residual(t, q, p, w, g, kv);
  if (rc)
    return ttb_fail(err, TTB_EMODEL,
                    "model %s: static_residual failed with code %d at t = %g s", m->name, rc, t);
  return 0;
}

/* K's factorisation: dense (a, piv, colmax) or sparse (klu). */
typedef struct stiffness {
  const ttb_sparsity *sp;
  ttb_klu *klu;
  double *a, *colmax;
  int *piv;
} stiffness;

static int stiffness_init(stiffness *k, const ttb_model *m, int sparse, ttb_error *err) {
  const int n = m->nq;
  int rc;
  memset(k, 0, sizeof *k);
  k->sp = m->stiff_sparsity;
  if (sparse) {
    if ((rc = ttb_klu_analyze(&k->klu, n, k->sp->colind, k->sp->row)))
      return ttb_fail(err, rc, "model %s: static equilibrium: the sparse LU (KLU) refuses the "
                      "stiffness pattern (%d x %d, %d entries)%s", m->name, n, n,
                      k->sp->colind[n], rc == TTB_ENOMEM ? ": out of memory" : "");
    return 0;
  }
  k->a = malloc(sizeof(double) * ((size_t)n * (size_t)n + (size_t)n));
  k->piv = malloc(sizeof(int) * (size_t)n);
  if (!k->a || !k->piv)
    return ttb_fail(err, TTB_ENOMEM, "out of memory for a %d x %d stiffness matrix", n, n);
  k->colmax = k->a + (size_t)n * n;
  return 0;
}

static void stiffness_free(stiffness *k) {
  ttb_klu_free(k->klu);
  free(k->a);
  free(k->piv);
}

/* K from its values kv, factorised: the coordinate without a usable pivot,
   or -1; TTB_ENOMEM and TTB_EINVAL (KLU) as *rc. */
static int stiffness_factor(stiffness *k, const double *kv, int *rc) {
  int col = -1;
  *rc = 0;
  if (k->klu) {
    *rc = ttb_klu_factor(k->klu, kv, PIVOT_RTOL, &col);
    if (*rc == TTB_ESINGULAR) *rc = 0;
    return *rc ? -1 : col;
  }
  ttb_csc_to_dense(k->sp, kv, k->a, k->colmax);
  return ttb_lu_factor(k->sp->nrow, k->a, k->piv, k->colmax, PIVOT_RTOL);
}

static void stiffness_solve(stiffness *k, double *b) {
  if (k->klu) ttb_klu_solve(k->klu, b);
  else ttb_lu_solve(k->sp->nrow, k->a, k->piv, b);
}

/* The residual's own rounding at q: 1000 eps max_i sum_j |K_ij q_j|, the
   error of the largest sum a row of K q adds up (a stiff finite-element
   substructure, entries of 1e11 N/m times displacements of 1e-2 m, cannot
   balance its forces closer than some 1e-4 N). */
static double rounding_level(const ttb_sparsity *sp, const double *kv, const double *q) {
  int n = sp->ncol;
  double *row = calloc((size_t)n, sizeof *row), big = 0.0;
  if (!row) return 0.0;
  for (int j = 0; j < n; j++)
    for (int e = sp->colind[j]; e < sp->colind[j + 1]; e++) row[sp->row[e]] += fabs(kv[e] * q[j]);
  for (int i = 0; i < n; i++)
    if (row[i] > big) big = row[i];
  free(row);
  return 1e3 * DBL_EPSILON * big;
}

int ttb_static_solve(const ttb_model *m, const double *p, const double *w, double t, double *q,
                     const ttb_static_opts *o, int *iterations, ttb_error *err) {
  const int n = m->nq;
  const ttb_sparsity *sp = m->stiff_sparsity;
  ttb_static_opts def;
  stiffness k;
  double *g, *kv, g0 = 0.0, dqn = HUGE_VAL, gn = HUGE_VAL;
  int it, i, rc = 0, where;

  if (!o) ttb_static_defaults(&def), o = &def;
  if (!m->static_residual || !sp)
    return ttb_fail(err, TTB_EINVAL, "model %s has no static residual; start from rest",
                    m->name);
  if (sp->nrow != n || sp->ncol != n)
    return ttb_fail(err, TTB_EINVAL, "model %s: stiffness pattern is %d x %d, expected %d x %d",
                    m->name, sp->nrow, sp->ncol, n, n);
  g = malloc(sizeof(double) * ((size_t)n + (size_t)sp->colind[n]));
  if (!g) return ttb_fail(err, TTB_ENOMEM, "out of memory for a %d x %d stiffness matrix", n, n);
  kv = g + n;
  if ((rc = stiffness_init(&k, m, n >= (o->sparse_min > 0 ? o->sparse_min
                                                         : TTB_STATIC_SPARSE_MIN), err)))
    goto done;

  for (it = 0;; it++) {
    if ((rc = residual(m, p, w, t, q, g, kv, err))) break;
    gn = norm_inf(n, g, &where);
    if (it == 0) g0 = gn;
    if (dqn <= o->step_tol * (1.0 + norm_inf(n, q, NULL)) &&
        (gn <= o->res_tol * (1.0 + g0) || gn <= rounding_level(sp, kv, q)))
      break;
    if (it == o->max_iter || !(gn <= HUGE_VAL)) {
      rc = ttb_fail(err, TTB_ENOCONV,
                    "model %s: static equilibrium not found in %d Newton iterations: largest "
                    "residual %g at coordinate %s (last step %g)",
                    m->name, it, gn, m->coord_names[where], dqn);
      break;
    }
    where = stiffness_factor(&k, kv, &rc);
    if (rc) {
      rc = ttb_fail(err, rc, "model %s: static equilibrium: the sparse LU (KLU) of the "
                    "stiffness matrix failed%s", m->name,
                    rc == TTB_ENOMEM ? ": out of memory" : "");
      break;
    }
    if (where >= 0) {
      rc = ttb_fail(err, TTB_ESINGULAR,
                    "model %s: static equilibrium: stiffness matrix K = dg/dq is singular at "
                    "coordinate %s (no restoring force, or one that depends on the coordinates "
                    "before it); start from rest (--from-rest) or restrain it",
                    m->name, where < n ? m->coord_names[where] : "unknown");
      break;
    }
    stiffness_solve(&k, g); /* g := K^-1 g = dq */
    for (i = 0; i < n; i++) q[i] -= g[i];
    dqn = norm_inf(n, g, NULL);
  }
  if (iterations) *iterations = it;
done:
  stiffness_free(&k);
  free(g);
  return rc;
}

int ttb_static_solve_columns(const ttb_model *m, const double *p, const double *w, double t,
                             const double *q, int nb, double *B, ttb_error *err) {
  const int n = m->nq;
  const ttb_sparsity *sp = m->stiff_sparsity;
  stiffness k;
  double *kv = malloc(sizeof(double) * ((size_t)sp->colind[n] + 1));
  int rc, where;
  if (!kv) return ttb_fail(err, TTB_ENOMEM, "out of memory for a %d x %d stiffness matrix", n, n);
  if (!(rc = stiffness_init(&k, m, n >= TTB_STATIC_SPARSE_MIN, err)) &&
      !(rc = residual(m, p, w, t, q, NULL, kv, err))) {
    where = stiffness_factor(&k, kv, &rc);
    if (rc)
      rc = ttb_fail(err, rc, "model %s: the sparse LU (KLU) of the stiffness matrix failed%s",
                    m->name, rc == TTB_ENOMEM ? ": out of memory" : "");
    else if (where >= 0)
      rc = ttb_fail(err, TTB_ESINGULAR,
                    "model %s: stiffness matrix K = dg/dq is singular at coordinate %s", m->name,
                    where < n ? m->coord_names[where] : "unknown");
    for (int c = 0; c < nb && !rc; c++) stiffness_solve(&k, B + (size_t)c * (size_t)n);
  }
  stiffness_free(&k);
  free(kv);
  return rc;
}

int ttb_initial_state(const ttb_model *m, const double *p, const double *w, double t0,
                      double *x0, ttb_error *err) {
  memset(x0, 0, sizeof(double) * (size_t)m->nx);
  return ttb_static_solve(m, p, w, t0, x0, NULL, NULL, err);
}
