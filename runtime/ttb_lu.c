/* ttb_lu.c: right-looking LU with partial pivoting. */
#include "ttb_lu.h"

#include <math.h>
#include <string.h>

int ttb_lu_factor(int n, double *a, int *piv, const double *scale, double rtol) {
  int i, j, k;
  for (k = 0; k < n; k++) {
    double *ck = a + (long)k * n, big = 0.0;
    int pr = k;
    for (i = k; i < n; i++)
      if (fabs(ck[i]) > big) big = fabs(ck[i]), pr = i;
    if (!(big > rtol * scale[k]) || big == 0.0) return k;
    piv[k] = pr;
    if (pr != k)
      for (j = 0; j < n; j++) {
        double t = a[k + (long)j * n];
        a[k + (long)j * n] = a[pr + (long)j * n];
        a[pr + (long)j * n] = t;
      }
    for (i = k + 1; i < n; i++) ck[i] /= ck[k];
    for (j = k + 1; j < n; j++) {
      double *cj = a + (long)j * n, f = cj[k];
      if (f != 0.0)
        for (i = k + 1; i < n; i++) cj[i] -= ck[i] * f;
    }
  }
  return -1;
}

void ttb_lu_solve(int n, const double *lu, const int *piv, double *b) {
  int i, k;
  for (k = 0; k < n; k++) { /* P b: the factors hold whole-row swaps */
    double t = b[piv[k]];
    b[piv[k]] = b[k];
    b[k] = t;
  }
  for (k = 0; k < n; k++) /* L y = P b */
    for (i = k + 1; i < n; i++) b[i] -= lu[i + (long)k * n] * b[k];
  for (k = n - 1; k >= 0; k--) { /* U x = y */
    b[k] /= lu[k + (long)k * n];
    for (i = 0; i < k; i++) b[i] -= lu[i + (long)k * n] * b[k];
  }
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
