/* ttb_band.c: the lowest modes of a banded symmetric-definite pencil (ttb_band.h). */
#include "ttb_band.h"

#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ITERATIONS 3 /* of inverse iteration: each divides the other modes by 1e6 or more */
#define NEARBY 1e-3  /* relative gap below which two modes are orthogonalised */

/* y = A x for the banded symmetric A. */
static void band_multiply(int N, int kd, const double *a, const double *x, double *y) {
  int i, j;
  for (i = 0; i < N; i++) y[i] = 0.0;
  for (j = 0; j < N; j++)
    for (i = j - kd > 0 ? j - kd : 0; i <= j; i++) {
      double v = TTB_BAND_AT(a, kd, i, j);
      y[i] += v * x[j];
      if (i != j) y[j] += v * x[i];
    }
}

static double dot(int N, const double *x, const double *y) {
  double s = 0.0;
  int i;
  for (i = 0; i < N; i++) s += x[i] * y[i];
  return s;
}

/* The LU of K - sigma M in LAPACK's general band storage (kl = ku = kd),
   the shift nudged off an exact eigenvalue when a pivot is exactly zero. */
static int shifted_lu(int N, int kd, const double *K, const double *M, double sigma,
                      double *lu, lapack_int *piv) {
  const int ld = 3 * kd + 1;
  int attempt, i, j;
  for (attempt = 0; attempt < 4; attempt++) {
    memset(lu, 0, sizeof *lu * (size_t)ld * (size_t)N);
    for (j = 0; j < N; j++)
      for (i = j - kd > 0 ? j - kd : 0; i <= j; i++) {
        double v = TTB_BAND_AT(K, kd, i, j) - sigma * TTB_BAND_AT(M, kd, i, j);
        lu[(size_t)ld * j + 2 * kd + i - j] = v; /* A(i, j) */
        lu[(size_t)ld * i + 2 * kd + j - i] = v; /* A(j, i) */
      }
    if (LAPACKE_dgbtrf(LAPACK_COL_MAJOR, N, N, kd, kd, lu, ld, piv) == 0) return 0;
    sigma += (fabs(sigma) + DBL_MIN) * 1e-12 * (double)(1 << (4 * attempt));
  }
  return -2;
}

/* Mode j of eigenvalue lambda[j] into x, the modes 0..j-1 before it in phi;
   lambda[j] refined to its Rayleigh quotient (dsbgvx's reduction loses
   digits of the low eigenvalues when K holds very stiff springs). */
static int mode(int N, int kd, const double *K, const double *M, double *lambda, int j,
                const double *phi, double *x, double *lu, lapack_int *piv, double *mx) {
  int i, k, it;
  double norm;
  if (shifted_lu(N, kd, K, M, lambda[j], lu, piv)) return -2;
  for (i = 0; i < N; i++) x[i] = 1.0 + fmod(0.6180339887498949 * (i + 1), 1.0);
  for (it = 0; it < ITERATIONS; it++) {
    band_multiply(N, kd, M, x, mx);
    if (LAPACKE_dgbtrs(LAPACK_COL_MAJOR, 'N', N, kd, kd, 1, lu, 3 * kd + 1, piv, mx, N)) return -2;
    memcpy(x, mx, sizeof *x * (size_t)N);
    for (k = 0; k < j; k++) /* x -= (phi_k^T M x) phi_k for the modes close to it */
      if (fabs(lambda[k] - lambda[j]) <= NEARBY * fabs(lambda[j])) {
        const double *p = phi + (size_t)N * k;
        double c;
        band_multiply(N, kd, M, x, mx);
        c = dot(N, p, mx);
        for (i = 0; i < N; i++) x[i] -= c * p[i];
      }
    band_multiply(N, kd, M, x, mx);
    norm = sqrt(dot(N, x, mx));
    if (!(norm > 0.0) || !isfinite(norm)) return -2;
    for (i = 0; i < N; i++) x[i] /= norm;
  }
  band_multiply(N, kd, K, x, mx); /* the Rayleigh quotient: the eigenvalue to the */
  lambda[j] = dot(N, x, mx);      /* square of the mode's error */
  return 0;
}

int ttb_band_eigen(int N, int kd, const double *K, const double *M, int n, double *lambda,
                   double *phi) {
  const size_t band = (size_t)(kd + 1) * (size_t)N;
  double *ab = malloc(sizeof *ab * band), *bb = malloc(sizeof *bb * band);
  double *w = malloc(sizeof *w * (size_t)N), *lu = NULL, *mx = NULL, q, z;
  lapack_int *ifail = malloc(sizeof *ifail * (size_t)N), *piv = NULL, found = 0, info;
  int j, rc = 0;
  if (!ab || !bb || !w || !ifail) {
    rc = -3;
    goto done;
  }
  memcpy(ab, K, sizeof *ab * band);
  memcpy(bb, M, sizeof *bb * band);
  info = LAPACKE_dsbgvx(LAPACK_COL_MAJOR, 'N', 'I', 'U', N, kd, kd, ab, kd + 1, bb, kd + 1, &q,
                        1, 0.0, 0.0, 1, n, 2 * DBL_MIN, &found, w, &z, 1, ifail);
  if (info > N) rc = -1;
  else if (info != 0 || found != n) rc = -2;
  if (rc) goto done;
  memcpy(lambda, w, sizeof *lambda * (size_t)n);
  if (!phi) goto done;
  lu = malloc(sizeof *lu * (size_t)(3 * kd + 1) * (size_t)N);
  mx = malloc(sizeof *mx * (size_t)N);
  piv = malloc(sizeof *piv * (size_t)N);
  if (!lu || !mx || !piv) {
    rc = -3;
    goto done;
  }
  for (j = 0; j < n && rc == 0; j++)
    rc = mode(N, kd, K, M, lambda, j, phi, phi + (size_t)N * j, lu, piv, mx);
done:
  free(ab), free(bb), free(w), free(ifail), free(lu), free(mx), free(piv);
  return rc;
}
