/* ttb_irregularity.c: track irregularity spectra and seeded profiles of them
   (harmonic sums evaluated by FFTW's inverse real FFT). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_irregularity.h"

#include <complex.h> /* before fftw3.h: fftw_complex is then double complex */
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_random.h"
#include "ttb_number.h"

#define TWO_PI 6.283185307179586
#define MAX_SAMPLES 100000000L /* a profile beyond 1e8 samples is refused */
#define MIN_LINE 8             /* the band starts at line 8 or above */

/* FFTW's planner is not thread-safe (its plans run concurrently): plans are
   made and destroyed under this lock, so sweeps may generate in parallel. */
static pthread_mutex_t planner = PTHREAD_MUTEX_INITIALIZER;

static const ttb_spectrum spectra[] = {
    /* A_r = A_v(german-low) / (2 w_0^2), w_0 = 1/(2 pi) */
    {"paper", TTB_SPECTRUM_PAPER, 4.032e-7 * TWO_PI * TWO_PI / 2, 0, 0, 1 / TWO_PI, 0},
    {"german-low", TTB_SPECTRUM_GERMAN, 4.032e-7, 0.8246, 0.0206, 0, 0},
    {"german-high", TTB_SPECTRUM_GERMAN, 1.080e-6, 0.8246, 0.0206, 0, 0},
    /* A_v in cm^2 rad/m times 1e-4 */
    {"fra1", TTB_SPECTRUM_FRA, 1.2107e-4, 0.8245, 0, 0, 0.25},
    {"fra2", TTB_SPECTRUM_FRA, 1.0181e-4, 0.8245, 0, 0, 0.25},
    {"fra3", TTB_SPECTRUM_FRA, 0.6816e-4, 0.8245, 0, 0, 0.25},
    {"fra4", TTB_SPECTRUM_FRA, 0.5376e-4, 0.8245, 0, 0, 0.25},
    {"fra5", TTB_SPECTRUM_FRA, 0.2095e-4, 0.8245, 0, 0, 0.25},
    {"fra6", TTB_SPECTRUM_FRA, 0.0339e-4, 0.8245, 0, 0, 0.25},
};
#define NSPECTRA ((int)(sizeof spectra / sizeof spectra[0]))

const char *ttb_spectrum_names(void) {
  return "paper, german-low, german-high, fra1, fra2, fra3, fra4, fra5, fra6";
}

int ttb_spectrum_named(const char *name, ttb_spectrum *s, ttb_error *err) {
  int i;
  for (i = 0; i < NSPECTRA; i++)
    if (strcmp(spectra[i].name, name) == 0) return *s = spectra[i], 0;
  return ttb_fail(err, TTB_EINVAL, "unknown spectrum '%.100s' (%s)", name, ttb_spectrum_names());
}

double ttb_spectrum_psd(const ttb_spectrum *s, double w) {
  double w2 = w * w, c2 = s->omega_c * s->omega_c;
  switch (s->family) {
    case TTB_SPECTRUM_PAPER: return 2 * s->A * s->omega_0 * s->omega_0 / w2;
    case TTB_SPECTRUM_GERMAN: return s->A * c2 / ((w2 + s->omega_r * s->omega_r) * (w2 + c2));
    default: return s->k * s->A * c2 / (w2 * (w2 + c2));
  }
}

/* By partial fractions: W_c^2 / ((W^2 + a^2)(W^2 + W_c^2)) = W_c^2 / (W_c^2 - a^2)
   [1 / (W^2 + a^2) - 1 / (W^2 + W_c^2)], and int dW / (W^2 + a^2) = atan(W/a) / a. */
double ttb_spectrum_variance(const ttb_spectrum *s, double lo, double hi) {
  double c = s->omega_c, r = s->omega_r;
  double atan_c = (atan(hi / c) - atan(lo / c)) / c;
  switch (s->family) {
    case TTB_SPECTRUM_PAPER: return 2 * s->A * s->omega_0 * s->omega_0 * (1 / lo - 1 / hi);
    case TTB_SPECTRUM_GERMAN:
      return s->A * c * c / (c * c - r * r) * ((atan(hi / r) - atan(lo / r)) / r - atan_c);
    default: return s->k * s->A * (1 / lo - 1 / hi - atan_c);
  }
}

void ttb_irregularity_defaults(ttb_irregularity_opts *o) {
  memset(o, 0, sizeof *o);
  o->spectrum = spectra[1];
  o->lambda_min = 1;
  o->lambda_max = 120;
  o->length = 200;
  o->dx = 0.05;
  o->seed = 1;
}

static int positive(double v) { return v > 0 && isfinite(v); }

