/*
 * ttb_band.h: the lowest modes of a banded symmetric-definite generalised
 * eigenproblem K phi = lambda M phi (a beam's finite elements), in memory
 * that grows with the unknowns, not with their square:
 *   - the eigenvalues by LAPACK's dsbgvx (the split Cholesky reduction to a
 *     banded, then tridiagonal standard problem, and bisection for the n
 *     lowest only; no n x n matrix is formed);
 *   - each mode by inverse iteration on K - sigma M, sigma its eigenvalue
 *     (banded LU, LAPACK dgbtrf/dgbtrs), M-orthogonalised against the modes
 *     of nearby eigenvalues found before it.
 * Band storage is LAPACK's upper one: column j holds A(i, j) for
 * max(0, j - kd) <= i <= j at ab[kd + i - j + j (kd + 1)].
 */
#ifndef TTB_BAND_H
#define TTB_BAND_H

#ifdef __cplusplus
extern "C" {
#endif

/* ab[(kd + 1) * j + kd + i - j] for A(i, j), i <= j (no check). */
#define TTB_BAND_AT(ab, kd, i, j) ((ab)[(size_t)(kd + 1) * (size_t)(j) + (size_t)(kd + (i) - (j))])

/*
 * The n lowest eigenvalues lambda[0..n) (ascending) of the N x N banded K
 * and M (kd super-diagonals, M positive definite; neither is changed) and,
 * when phi is not NULL, their modes phi[N j .. N j + N), normalised to
 * phi^T M phi = 1. Returns 0; -1 when M is not positive definite; -2 when
 * LAPACK's iteration fails; -3 out of memory.
 */
int ttb_band_eigen(int N, int kd, const double *K, const double *M, int n, double *lambda,
                   double *phi);

#ifdef __cplusplus
}
#endif
#endif
