/*
 * ttb_klu.c: sparse LU by KLU with a pivot test (ttb_klu.h). After a
 * factorisation, pivot k of the scaled matrix R^-1 A fails when
 *
 *     |U_kk| <= rtol max_i |A_ij| / R_i,    j = Q_k,
 *
 * the test of the dense LU (ttb_dense.h) on the column's own scale. A failed
 * klu_refactor (the old pivot sequence) is redone by klu_factor before the
 * matrix counts as singular.
 */
#include "ttb_klu.h"

#include <klu.h>
#include <math.h>
#include <stdlib.h>

#include "ttb_status.h"

struct ttb_klu {
  int n;
  const int *colptr, *row;
  klu_common common;
  klu_symbolic *sym;
  klu_numeric *num;
};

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
  const double *u = s->num->Udiag, *rs = s->num->Rs;
  int k, p;
  for (k = 0; k < s->n; k++) {
    int j = s->sym->Q[k];
    double big = 0.0;
    for (p = s->colptr[j]; p < s->colptr[j + 1]; p++) {
      double v = fabs(a[p]) / (rs ? rs[s->row[p]] : 1.0);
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
      k->common.status == KLU_OK && failed_pivot(k, a, rtol) < 0)
    return 0;
  return factor_fresh(k, a, rtol, singular_col);
}

void ttb_klu_solve(ttb_klu *k, double *b) {
  klu_solve(k->sym, k->num, k->n, 1, b, &k->common);
}

void ttb_klu_free(ttb_klu *k) {
  if (!k) return;
  if (k->num) klu_free_numeric(&k->num, &k->common);
  klu_free_symbolic(&k->sym, &k->common);
  free(k);
}