int ttb_irregularity_check(const ttb_irregularity_opts *o, ttb_error *err) {
  const ttb_spectrum *s = &o->spectrum;
  if (!positive(s->A))
    return ttb_fail(err, TTB_EINVAL, "spectrum %s: the amplitude %s = %g must be positive",
                    s->name, s->family == TTB_SPECTRUM_PAPER ? "A_r" : "A_v", s->A);
  if ((s->family != TTB_SPECTRUM_PAPER && !positive(s->omega_c)) ||
      (s->family == TTB_SPECTRUM_GERMAN && !(positive(s->omega_r) && s->omega_r < s->omega_c)) ||
      (s->family == TTB_SPECTRUM_PAPER && !positive(s->omega_0)) ||
      (s->family == TTB_SPECTRUM_FRA && !positive(s->k)))
    return ttb_fail(err, TTB_EINVAL, "spectrum %s: its frequencies (and FRA's k) must be "
                    "positive, Omega_r below Omega_c", s->name);
  if (!(positive(o->lambda_min) && positive(o->lambda_max) && o->lambda_min < o->lambda_max))
    return ttb_fail(err, TTB_EINVAL, "band %g to %g m: the wavelengths must be positive, the "
                    "shortest first", o->lambda_min, o->lambda_max);
  if (!positive(o->dx) || !(o->dx < o->lambda_min / 2))
    return ttb_fail(err, TTB_EINVAL, "spacing %g m: must be positive and below half the "
                    "shortest wavelength (%g m), to carry it", o->dx, o->lambda_min);
  if (!positive(o->length) || !isfinite(o->x0) || o->length / o->dx > MAX_SAMPLES)
    return ttb_fail(err, TTB_EINVAL, "length %g m from x = %g m at %g m: must be positive and "
                    "at most %ld samples", o->length, o->x0, o->dx, MAX_SAMPLES);
  if (!(o->correlation >= -1 && o->correlation <= 1))
    return ttb_fail(err, TTB_EINVAL, "correlation %g of the rails: must lie in [-1, 1]",
                    o->correlation);
  return 0;
}

/* The smallest m' >= m with no prime factor above 7 (a fast FFT size). */
static long smooth_size(long m) {
  for (;; m++) {
    long r = m;
    static const int primes[] = {2, 3, 5, 7};
    int i;
    for (i = 0; i < 4; i++)
      while (r % primes[i] == 0) r /= primes[i];
    if (r == 1) return m;
  }
}

/* The variance line k carries: G's integral over its cell [W_k - dW/2,
   W_k + dW/2] within the band (2 G(W_k) dW to O(dW^2), as eq. 10 has it). */
static double cell_variance(const ttb_irregularity_opts *o, const ttb_irregularity *r, long k) {
  double lo = fmax(TWO_PI / o->lambda_max, ((double)k - 0.5) * r->domega);
  double hi = fmin(TWO_PI / o->lambda_min, ((double)k + 0.5) * r->domega);
  return hi > lo ? ttb_spectrum_variance(&o->spectrum, lo, hi) : 0.0;
}

void ttb_irregularity_free(ttb_irregularity *r) {
  free(r->rail[0]);
  free(r->rail[1]);
  memset(r, 0, sizeof *r);
}

int ttb_irregularity_generate(const ttb_irregularity_opts *o, ttb_irregularity *r,
                              ttb_error *err) {
  const double rho = o->correlation;
  long m, k, j;
  double *y = NULL;
  fftw_complex *Y = NULL;
  fftw_plan plan = NULL;
  int rail, rc;
  memset(r, 0, sizeof *r);
  if ((rc = ttb_irregularity_check(o, err))) return rc;
  m = smooth_size((long)ceil(fmax(o->length, MIN_LINE * o->lambda_max) / o->dx));
  r->n = (long)floor(o->length / o->dx * (1 + 1e-12)) + 1;
  r->x0 = o->x0, r->dx = o->dx;
  r->period = (double)m * o->dx;
  r->domega = TWO_PI / r->period;
  r->k_lo = (long)floor(TWO_PI / o->lambda_max / r->domega + 0.5);
  r->k_hi = (long)floor(TWO_PI / o->lambda_min / r->domega + 0.5);
  if (2 * r->k_hi >= m)
    return ttb_fail(err, TTB_EINVAL, "spacing %g m: too coarse for the shortest wavelength %g m",
                    o->dx, o->lambda_min);
  r->rail[0] = malloc(sizeof(double) * (size_t)r->n);
  r->rail[1] = malloc(sizeof(double) * (size_t)r->n);
  y = fftw_malloc(sizeof(double) * (size_t)m);
  Y = fftw_malloc(sizeof(fftw_complex) * (size_t)(m / 2 + 1));
  if (r->rail[0] && r->rail[1] && y && Y) {
    pthread_mutex_lock(&planner);
    plan = fftw_plan_dft_c2r_1d((int)m, Y, y, FFTW_ESTIMATE);
    pthread_mutex_unlock(&planner);
  }
  if (!plan) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory for a profile of %ld samples", m);
    goto done;
  }
  for (k = r->k_lo; k <= r->k_hi; k++) r->variance += cell_variance(o, r, k);
  for (rail = 0; rail < 2; rail++) {
    memset(Y, 0, sizeof(fftw_complex) * (size_t)(m / 2 + 1));
    for (k = r->k_lo; k <= r->k_hi; k++) { /* Y_k = a_k / 2 e^(i (W_k x0 - phi_k)) */
      double w = (double)k * r->domega, a = sqrt(2 * cell_variance(o, r, k));
      double phi = TWO_PI * ttb_rng_uniform_at(o->seed, 2 * (uint64_t)k + (uint64_t)rail);
      Y[k] = a / 2 * cexp(I * (w * o->x0 - phi));
    }
    fftw_execute(plan);
    for (j = 0; j < r->n; j++) r->rail[rail][j] = y[j % m];
  }
  for (j = 0; j < r->n; j++) r->rail[1][j] = rho * r->rail[0][j] + sqrt(1 - rho * rho) * r->rail[1][j];
