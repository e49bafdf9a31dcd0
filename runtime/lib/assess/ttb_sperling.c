/* ttb_sperling.c: Sperling's ride index from the amplitude spectrum (ttb_sperling.h). */
#include "ttb_sperling.h"

#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>

/* FFTW's planner is not thread-safe (its execute is): plans are made and
   destroyed under this lock, as sweeps run points on several threads. */
static pthread_mutex_t planner = PTHREAD_MUTEX_INITIALIZER;

double ttb_sperling_weight(double f) {
  if (f < 0.5) return 0.0;
  if (f < 5.9) return 0.325 * f * f;
  if (f < 20.0) return 400.0 / (f * f);
  return 1.0;
}

int ttb_sperling_index(const double *y, long n, double dt, double *wz, ttb_error *err) {
  double *in, sum = 0.0;
  fftw_complex *out;
  fftw_plan plan;
  long k;
  if (n < 2 || !(dt > 0.0)) return ttb_fail(err, TTB_EINVAL, "Sperling: need 2 samples or more");
  in = fftw_malloc(sizeof(double) * (size_t)n);
  out = fftw_malloc(sizeof(fftw_complex) * (size_t)(n / 2 + 1));
  if (!in || !out) {
    fftw_free(in), fftw_free(out);
    return ttb_fail(err, TTB_ENOMEM, "Sperling: out of memory for %ld samples", n);
  }
  pthread_mutex_lock(&planner);
  plan = fftw_plan_dft_r2c_1d((int)n, in, out, FFTW_ESTIMATE); /* ESTIMATE keeps in intact */
  pthread_mutex_unlock(&planner);
  for (k = 0; k < n; k++) in[k] = y[k];
  fftw_execute(plan);
  for (k = 1; k <= n / 2; k++) {
    double f = (double)k / ((double)n * dt), F = ttb_sperling_weight(f);
    /* one-sided amplitude in cm/s^2 (the Nyquist bin is not doubled) */
    double a = 100.0 * (2 * k == n ? 1.0 : 2.0) * hypot(out[k][0], out[k][1]) / (double)n;
    if (F > 0.0) sum += pow(0.896, 10.0) * a * a * a * F / f;
  }
  pthread_mutex_lock(&planner);
  fftw_destroy_plan(plan);
  pthread_mutex_unlock(&planner);
  fftw_free(in);
  fftw_free(out);
  *wz = pow(sum, 0.1);
  return 0;
}

int ttb_sperling_index_at(const double *t, const double *y, long n, long stride, double *wz,
                          ttb_error *err) {
  double t0 = n > 0 ? t[0] : 0.0, t1 = n > 0 ? t[(n - 1) * stride] : 0.0, dt, *u;
  long i, j = 0;
  int rc;
  if (n < 2 || !(t1 > t0)) return ttb_fail(err, TTB_EINVAL, "Sperling: need 2 samples or more");
  if (!(u = malloc(sizeof(double) * (size_t)n)))
    return ttb_fail(err, TTB_ENOMEM, "Sperling: out of memory for %ld samples", n);
  dt = (t1 - t0) / (double)(n - 1);
  for (i = 0; i < n; i++) {
    double ti = t0 + (double)i * dt, ta, tb;
    while (j < n - 2 && t[(j + 1) * stride] < ti) j++;
    ta = t[j * stride], tb = t[(j + 1) * stride];
    u[i] = y[j * stride] +
           (y[(j + 1) * stride] - y[j * stride]) * (tb > ta ? (ti - ta) / (tb - ta) : 0.0);
  }
  rc = ttb_sperling_index(u, n, dt, wz, err);
  free(u);
  return rc;
}

const char *ttb_sperling_grade(double wz) {
  return wz <= 1.0   ? "very good"
         : wz <= 2.0 ? "good"
         : wz <= 3.0 ? "satisfactory"
         : wz <= 4.0 ? "acceptable for running"
         : wz < 5.0  ? "not acceptable for running"
                     : "dangerous";
}
