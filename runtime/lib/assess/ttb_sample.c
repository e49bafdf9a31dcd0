/* ttb_sample.c: mean, standard deviation and quantiles of a sample. */
#include "ttb_sample.h"

#include <math.h>
#include <stdlib.h>

double ttb_sample_mean(const double *x, long n) {
  double sum = 0;
  long i;
  for (i = 0; i < n; i++) sum += x[i];
  return sum / (double)n;
}

double ttb_sample_sd(const double *x, long n) {
  double m = ttb_sample_mean(x, n), ss = 0;
  long i;
  if (n < 2) return 0;
  for (i = 0; i < n; i++) ss += (x[i] - m) * (x[i] - m);
  return sqrt(ss / (double)(n - 1));
}

double ttb_sample_quantile_sorted(const double *x, long n, double p) {
  double h = (double)(n - 1) * p, f = floor(h);
  long j = (long)f;
  if (j >= n - 1) return x[n - 1];
  return x[j] + (h - f) * (x[j + 1] - x[j]);
}

static int ascending(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void ttb_sample_sort(double *x, long n) { qsort(x, (size_t)n, sizeof *x, ascending); }