done:
  pthread_mutex_lock(&planner);
  if (plan) fftw_destroy_plan(plan);
  pthread_mutex_unlock(&planner);
  fftw_free(y);
  fftw_free(Y);
  if (rc) ttb_irregularity_free(r);
  return rc;
}

const char *ttb_spectrum_describe(const ttb_spectrum *s, char *buf, int size) {
  switch (s->family) {
    case TTB_SPECTRUM_PAPER:
      snprintf(buf, (size_t)size, "%s (eq. 10): G(W) = 2 A_r (W/w_0)^-2, A_r = %.4g m^2/(rad/m), "
               "w_0 = %.4g rad/m", s->name, s->A, s->omega_0);
      break;
    case TTB_SPECTRUM_GERMAN:
      snprintf(buf, (size_t)size, "%s: G(W) = A_v W_c^2 / ((W^2 + W_r^2)(W^2 + W_c^2)), A_v = %.4g "
               "m^2 rad/m, W_c = %.4g rad/m, W_r = %.4g rad/m", s->name, s->A, s->omega_c,
               s->omega_r);
      break;
    default:
      snprintf(buf, (size_t)size, "%s: G(W) = k A_v W_c^2 / (W^2 (W^2 + W_c^2)), k = %.4g, A_v = "
               "%.4g m^2 rad/m (%.4g cm^2 rad/m), W_c = %.4g rad/m", s->name, s->k, s->A,
               s->A * 1e4, s->omega_c);
  }
  return buf;
}

/* The RMS of the n values of y. */
static double rms(const double *y, long n) {
  double s = 0;
  long j;
  for (j = 0; j < n; j++) s += y[j] * y[j];
  return sqrt(s / (double)n);
}

int ttb_irregularity_write(const char *path, const ttb_irregularity_opts *o,
                           const ttb_irregularity *r, const char *const *names, int nrails,
                           ttb_error *err) {
  const double lo = TWO_PI / o->lambda_max, hi = TWO_PI / o->lambda_min;
  ttb_atomic a;
  char text[512];
  long j;
  int c, rc;
  for (j = 1; j < r->n; j++)
    if (!(r->x0 + (double)j * r->dx > r->x0 + (double)(j - 1) * r->dx))
      return ttb_fail(err, TTB_EINVAL, "positions x = %.17g m and the next, %g m on, are the same "
                      "number in double precision: start nearer to 0 or take a coarser spacing",
                      r->x0 + (double)(j - 1) * r->dx, r->dx);
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fprintf(a.fp, "# ttb irregularity: %s; one-sided, per rad/m\n",
          ttb_spectrum_describe(&o->spectrum, text, sizeof text));
  fprintf(a.fp, "# band %g to %g m (W = %.6g to %.6g rad/m): lines %ld to %ld of dW = %.6g rad/m "
          "(N = %ld, period %g m); seed %llu; rails' correlation %g\n", o->lambda_min,
          o->lambda_max, lo, hi, r->k_lo, r->k_hi, r->domega, r->k_hi - r->k_lo + 1, r->period,
          (unsigned long long)o->seed, o->correlation);
  fprintf(a.fp, "# RMS over the band: target %.6g m; this profile:", sqrt(ttb_spectrum_variance(
          &o->spectrum, lo, hi)));
  for (c = 0; c < nrails; c++) fprintf(a.fp, " %s %.6g m", names[c], rms(r->rail[c], r->n));
  fputs("\nx [m]", a.fp);
  for (c = 0; c < nrails; c++) fprintf(a.fp, ",%s [m]", names[c]);
  fputc('\n', a.fp);
  for (j = 0; j < r->n; j++) {
    fputs(ttb_number_text(r->x0 + (double)j * r->dx, text, sizeof text), a.fp);
    for (c = 0; c < nrails; c++) fprintf(a.fp, ",%.10g", r->rail[c][j]);
    fputc('\n', a.fp);
  }
  return ttb_atomic_commit(&a, err);
}
