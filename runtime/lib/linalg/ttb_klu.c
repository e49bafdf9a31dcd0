/*
 * ttb_klu.c: sparse LU by KLU with a pivot test (ttb_klu.h). After a
 * factorisation, pivot k of the scaled matrix R^-1 A fails when
 *
 *     |U_kk| <= rtol max_i |A_ij| / R_i,    j = Q_k,
 *
 * the test of the dense LU (ttb_dense.h) on the column's own scale. A failed
 * klu_refactor (the old pivot sequence) is redone by klu_factor before the
 * matrix counts as singular. KLU keeps the row scales in pivot order
 * (Rs_k the scale of row P_k): the test reads row i's as Rs[Pinv_i] (it read
 * Rs[i] before, another row's scale).
 *
 * The solves run on a copy of L and U without their exact zeros (pack(),
 * after each factorisation, when KLU's BTF found one block; klu_solve
 * otherwise): a fixed pattern that is the union over a run's states (a
 * moving wheel's rows against every rail DOF, ttb_subsys.c) leaves a third
 * to a half of the factors' entries zero at any one state (models/fe_coach:
 * 15 600 entries each in L and U, 8 800 of them nonzero), and the
 * triangular solves, the Newmark steppers' inner loop, skip them. The
 * arithmetic is KLU's, column by column; 1 / U_kk and 1 / Rs_k are
 * multiplied in (rounding, not algorithm, differences). The copy reads
 * KLU's own storage of the factors (klu_numeric's LUbx, Lip, Llen: each
 * column's row indices, then its values, klu_internal.h's GET_POINTER),
 * checked once, at the first factorisation, against klu_extract's copy;
 * klu_extract packs them if the two ever differ (another KLU's layout).
 */
#include "ttb_klu.h"

#include <klu.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_status.h"

struct ttb_klu {
  int n;
  const int *colptr, *row;
  klu_common common;
  klu_symbolic *sym;
  klu_numeric *num;
  /* the factors' nonzeros, for the solve (packed: valid when packed_ok) */
  int packed_ok, cap_l, cap_u, direct; /* direct: 1 read KLU's storage, -1 klu_extract, 0 unknown */
  int *lp, *li, *up, *ui, *p, *q, *xp, *xi; /* xp, xi: klu_extract's, before dropping */
  double *lx, *ux, *rinv, *uinv, *x, *xx;
};

/* Grows *a to hold n elements of size sz. */
static int grow(void *a, size_t n, size_t sz) {
  void *b = realloc(*(void **)a, n * sz + sz);
  if (!b) return -1;
  *(void **)a = b;
  return 0;
}

/* Packs from klu_extract's copy (L with its unit diagonal, U with its
   diagonal): -1 when it fails. */
static int pack_extract(ttb_klu *s) {
  const int n = s->n;
  int k, p, at;
  /* L (unit diagonal included by klu_extract) into xp/xi/xx, then packed */
  if (!klu_extract(s->num, s->sym, s->xp, s->xi, s->xx, NULL, NULL, NULL, NULL, NULL, NULL, s->p,
                   s->q, s->rinv, NULL, &s->common))
    return -1;
  for (k = 0, at = 0; k < n; k++) {
    s->lp[k] = at;
    for (p = s->xp[k]; p < s->xp[k + 1]; p++)
      if (s->xi[p] != k && s->xx[p] != 0.0) s->li[at] = s->xi[p], s->lx[at++] = s->xx[p];
  }
  s->lp[n] = at;
  if (!klu_extract(s->num, s->sym, NULL, NULL, NULL, s->xp, s->xi, s->xx, NULL, NULL, NULL, NULL,
                   NULL, NULL, NULL, &s->common))
    return -1;
  for (k = 0, at = 0; k < n; k++) {
    s->up[k] = at;
    s->uinv[k] = 0.0;
    for (p = s->xp[k]; p < s->xp[k + 1]; p++)
      if (s->xi[p] == k) s->uinv[k] = 1.0 / s->xx[p];
      else if (s->xx[p] != 0.0) s->ui[at] = s->xi[p], s->ux[at++] = s->xx[p];
  }
  s->up[n] = at;
  return 0;
}

/* Packs from KLU's own storage of a single block (klu_internal.h's
   GET_POINTER: column k's Llen_k row indices, then its values, from
   LUbx[0] + Lip_k in doubles; the same for U; U's diagonal apart). */
