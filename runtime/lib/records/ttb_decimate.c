/* ttb_decimate.c: first, lowest, highest and last point of each column run. */
#include "ttb_decimate.h"

#include <math.h>

/* Column of (x, y) in [0, columns), or -1 for a NaN point: a run of its own. */
static long column_of(double x, double y, double x_lo, double scale, long columns) {
  double c;
  if (isnan(x) || isnan(y)) return -1;
  c = floor((x - x_lo) * scale);
  return c < 0.0 ? 0 : c >= (double)columns ? columns - 1 : (long)c;
}

void ttb_decimate_mark(long n, const double *x, const double *y, long stride, double x_lo,
                       double x_hi, long columns, unsigned char *keep) {
  const long s = stride > 0 ? stride : 1;
  double scale;
  long i = 0;
  if (columns < 1 || !(x_hi > x_lo)) columns = 1;
  scale = columns > 1 ? (double)columns / (x_hi - x_lo) : 0.0;
  while (i < n) {
    long col = column_of(x[i * s], y[i * s], x_lo, scale, columns), lo = i, hi = i, j = i + 1;
    for (; col >= 0 && j < n && column_of(x[j * s], y[j * s], x_lo, scale, columns) == col; j++) {
      if (y[j * s] < y[lo * s]) lo = j;
      if (y[j * s] > y[hi * s]) hi = j;
    }
    keep[i] = keep[lo] = keep[hi] = keep[j - 1] = 1;
    i = j;
  }
}
