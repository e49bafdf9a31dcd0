/*
 * test_band.c: the banded eigensolver (ttb_band.h) against the dense one
 * (LAPACK dsygvd, ttb_dense.h) on the same pencil: a chain of springs and
 * masses with a second-neighbour coupling (kd = 2) and a consistent-mass
 * like M, whose eigenvalues come in close pairs (two weakly joined chains:
 * their modes must come out M-orthogonal). Eigenvalues to 1e-10, modes (up to
 * sign) to 1e-8, and phi^T M phi = 1.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_band.h"
#include "ttb_dense.h"

#define N 60
#define KD 2
#define MODES 10

/* A(i, j) of the pencil, i <= j <= i + KD: two chains (diagonally dominant,
   so K is positive definite) joined in the middle by a weak spring, one a
   little stiffer than the other, so that their modes come in close pairs. */
static double k_at(int i, int j) {
  double s = 1.0 + 1e-6 * (i < N / 2);
  int across = i < N / 2 && j >= N / 2;
  if (i == j) return 10.5 * s;
  if (j == i + 1) return across ? -1e-4 : -4.0 * s;
  return across ? 0.0 : 1.0 * s;
}
static double m_at(int i, int j) {
  if (i == j) return 4.0;
  return j == i + 1 ? 1.0 : 0.0;
}

int main(void) {
  double *Kb = calloc((KD + 1) * N, sizeof(double)), *Mb = calloc((KD + 1) * N, sizeof(double));
  double *K = calloc(N * N, sizeof(double)), *M = calloc(N * N, sizeof(double));
  double lam_band[MODES], lam_dense[N], *phi = malloc(sizeof(double) * N * MODES);
  int i, j, k;
  for (j = 0; j < N; j++)
    for (i = j - KD > 0 ? j - KD : 0; i <= j; i++) {
      TTB_BAND_AT(Kb, KD, i, j) = k_at(i, j);
      TTB_BAND_AT(Mb, KD, i, j) = m_at(i, j);
      K[i + j * N] = K[j + i * N] = k_at(i, j);
      M[i + j * N] = M[j + i * N] = m_at(i, j);
    }
  CHECK_INT(ttb_band_eigen(N, KD, Kb, Mb, MODES, lam_band, phi), 0);
  CHECK_INT(ttb_sym_eigen(N, K, M, lam_dense), -1); /* K now holds the dense modes */
  for (j = 0; j < MODES; j++) {
    double d_plus = 0, d_minus = 0, norm = 0, cross = 0;
    CHECK_NEAR(lam_band[j], lam_dense[j], 1e-10 * lam_dense[MODES - 1]);
    for (i = 0; i < N; i++) {
      d_plus = fmax(d_plus, fabs(phi[j * N + i] - K[i + j * N]));
      d_minus = fmax(d_minus, fabs(phi[j * N + i] + K[i + j * N]));
      for (k = 0; k < N; k++) {
        norm += phi[j * N + i] * m_at(i < k ? i : k, i < k ? k : i) * (abs(i - k) <= 1) *
                phi[j * N + k];
        if (j > 0)
          cross += phi[j * N + i] * m_at(i < k ? i : k, i < k ? k : i) * (abs(i - k) <= 1) *
                   phi[(j - 1) * N + k];
      }
    }
    printf("mode %d: lambda %.12g (dense %.12g), mode difference %.2e\n", j + 1, lam_band[j],
           lam_dense[j], fmin(d_plus, d_minus));
    CHECK(fmin(d_plus, d_minus) < 1e-8);
    CHECK_NEAR(norm, 1.0, 1e-12);
    CHECK_NEAR(cross, 0.0, 1e-10);
  }
  CHECK(lam_band[1] - lam_band[0] < 1e-3 * lam_band[1]); /* a close pair indeed */
  free(Kb), free(Mb), free(K), free(M), free(phi);
  return test_report("band");
}
