/* ttb_psd.c: Welch's averaged periodogram with FFTW. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_psd.h"

#include <complex.h> /* before fftw3.h: fftw_complex is then double complex */
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586

/* FFTW's planner is not thread-safe: plans are made and destroyed under a lock. */
static pthread_mutex_t planner = PTHREAD_MUTEX_INITIALIZER;

void ttb_psd_free(ttb_psd *p) {
  free(p->omega);
  free(p->G);
  memset(p, 0, sizeof *p);
}

int ttb_psd_welch(const double *y, long n, double dx, long L, ttb_psd *p, ttb_error *err) {
  const long nf = L / 2 + 1, step = L / 2;
  double *w = NULL, *seg = NULL, U = 0, cross = 0, c;
  fftw_complex *Y = NULL;
  fftw_plan plan = NULL;
  long i, j, s;
  memset(p, 0, sizeof *p);
  if (L < 4 || L % 2 || L > n || !(dx > 0))
    return ttb_fail(err, TTB_EINVAL, "spectrum estimate: segments of %ld samples (even, 4 to "
                    "%ld) at spacing %g m", L, n, dx);
  p->omega = malloc(sizeof(double) * (size_t)nf);
  p->G = calloc((size_t)nf, sizeof(double));
  w = malloc(sizeof(double) * (size_t)L);
  seg = fftw_malloc(sizeof(double) * (size_t)L);
  Y = fftw_malloc(sizeof(fftw_complex) * (size_t)nf);
  if (p->omega && p->G && w && seg && Y) {
    pthread_mutex_lock(&planner);
    plan = fftw_plan_dft_r2c_1d((int)L, seg, Y, FFTW_ESTIMATE);
    pthread_mutex_unlock(&planner);
  }
  if (!plan) {
    free(w), fftw_free(seg), fftw_free(Y), ttb_psd_free(p);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for a spectrum of %ld samples", L);
  }
  for (i = 0; i < L; i++) {
    w[i] = 0.5 - 0.5 * cos(TWO_PI * (double)i / (double)L); /* periodic Hann */
    U += w[i] * w[i];
  }
  for (i = 0; i < L - step; i++) cross += w[i] * w[i + step];
  for (s = 0; s * step + L <= n; s++) {
    const double *ys = y + s * step;
    double mean = 0;
    for (i = 0; i < L; i++) mean += ys[i];
    mean /= (double)L;
    for (i = 0; i < L; i++) seg[i] = w[i] * (ys[i] - mean);
    fftw_execute(plan);
    for (j = 0; j < nf; j++) p->G[j] += creal(Y[j]) * creal(Y[j]) + cimag(Y[j]) * cimag(Y[j]);
  }
  p->nfreq = nf;
  p->segments = s;
  for (j = 0; j < nf; j++) {
    double one_sided = j == 0 || j == L / 2 ? 1.0 : 2.0;
    p->omega[j] = TWO_PI * (double)j / ((double)L * dx);
    p->G[j] *= one_sided * dx / (TWO_PI * U * (double)s);
  }
  c = cross * cross / (U * U);
  p->dof = 2.0 * (double)(s * s) / ((double)s + 2.0 * (double)(s - 1) * c);
  pthread_mutex_lock(&planner);
  fftw_destroy_plan(plan);
  pthread_mutex_unlock(&planner);
  free(w);
  fftw_free(seg);
  fftw_free(Y);
  return 0;
}