static void pack_direct(const ttb_klu *s, int *lp, int *li, double *lx, int *up, int *ui,
                        double *ux, double *uinv) {
  const klu_numeric *num = s->num;
  const double *lu = num->LUbx[0], *ud = num->Udiag;
  int k, p, at;
  for (k = 0, at = 0; k < s->n; k++) {
    const int len = num->Llen[k], *ri = (const int *)(lu + num->Lip[k]);
    const double *v = lu + num->Lip[k] + (len * sizeof(int) + sizeof(double) - 1) / sizeof(double);
    lp[k] = at;
    for (p = 0; p < len; p++) /* branch-free: the zeros are overwritten */
      li[at] = ri[p], lx[at] = v[p], at += v[p] != 0.0;
  }
  lp[s->n] = at;
  for (k = 0, at = 0; k < s->n; k++) {
    const int len = num->Ulen[k], *ri = (const int *)(lu + num->Uip[k]);
    const double *v = lu + num->Uip[k] + (len * sizeof(int) + sizeof(double) - 1) / sizeof(double);
    up[k] = at;
    uinv[k] = 1.0 / ud[k];
    for (p = 0; p < len; p++)
      ui[at] = ri[p], ux[at] = v[p], at += v[p] != 0.0;
  }
  up[s->n] = at;
}

/* L and U of the last factorisation without their exact zeros, in
   compressed columns (L strictly lower, U strictly upper, 1 / the pivots
   apart), for ttb_klu_solve. A matrix of a fixed pattern has many: the
   pattern is the union over all states (a moving contact's rows against
   every DOF it may reach), its values at one state mostly zero there, and
   so are their entries of L and U. Only for a single block (KLU's BTF
   found the matrix irreducible); else klu_solve. */
static void pack(ttb_klu *s) {
  const int n = s->n, lnz = (int)s->num->lnz, unz = (int)s->num->unz;
  int k;
  s->packed_ok = 0;
  if (s->sym->nblocks != 1 || n < 2 || !s->num->LUbx || !s->num->LUbx[0])
    return; /* (a 1 x 1 block is a singleton: only its Udiag is stored) */
  if (!s->lp) {
    if (grow(&s->lp, (size_t)n + 1, sizeof(int)) || grow(&s->up, (size_t)n + 1, sizeof(int)) ||
        grow(&s->p, (size_t)n, sizeof(int)) || grow(&s->q, (size_t)n, sizeof(int)) ||
        grow(&s->xp, (size_t)n + 1, sizeof(int)) || grow(&s->rinv, (size_t)n, sizeof(double)) ||
        grow(&s->uinv, (size_t)n, sizeof(double)) || grow(&s->x, (size_t)n, sizeof(double)))
      return;
  }
  if (lnz > s->cap_l || unz > s->cap_u) {
    int c = lnz > unz ? lnz : unz;
    if (grow(&s->li, (size_t)lnz, sizeof(int)) || grow(&s->lx, (size_t)lnz, sizeof(double)) ||
        grow(&s->ui, (size_t)unz, sizeof(int)) || grow(&s->ux, (size_t)unz, sizeof(double)) ||
        grow(&s->xi, (size_t)c, sizeof(int)) || grow(&s->xx, (size_t)c, sizeof(double)))
      return;
    s->cap_l = lnz, s->cap_u = unz;
  }
  if (s->direct == 1) {
    pack_direct(s, s->lp, s->li, s->lx, s->up, s->ui, s->ux, s->uinv);
    memcpy(s->p, s->num->Pnum, sizeof(int) * (size_t)n);
    memcpy(s->q, s->sym->Q, sizeof(int) * (size_t)n);
  } else if (pack_extract(s))
    return;
  for (k = 0; k < n; k++) s->rinv[k] = s->num->Rs ? 1.0 / s->num->Rs[k] : 1.0; /* row P_k's */
  if (!s->direct) { /* the first time: the direct reading checked against klu_extract */
    int *i2 = malloc(sizeof(int) * ((size_t)2 * n + 2 + (size_t)lnz + (size_t)unz));
    double *x2 = malloc(sizeof(double) * ((size_t)n + (size_t)lnz + (size_t)unz));
    s->direct = -1;
    if (i2 && x2) {
      int *lp = i2, *up = lp + n + 1, *li = up + n + 1, *ui = li + lnz;
      double *uinv = x2, *lx = uinv + n, *ux = lx + lnz;
      pack_direct(s, lp, li, lx, up, ui, ux, uinv);
      if (!memcmp(lp, s->lp, sizeof(int) * (size_t)(n + 1)) &&
          !memcmp(up, s->up, sizeof(int) * (size_t)(n + 1)) &&
          !memcmp(li, s->li, sizeof(int) * (size_t)s->lp[n]) &&
          !memcmp(ui, s->ui, sizeof(int) * (size_t)s->up[n]) &&
          !memcmp(lx, s->lx, sizeof(double) * (size_t)s->lp[n]) &&
          !memcmp(ux, s->ux, sizeof(double) * (size_t)s->up[n]) &&
          !memcmp(uinv, s->uinv, sizeof(double) * (size_t)n) &&
          !memcmp(s->p, s->num->Pnum, sizeof(int) * (size_t)n) &&
          !memcmp(s->q, s->sym->Q, sizeof(int) * (size_t)n))
        s->direct = 1;
    }
    free(i2);
    free(x2);
  }
  s->packed_ok = 1;
}

