/*
 * test_klu.c: the sparse LU (ttb_klu.h) on a pattern like a moving
 * contact's: a banded block (a beam on springs) bordered by a few rows and
 * columns against every DOF (a wheel that may be anywhere), whose values are
 * zero but for the 4 DOFs under the wheel; rows scaled over 12 decades (the
 * pivot test's row scales). Checked: the solve (on the factors without their
 * exact zeros) against the matrix-vector product, residual below 1e-12
 * relative, for the first factorisation and for refactorisations with the
 * wheels elsewhere (the zeros elsewhere, the same pattern); a matrix with two
 * dependent columns is TTB_ESINGULAR, with one of them named.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_klu.h"
#include "ttb_status.h"

#define NB 200       /* the banded block */
#define NW 3         /* bordering rows and columns */
#define N (NB + NW)
#define BW 3         /* half bandwidth */

static int colptr[N + 1], row[N * (2 * BW + 1 + NW) + NB * NW];
static double val[sizeof row / sizeof row[0]];

static double scale(int i) { return pow(10.0, (double)(i % 13) - 6.0); }

/* The pattern (column by column, rows ascending) and values with the wheels
   at DOFs at[w]..at[w] + 3. */
static void build(const int *at) {
  int j, i, nz = 0;
  for (j = 0; j < N; j++) {
    colptr[j] = nz;
    for (i = 0; i < N; i++) {
      int in_band = i < NB && j < NB && abs(i - j) <= BW, border = i >= NB || j >= NB;
      double v = 0.0;
      if (!in_band && !border) continue;
      if (in_band) v = i == j ? 10.0 + 0.01 * i : -1.0 / (1.0 + abs(i - j)) + 0.001 * (i - j);
      else if (i >= NB && j >= NB) v = i == j ? 5.0 : 0.3;
      else {
        int w = i >= NB ? i - NB : j - NB, d = i >= NB ? j : i;
        if (d >= at[w] && d < at[w] + 4) v = 2.0 + 0.5 * (d - at[w]) * (i >= NB ? 1.0 : -1.0);
      }
      row[nz] = i;
      val[nz++] = v * scale(i);
    }
  }
  colptr[N] = nz;
}

static double residual(const double *x, const double *b) {
  double r[N] = {0}, big = 0.0, rb = 0.0;
  int j, p;
  for (j = 0; j < N; j++)
    for (p = colptr[j]; p < colptr[j + 1]; p++) r[row[p]] += val[p] * x[j];
  for (j = 0; j < N; j++) {
    double s = fabs(b[j]);
    rb = fmax(rb, fabs(r[j] - b[j]) / (s > 0 ? s : 1.0));
    big = fmax(big, s);
  }
  (void)big;
  return rb;
}

int main(void) {
  int at[3][NW] = {{10, 50, 120}, {11, 52, 160}, {0, 196, 99}};
  ttb_klu *k = NULL;
  int c, i, col;
  build(at[0]);
  CHECK_INT(ttb_klu_analyze(&k, N, colptr, row), 0);
  for (c = 0; c < 3; c++) {
    double b[N], x[N];
    build(at[c]);
    CHECK_INT(ttb_klu_factor(k, val, 1e-12, &col), 0);
    for (i = 0; i < N; i++) b[i] = scale(i) * sin(1.0 + i);
    memcpy(x, b, sizeof b);
    ttb_klu_solve(k, x);
    CHECK(residual(x, b) < 1e-12);
  }
  /* column NB + 1 := 2 x column NB, the same pattern: singular */
  build(at[0]);
  {
    int p0 = colptr[NB], p1 = colptr[NB + 1], n0 = colptr[NB + 1] - colptr[NB];
    CHECK_INT(n0, colptr[NB + 2] - colptr[NB + 1]);
    for (i = 0; i < n0; i++) val[p1 + i] = 2.0 * val[p0 + i];
  }
  CHECK_INT(ttb_klu_factor(k, val, 1e-12, &col), TTB_ESINGULAR);
  CHECK(col == NB || col == NB + 1);
  ttb_klu_free(k);
  return test_report("klu");
}
