/*
 * test_lowrank.c: a kept factorisation with a low-rank change (ttb_lowrank.h)
 * against a dense LU of the changed matrix (LAPACK, ttb_dense.h).
 *
 * The matrix is shaped as Newmark's on a track: a chain of n - NV unknowns
 * (tridiagonal, diagonally dominant: the track) and NV "vehicle" unknowns
 * whose rows and columns may reach every chain unknown (a wheel anywhere on
 * the track), their values non-zero only at the few chain unknowns under
 * the wheel. Moving the wheel changes the vehicle's rows and columns and the
 * chain's entries under the old and the new position: the solve of the
 * changed matrix must agree with the dense one to rounding (relative 1e-12
 * on a condition number near 10), the unit solves must be kept from one
 * update to the next (a wheel that stays costs none), and a change in more
 * rows than the bound must be refused (1) and then accepted as a new
 * reference.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_dense.h"
#include "ttb_lowrank.h"
#include "ttb_status.h"

#define N 120
#define NV 3

typedef struct mat {
  int colptr[N + 1], row[N * N];
  double v[N * N];
} mat;

static int is_vehicle(int i) { return i >= N - NV; }

/* The pattern: the chain's tridiagonal, the vehicle's rows and columns full. */
static void pattern(mat *m) {
  int j, i, at = 0;
  for (j = 0; j < N; j++) {
    m->colptr[j] = at;
    for (i = 0; i < N; i++)
      if (is_vehicle(i) || is_vehicle(j) || abs(i - j) <= 1) m->row[at++] = i;
  }
  m->colptr[N] = at;
}

/* The values with the wheel at chain unknown w (0 none) and contact stiffness k. */
static void values(mat *m, int w, double k) {
  int j, p;
  for (j = 0; j < N; j++)
    for (p = m->colptr[j]; p < m->colptr[j + 1]; p++) {
      int i = m->row[p];
      double v = 0.0;
      if (!is_vehicle(i) && !is_vehicle(j)) {
        v = i == j ? 4.0 : -1.0;
        if (w && abs(i - w) <= 1 && abs(j - w) <= 1) v += k * (i == j ? 1.0 : 0.5);
      } else if (is_vehicle(i) && is_vehicle(j)) {
        v = i == j ? 3.0 + k : 0.25 * k;
      } else if (w) {
        int c = is_vehicle(i) ? j : i, veh = is_vehicle(i) ? i : j;
        if (abs(c - w) <= 1) v = -0.3 * k * (1.0 + 0.1 * (veh - (N - NV)) + 0.05 * (c - w));
      }
      m->v[p] = v;
    }
}

/* max |x - A^-1 b| / max |A^-1 b| with A^-1 b by dense LU. */
static double error_against_dense(const mat *m, const double *b, const double *x) {
  static double a[N * N], colmax[N];
  int piv[N], i;
  double y[N], big = 0.0, err = 0.0;
  ttb_sparsity sp = {N, N, m->colptr, m->row};
  ttb_csc_to_dense(&sp, m->v, a, colmax);
  CHECK_INT(ttb_lu_factor(N, a, piv, colmax, 1e-14), -1);
  memcpy(y, b, sizeof y);
  ttb_lu_solve(N, a, piv, y);
  for (i = 0; i < N; i++) {
    big = fmax(big, fabs(y[i]));
    err = fmax(err, fabs(x[i] - y[i]));
  }
  return err / big;
}

/* ttb_lowrank_update with the entries of m that differ from ref's. */
static int update(ttb_lowrank *lr, const mat *m, const double *ref) {
  static int row[N * N], col[N * N];
  static double delta[N * N];
  int j, p, n = 0;
  for (j = 0; j < N; j++)
    for (p = m->colptr[j]; p < m->colptr[j + 1]; p++)
      if (m->v[p] != ref[p]) row[n] = m->row[p], col[n] = j, delta[n++] = m->v[p] - ref[p];
  return ttb_lowrank_update(lr, n, row, col, delta, 1e-12);
}

static double solve_error(ttb_lowrank *lr, const mat *m) {
  double b[N], x[N];
  int i;
  for (i = 0; i < N; i++) b[i] = x[i] = sin(1.0 + 0.7 * i);
  ttb_lowrank_solve(lr, x);
  return error_against_dense(m, b, x);
}

int main(void) {
  static mat m;
  static double ref[N * N];
  ttb_klu *klu = NULL;
  ttb_lowrank *lr = NULL;
  int col, r, c;
  long unit, unit_before;
  pattern(&m);
  CHECK_INT(ttb_klu_analyze(&klu, N, m.colptr, m.row), 0);
  CHECK_INT(ttb_lowrank_create(&lr, klu, N, 16), 0);

  values(&m, 20, 2.0);
  CHECK_INT(update(lr, &m, ref), 1); /* no reference yet */
  CHECK_INT(ttb_lowrank_reference(lr, m.v, 1e-12, &col), 0);
  memcpy(ref, m.v, sizeof ref);
  CHECK_INT(update(lr, &m, ref), 0); /* A = A0: no change */
  ttb_lowrank_stats(lr, &r, &c, &unit);
  CHECK_INT(r, 0);
  CHECK_INT(c, 0);
  CHECK_NEAR(solve_error(lr, &m), 0.0, 1e-13);

  values(&m, 20, 3.5); /* the contact stiffer: the vehicle and 3 chain rows and columns */
  CHECK_INT(update(lr, &m, ref), 0);
  ttb_lowrank_stats(lr, &r, &c, &unit);
  CHECK_INT(r, NV + 3);
  CHECK_INT(c, NV + 3);
  CHECK_INT(unit, NV + 3);
  CHECK_NEAR(solve_error(lr, &m), 0.0, 1e-12);

  values(&m, 21, 3.0); /* the wheel a place on: one row new */
  CHECK_INT(update(lr, &m, ref), 0);
  ttb_lowrank_stats(lr, &r, &c, &unit);
  CHECK_INT(r, NV + 4);
  CHECK_INT(unit, NV + 4);
  CHECK_NEAR(solve_error(lr, &m), 0.0, 1e-12);

  values(&m, 60, 3.0); /* far away: the old place and the new, 3 unit solves more */
  unit_before = unit;
  CHECK_INT(update(lr, &m, ref), 0);
  ttb_lowrank_stats(lr, &r, &c, &unit);
  CHECK_INT(r, NV + 6);
  CHECK_INT(unit - unit_before, 3);
  CHECK_NEAR(solve_error(lr, &m), 0.0, 1e-12);

  values(&m, 0, 0.0); /* the wheel off the track: the vehicle apart, its rows still changed */
  CHECK_INT(update(lr, &m, ref), 0);
  CHECK_NEAR(solve_error(lr, &m), 0.0, 1e-12);

  for (int i = 0; i < N * N; i++) m.v[i] *= 1.5; /* every entry: beyond the bound of 16 */
  CHECK_INT(update(lr, &m, ref), 1);
  CHECK_INT(ttb_lowrank_reference(lr, m.v, 1e-12, &col), 0);
  memcpy(ref, m.v, sizeof ref);
  CHECK_INT(update(lr, &m, ref), 0);
  ttb_lowrank_stats(lr, &r, &c, &unit);
  CHECK_INT(r, 0);
  CHECK_NEAR(solve_error(lr, &m), 0.0, 1e-13);

  ttb_lowrank_free(lr);
  ttb_klu_free(klu);
  return test_report("lowrank");
}