int ttb_klu_analyze(ttb_klu **k, int n, const int *colptr, const int *row) {
  ttb_klu *s = calloc(1, sizeof *s);
  *k = NULL;
  if (!s) return TTB_ENOMEM;
  klu_defaults(&s->common);
  s->n = n;
  s->colptr = colptr;
  s->row = row;
  s->sym = klu_analyze(n, (int *)colptr, (int *)row, &s->common);
  if (!s->sym) {
    int rc = s->common.status == KLU_OUT_OF_MEMORY ? TTB_ENOMEM : TTB_EINVAL;
    free(s);
    return rc;
  }
  *k = s;
  return 0;
}

/* The first pivot (in elimination order) that fails the test: its column of
   A, or -1. */
static int failed_pivot(const ttb_klu *s, const double *a, double rtol) {
  const double *u = s->num->Udiag, *rs = s->num->Rs; /* rs in pivot order: row i's is rs[Pinv_i] */
  const int *pinv = s->num->Pinv;
  int k, p;
  for (k = 0; k < s->n; k++) {
    int j = s->sym->Q[k];
    double big = 0.0;
    for (p = s->colptr[j]; p < s->colptr[j + 1]; p++) {
      double v = fabs(a[p]) / (rs ? rs[pinv[s->row[p]]] : 1.0);
      if (v > big) big = v;
    }
    if (!(fabs(u[k]) > rtol * big) || u[k] == 0.0) return j;
  }
  return -1;
}

/* A fresh factorisation with its own pivoting. */
static int factor_fresh(ttb_klu *s, const double *a, double rtol, int *singular_col) {
  if (s->num) klu_free_numeric(&s->num, &s->common);
  s->num = klu_factor((int *)s->colptr, (int *)s->row, (double *)a, s->sym, &s->common);
  if (s->common.status == KLU_SINGULAR) { /* an exact zero pivot: KLU halts there */
    *singular_col = s->common.singular_col;
    if (s->num) klu_free_numeric(&s->num, &s->common);
    return TTB_ESINGULAR;
  }
  if (!s->num) return s->common.status == KLU_OUT_OF_MEMORY ? TTB_ENOMEM : TTB_EINVAL;
  if ((*singular_col = failed_pivot(s, a, rtol)) >= 0) return TTB_ESINGULAR;
  return 0;
}

int ttb_klu_factor(ttb_klu *k, const double *a, double rtol, int *singular_col) {
  *singular_col = -1;
  if (k->num && klu_refactor((int *)k->colptr, (int *)k->row, (double *)a, k->sym, k->num,
                             &k->common) &&
      k->common.status == KLU_OK && failed_pivot(k, a, rtol) < 0) {
    pack(k);
    return 0;
  }
  k->packed_ok = 0;
  int rc = factor_fresh(k, a, rtol, singular_col);
  if (!rc) pack(k);
  return rc;
}

/* b := Q U^-1 L^-1 P R^-1 b on the packed factors. */
static void solve_packed(const ttb_klu *s, double *b) {
  const int n = s->n;
  const int *lp = s->lp, *li = s->li, *up = s->up, *ui = s->ui;
  const double *lx = s->lx, *ux = s->ux;
  double *x = s->x;
  int k, p;
  for (k = 0; k < n; k++) x[k] = b[s->p[k]] * s->rinv[k];
  for (k = 0; k < n; k++) {
    double xk = x[k];
    if (xk != 0.0)
      for (p = lp[k]; p < lp[k + 1]; p++) x[li[p]] -= lx[p] * xk;
  }
  for (k = n - 1; k >= 0; k--) {
    double xk = x[k] *= s->uinv[k];
    if (xk != 0.0)
      for (p = up[k]; p < up[k + 1]; p++) x[ui[p]] -= ux[p] * xk;
  }
  for (k = 0; k < n; k++) b[s->q[k]] = x[k];
}

void ttb_klu_solve(ttb_klu *k, double *b) {
  if (k->packed_ok) solve_packed(k, b);
  else klu_solve(k->sym, k->num, k->n, 1, b, &k->common);
}

void ttb_klu_free(ttb_klu *k) {
  if (!k) return;
  if (k->num) klu_free_numeric(&k->num, &k->common);
  klu_free_symbolic(&k->sym, &k->common);
  free(k->lp), free(k->li), free(k->up), free(k->ui), free(k->p), free(k->q), free(k->xp);
  free(k->xi), free(k->lx), free(k->ux), free(k->rinv), free(k->uinv), free(k->x), free(k->xx);
  free(k);
}
