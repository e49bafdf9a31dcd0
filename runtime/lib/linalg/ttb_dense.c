/* ttb_dense.c: LU, dense from CSC, and the generalised symmetric eigenproblem
   over LAPACKE. */
#include "ttb_dense.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

/* piv is handed to LAPACK as its lapack_int array */
typedef char lapack_int_is_int[sizeof(lapack_int) == sizeof(int) ? 1 : -1];

int ttb_lu_factor(int n, double *a, int *piv, const double *scale, double rtol) {
  int k;
  if (n == 0) return -1;
  /* the _work forms skip LAPACKE's O(n^2) scan for NaN at every call (newmark
     factorises its capacitance matrix every step and solves with it at every
     iteration, ttb_lowrank.c) */
  LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, n, n, a, n, piv); /* info > 0: an exact zero pivot */
  for (k = 0; k < n; k++) {
    double u = fabs(a[k + (long)k * n]);
    if (!(u > rtol * scale[k]) || u == 0.0) return k;
  }
  return -1;
}

void ttb_lu_solve(int n, const double *lu, const int *piv, double *b) {
  if (n > 0) LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, lu, n, piv, b, n);
}

void ttb_csc_to_dense(const ttb_sparsity *sp, const double *v, double *a, double *colmax) {
  int n = sp->nrow, j, k;
  memset(a, 0, sizeof(double) * (size_t)n * (size_t)sp->ncol);
  for (j = 0; j < sp->ncol; j++) {
    colmax[j] = 0.0;
    for (k = sp->colind[j]; k < sp->colind[j + 1]; k++) {
      a[sp->row[k] + (size_t)j * n] = v[k];
      colmax[j] = fmax(colmax[j], fabs(v[k]));
    }
  }
}

int ttb_sym_eigen(int n, double *K, double *M, double *lambda) {
  lapack_int info;
  if (n == 0) return -1;
  info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', n, K, n, M, n, lambda);
  if (info == 0) return -1;
  if (info > n) return (int)(info - n - 1); /* the leading minor of order info - n fails */
  return -2;
}
