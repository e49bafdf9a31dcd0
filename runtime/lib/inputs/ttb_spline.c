/* ttb_spline.c: natural cubic splines on uniform or any increasing knots. */
#include "ttb_spline.h"

#include <stdlib.h>

/* The knot spacing h_j = x_(j+1) - x_j: from x, or h when x is NULL. */
static double spacing(const double *x, double h, long j) { return x ? x[j + 1] - x[j] : h; }

/*
 * The second derivatives m_0..m_n of the natural spline (m_0 = m_n = 0) and
 * its coefficients c0..c3 per interval into coef (4 n doubles). m solves the
 * tridiagonal system of C2 continuity at the inner knots,
 *   h_(j-1) m_(j-1) + 2 (h_(j-1) + h_j) m_j + h_j m_(j+1)
 *       = 6 [(y_(j+1) - y_j) / h_j - (y_j - y_(j-1)) / h_(j-1)],
 * by the Thomas algorithm: the matrix is strictly diagonally dominant, so
 * elimination without pivoting is stable (and this file, which ttbgen links
 * too, needs no LAPACK).
 */
static int natural(const double *x, double h, long npoints, const double *y, double *coef) {
  long n = npoints - 1, j;
  double *m = calloc((size_t)npoints, sizeof(double)), *cp = calloc((size_t)npoints, sizeof(double));
  if (!m || !cp) {
    free(m);
    free(cp);
    return -1;
  }
  for (j = 1; j < n; ++j) {
    double hl = spacing(x, h, j - 1), hr = spacing(x, h, j);
    double rhs = 6 * ((y[j + 1] - y[j]) / hr - (y[j] - y[j - 1]) / hl);
    double diag = 2 * (hl + hr) - (j > 1 ? hl * cp[j - 1] : 0);
    cp[j] = hr / diag;
    m[j] = (rhs - (j > 1 ? hl * m[j - 1] : 0)) / diag;
  }
  for (j = n - 2; j >= 1; --j) m[j] -= cp[j] * m[j + 1];
  for (j = 0; j < n; ++j) {
    double hj = spacing(x, h, j), *c = coef + 4 * j;
    c[0] = y[j];
    c[1] = (y[j + 1] - y[j]) / hj - hj * (2 * m[j] + m[j + 1]) / 6;
    c[2] = m[j] / 2;
    c[3] = (m[j + 1] - m[j]) / (6 * hj);
  }
  free(m);
  free(cp);
  return 0;
}

static int finite_samples(const double *y, long npoints) {
  long j;
  for (j = 0; j < npoints; ++j)
    if (!isfinite(y[j])) return 0;
  return 1;
}

int ttb_spline_build(double x0, double h, long npoints, const double *y, double *tab) {
  if (npoints < 2 || !(h > 0) || !isfinite(h) || !isfinite(x0) || !finite_samples(y, npoints))
    return -1;
  tab[0] = x0;
  tab[1] = h;
  tab[2] = (double)(npoints - 1);
  return natural(NULL, h, npoints, y, tab + 3);
}

int ttb_spline_build_knots(const double *x, const double *y, long npoints, double *tab) {
  long n = npoints - 1, j, i = 0;
  double *knot = tab + 5, *start = knot + npoints, H;
  if (npoints < 2 || !finite_samples(x, npoints) || !finite_samples(y, npoints)) return -1;
  for (j = 0; j < n; ++j)
    if (!(x[j + 1] > x[j])) return -1;
  H = (x[n] - x[0]) / (double)n;
  if (!(H > 0) || !isfinite(1 / H)) return -1;
  tab[0] = x[0];
  tab[1] = 0;
  tab[2] = (double)n;
  tab[3] = (double)n; /* B = n buckets */
  tab[4] = 1 / H;
  for (j = 0; j <= n; ++j) knot[j] = x[j];
  for (j = 0; j <= n; ++j) { /* start[j]: the interval holding x_0 + j H */
    double at = x[0] + (double)j * H;
    while (i < n - 1 && knot[i + 1] <= at) i++;
    start[j] = (double)i;
  }
  return natural(x, 0, npoints, y, start + n + 1);
}
