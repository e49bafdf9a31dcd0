/*
 * test_decimate.c: the decimated curve against the full one, drawn at the
 * same pixel columns. The test rasterises both polylines its own way: in
 * every column the vertical extent the polyline covers (its points in the
 * column and the segments crossing the column's edges, interpolated there).
 * Equal extents in every column mean the same drawing at that resolution;
 * on top, the global extrema are kept exactly, every local maximum and
 * minimum of the full curve that is the extremum of its pixel column is
 * kept, no column keeps more than 4 points, and the order is the drawing's.
 * Curves: 65 000 samples of a signal from 0.3 Hz to 400 Hz with noise (a
 * 65 000-row run plotted 640 pixels wide), a curve that runs back and forth
 * in x with NaN gaps, and two columns of a history whose marks are united.
 */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_decimate.h"
#include "ttb_history.h"
#include "ttb_random.h"

#define N 65000
#define PI 3.14159265358979323846
#define COLUMNS 640

typedef struct extent {
  double lo, hi;
} extent;

static long column(double x, double x0, double x1, long columns) {
  long c = (long)floor((x - x0) / (x1 - x0) * (double)columns);
  return c < 0 ? 0 : c >= columns ? columns - 1 : c;
}

static void cover(extent *e, double y) {
  if (y < e->lo) e->lo = y;
  if (y > e->hi) e->hi = y;
}

/* The extents ext[0..columns) covered by the polyline through the points i
   with keep[i] (keep NULL: all), a NaN point breaking it. */
static void rasterise(long n, const double *x, const double *y, const unsigned char *keep,
                      double x0, double x1, long columns, extent *ext) {
  long i, prev = -1, c;
  for (c = 0; c < columns; c++) ext[c].lo = INFINITY, ext[c].hi = -INFINITY;
  for (i = 0; i < n; i++) {
    if (keep && !keep[i]) continue;
    if (isnan(x[i]) || isnan(y[i])) {
      prev = -1;
      continue;
    }
    c = column(x[i], x0, x1, columns);
    cover(&ext[c], y[i]);
    if (prev >= 0) { /* the segment prev -> i in every column it crosses */
      long a = column(x[prev], x0, x1, columns), b = c, step = a < b ? 1 : -1, k;
      for (k = a; k != b; k += step) {
        double edge = x0 + (x1 - x0) * (double)(step > 0 ? k + 1 : k) / (double)columns;
        double ye = y[prev] + (y[i] - y[prev]) * (edge - x[prev]) / (x[i] - x[prev]);
        cover(&ext[k], ye);
        cover(&ext[k + step], ye);
      }
    }
    prev = i;
  }
}

/* Extents equal in every column; returns the number of columns differing. */
static long compare_extents(long n, const double *x, const double *y, const unsigned char *keep,
                            double x0, double x1) {
  extent full[COLUMNS], thin[COLUMNS];
  long c, differ = 0;
  rasterise(n, x, y, NULL, x0, x1, COLUMNS, full);
  rasterise(n, x, y, keep, x0, x1, COLUMNS, thin);
  for (c = 0; c < COLUMNS; c++)
    if (!(full[c].lo == thin[c].lo && full[c].hi == thin[c].hi) &&
        !(isinf(full[c].lo) && isinf(thin[c].lo)))
      differ++;
  return differ;
}

static void test_signal(void) {
  static double t[N], y[N];
  static unsigned char keep[N];
  long i, kept = 0, local = 0, per_column[COLUMNS] = {0};
  double ymax = -INFINITY, ymin = INFINITY, kmax = -INFINITY, kmin = INFINITY;
  ttb_rng rng;
  ttb_rng_seed(&rng, 11);
  for (i = 0; i < N; i++) {
    t[i] = 1e-4 * (double)i;
    y[i] = sin(2 * PI * 0.3 * t[i]) + 0.2 * sin(2 * PI * 7.0 * t[i]) +
           0.05 * sin(2 * PI * 400.0 * t[i]) + 0.01 * ttb_rng_gauss(&rng);
  }
  memset(keep, 0, sizeof keep);
  ttb_decimate_mark(N, t, y, 1, t[0], t[N - 1], COLUMNS, keep);
  for (i = 0; i < N; i++) {
    ymax = fmax(ymax, y[i]), ymin = fmin(ymin, y[i]);
    if (!keep[i]) continue;
    kept++;
    per_column[column(t[i], t[0], t[N - 1], COLUMNS)]++;
    kmax = fmax(kmax, y[i]), kmin = fmin(kmin, y[i]);
  }
  printf("65000 samples: %ld kept for %d columns\n", kept, COLUMNS);
  CHECK(kept <= 4 * COLUMNS && kept >= 2 * COLUMNS);
  for (i = 0; i < COLUMNS; i++) CHECK(per_column[i] <= 4);
  CHECK(kmax == ymax && kmin == ymin);
  CHECK(keep[0] && keep[N - 1]);
  CHECK_INT(compare_extents(N, t, y, keep, t[0], t[N - 1]), 0);
  /* local extrema of the full curve that are their column's extremum */
  {
    extent full[COLUMNS];
    rasterise(N, t, y, NULL, t[0], t[N - 1], COLUMNS, full);
    for (i = 1; i + 1 < N; i++) {
      long c = column(t[i], t[0], t[N - 1], COLUMNS);
      int is_max = y[i] > y[i - 1] && y[i] > y[i + 1], is_min = y[i] < y[i - 1] && y[i] < y[i + 1];
      if ((is_max && y[i] == full[c].hi) || (is_min && y[i] == full[c].lo)) {
        local++;
        CHECK(keep[i]);
      }
    }
    CHECK(local > COLUMNS / 2);
  }
}

/* x back and forth (a Lissajous figure) with NaN gaps in y. */
static void test_back_and_forth(void) {
  static double x[N], y[N];
  static unsigned char keep[N];
  long i, kept = 0;
  for (i = 0; i < N; i++) {
    double s = 2 * PI * (double)i / N;
    x[i] = sin(3 * s);
    y[i] = i % 9000 == 4500 ? NAN : cos(5 * s) + 0.01 * sin(700 * s);
  }
  memset(keep, 0, sizeof keep);
  ttb_decimate_mark(N, x, y, 1, -1.0, 1.0, COLUMNS, keep);
  for (i = 0; i < N; i++) kept += keep[i];
  for (i = 4500; i < N; i += 9000) CHECK(keep[i]);
  printf("Lissajous with gaps: %ld of %d kept\n", kept, N);
  CHECK(kept < N / 4);
  CHECK_INT(compare_extents(N, x, y, keep, -1.0, 1.0), 0);
}

/* Two curves of a history on its t: the union of their marks draws each of
   them as its own marks do. */
static void test_union(void) {
  static const char *const names[] = {"a", "b"};
  static const char *const units[] = {"m", "m"};
  static double t[N], y[N];
  static unsigned char keep[N];
  ttb_history h;
  ttb_error err;
  long i, kept = 0;
  int j;
  CHECK_INT(ttb_history_init(&h, 2, names, units, N, &err), TTB_OK);
  for (i = 0; i < N; i++) {
    double ti = 1e-4 * (double)i, v[2];
    v[0] = sin(2 * PI * 3.0 * ti);
    v[1] = exp(-ti) * cos(2 * PI * 50.0 * ti);
    ttb_history_append(&h, ti, v, &err);
  }
  memset(keep, 0, sizeof keep);
  for (j = 0; j < 2; j++)
    ttb_decimate_mark(N, &TTB_HISTORY_AT(&h, 0, -1), &TTB_HISTORY_AT(&h, 0, j), h.ncol + 1,
                      TTB_HISTORY_AT(&h, 0, -1), TTB_HISTORY_AT(&h, N - 1, -1), COLUMNS, keep);
  for (i = 0; i < N; i++) kept += keep[i];
  CHECK(kept <= 8 * COLUMNS);
  for (j = 0; j < 2; j++) {
    for (i = 0; i < N; i++) t[i] = TTB_HISTORY_AT(&h, i, -1), y[i] = TTB_HISTORY_AT(&h, i, j);
    CHECK_INT(compare_extents(N, t, y, keep, t[0], t[N - 1]), 0);
  }
  ttb_history_free(&h);
}

int main(void) {
  test_signal();
  test_back_and_forth();
  test_union();
  return test_report("test_decimate");
}
