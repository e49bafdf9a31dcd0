/*
 * test_irregularity: seeded random track profiles (ttb_irregularity.h)
 * against independent references.
 *
 * 1. The random numbers: ttb_rng_uniform_at against splitmix64's published
 *    test values (Vigna's reference generator: seed 1234567 gives
 *    6457827717110365317, 3203168211198807973, 9817491932198370423), so the
 *    phases are the same on every machine.
 * 2. The spectra: their values at chosen points against the formulas of
 *    docs/irregularity.md worked by hand, and ttb_spectrum_variance (closed
 *    form) against Gauss-Legendre quadrature of ttb_spectrum_psd.
 * 3. A profile (FFT synthesis) against the direct sum of its cosines in long
 *    double at scattered positions: the same to rounding; the same seed
 *    twice gives the same bits.
 * 4. The variance: over one period, the sample variance is the band's
 *    integral of G (Parseval: the lines carry it); over windows of 400 m (of
 *    profiles of period 1000 m) of 100 seeds, the mean square within 4
 *    standard errors of it.
 * 5. The realised spectrum: Welch estimates (Hann, 800 m segments, half
 *    overlap) of 40 seeds averaged, at every frequency inside the band (3
 *    bins from its edges), within the chi-square band of nu = 40 nu_1 degrees
 *    of freedom of the target: at most 5 % + 3 sigma of the bins outside the
 *    95 % band, none beyond 4.5 sigma. (The band is Gaussian noise's; a sum
 *    of lines of fixed amplitude and random phase varies less, for
 *    |sum a_k e^(i phi_k)|^2 has the variance (sum a_k^2)^2 - sum a_k^4.)
 * 6. Seeds independent: the correlation of profiles of seeds s and s + 1
 *    over a period has mean 0 and the standard deviation of a sum of
 *    independent random-phase terms, sqrt(sum b_k^2 / 2) / sum b_k with
 *    b_k = a_k^2 / 2; left and right rails alike at correlation 0, and of
 *    mean rho at rho = 0.6.
 * 7. Bad options: a non-positive amplitude, a band not ordered, a spacing
 *    too coarse, a correlation beyond 1: each refused, naming it.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_irregularity.h"
#include "ttb_psd.h"
#include "ttb_random.h"

#define TWO_PI 6.283185307179586

static void check_random(void) {
  static const uint64_t ref[3] = {6457827717110365317ULL, 3203168211198807973ULL,
                                  9817491932198370423ULL};
  ttb_rng r;
  int n;
  ttb_rng_seed(&r, 1234567);
  for (n = 0; n < 3; n++) {
    double want = ((double)(ref[n] >> 11) + 0.5) / 9007199254740992.0;
    CHECK(ttb_rng_uniform_at(1234567, (uint64_t)n) == want);
    CHECK(ttb_rng_uniform(&r) == want);
  }
}

/* The integral of the spectrum over [lo, hi] by 64-point Gauss-Legendre on
   each of 200 logarithmic pieces. */
static double quadrature(const ttb_spectrum *s, double lo, double hi) {
  static double x[16], w[16];
  double sum = 0;
  int piece, i;
  if (w[0] == 0) { /* 16 nodes on [-1, 1] by Newton on P_16 */
    for (i = 0; i < 16; i++) {
      double z = cos((TWO_PI / 2) * (i + 0.75) / 16.5), p1, p2, p3, pp;
      int j, it;
      for (it = 0; it < 100; it++) {
        p1 = 1, p2 = 0;
        for (j = 1; j <= 16; j++) p3 = p2, p2 = p1, p1 = ((2 * j - 1) * z * p2 - (j - 1) * p3) / j;
        pp = 16 * (z * p1 - p2) / (z * z - 1);
        z -= p1 / pp;
      }
      x[i] = z, w[i] = 2 / ((1 - z * z) * pp * pp);
    }
  }
  for (piece = 0; piece < 200; piece++) {
    double a = lo * pow(hi / lo, piece / 200.0), b = lo * pow(hi / lo, (piece + 1) / 200.0);
    for (i = 0; i < 16; i++)
      sum += w[i] * (b - a) / 2 * ttb_spectrum_psd(s, (a + b) / 2 + (b - a) / 2 * x[i]);
  }
  return sum;
}

static void check_spectra(void) {
  static const char *const names[] = {"paper", "german-low", "german-high", "fra1", "fra2",
                                      "fra3", "fra4", "fra5", "fra6"};
  ttb_spectrum s;
  ttb_error e;
  int i;
  /* by hand: german-low at W = 1 rad/m, 4.032e-7 * 0.8246^2 / ((1 + 0.0206^2) (1 + 0.8246^2)) */
  CHECK_INT(ttb_spectrum_named("german-low", &s, &e), 0);
  CHECK_NEAR(ttb_spectrum_psd(&s, 1.0), 1.6312580e-7, 1e-14);
  /* fra1 at W = 0.5: 0.25 * 1.2107e-4 * 0.8245^2 / (0.25 (0.25 + 0.8245^2)) m^2/(rad/m) */
  CHECK_INT(ttb_spectrum_named("fra1", &s, &e), 0);
  CHECK_NEAR(ttb_spectrum_psd(&s, 0.5), 8.8517309e-5, 1e-12);
  /* the paper's eq. 10 with w_0 = 1/(2 pi): 2 A_r w_0^2 / W^2, A_r = 4.032e-7 / (2 w_0^2) */
  CHECK_INT(ttb_spectrum_named("paper", &s, &e), 0);
  CHECK_NEAR(s.A, 4.032e-7 * TWO_PI * TWO_PI / 2, 1e-18);
  CHECK_NEAR(ttb_spectrum_psd(&s, 2.0), 4.032e-7 / 4, 1e-20);
  for (i = 0; i < 9; i++) {
    double q, v;
    CHECK_INT(ttb_spectrum_named(names[i], &s, &e), 0);
    v = ttb_spectrum_variance(&s, TWO_PI / 120, TWO_PI / 1);
    q = quadrature(&s, TWO_PI / 120, TWO_PI / 1);
    printf("%-12s variance over 1..120 m: closed form %.10e, quadrature %.10e m^2 (RMS %.3f mm)\n",
           names[i], v, q, 1e3 * sqrt(v));
    CHECK_NEAR(v, q, 1e-12 * q);
  }
  CHECK(ttb_spectrum_named("german", &s, &e) != 0);
  CHECK_CONTAINS(e.msg, "unknown spectrum 'german' (paper, german-low");
}

static void options(ttb_irregularity_opts *o, const char *spectrum, double length, uint64_t seed) {
  ttb_irregularity_defaults(o);
  ttb_spectrum_named(spectrum, &o->spectrum, NULL);
  o->lambda_min = 2, o->lambda_max = 50, o->dx = 0.25, o->length = length, o->seed = seed;
}

/* The direct sum of r's lines at x, in long double (the phases as in the header). */
static long double direct(const ttb_irregularity_opts *o, const ttb_irregularity *r, int rail,
                          double x) {
  long double sum = 0;
  long k;
  for (k = r->k_lo; k <= r->k_hi; k++) {
    long double w = (long double)k * r->domega;
    double lo = fmax(TWO_PI / o->lambda_max, (k - 0.5) * r->domega);
    double hi = fmin(TWO_PI / o->lambda_min, (k + 0.5) * r->domega);
    long double a = sqrtl(2 * (long double)ttb_spectrum_variance(&o->spectrum, lo, hi));
    long double phi = 6.28318530717958647692L * ttb_rng_uniform_at(o->seed, 2 * (uint64_t)k + rail);
    sum += a * cosl(w * x - phi);
  }
  return sum;
}

static void check_synthesis(void) {
  ttb_irregularity_opts o;
  ttb_irregularity r, again;
  ttb_error e;
  double worst = 0, var = 0;
  long j;
  options(&o, "german-high", 500, 7);
  o.x0 = -31.3;
  CHECK_INT(ttb_irregularity_generate(&o, &r, &e), 0);
  CHECK_INT(ttb_irregularity_generate(&o, &again, &e), 0);
  CHECK(memcmp(r.rail[0], again.rail[0], sizeof(double) * (size_t)r.n) == 0);
  CHECK(memcmp(r.rail[1], again.rail[1], sizeof(double) * (size_t)r.n) == 0);
  for (j = 0; j < r.n; j += 97) {
    int rail;
    for (rail = 0; rail < 2; rail++)
      worst = fmax(worst, fabs(r.rail[rail][j] - (double)direct(&o, &r, rail, r.x0 + j * r.dx)));
  }
  printf("FFT synthesis against the direct sum: largest difference %.2e m (RMS %.3e m)\n", worst,
         sqrt(r.variance));
  CHECK(worst < 1e-12 * sqrt(r.variance));
  CHECK_INT(r.k_lo, (long)floor(r.period / 50 + 0.5));
  CHECK(r.k_lo >= 8);
  ttb_irregularity_free(&again);
  ttb_irregularity_free(&r);

  /* one whole period: Parseval */
  options(&o, "fra4", 400, 3);
  CHECK_INT(ttb_irregularity_generate(&o, &r, &e), 0);
  CHECK_NEAR(r.period, 400, 1e-9);
  for (j = 0; j + 1 < r.n; j++) var += r.rail[0][j] * r.rail[0][j];
  var /= (double)(r.n - 1);
  printf("variance over a period %.10e, the band's integral %.10e m^2\n", var,
         ttb_spectrum_variance(&o.spectrum, TWO_PI / 50, TWO_PI / 2));
  CHECK_NEAR(var, ttb_spectrum_variance(&o.spectrum, TWO_PI / 50, TWO_PI / 2), 1e-12 * var);
  CHECK_NEAR(r.variance, var, 1e-12 * var);
  ttb_irregularity_free(&r);
}

static void check_window_variance(void) {
  enum { WINDOW = 1600 }; /* 400 m of 0.25 m */
  const int seeds = 100;
  ttb_irregularity_opts o;
  ttb_irregularity r;
  ttb_error e;
  double target, sum = 0, sum2 = 0, mean, se;
  int s;
  long j;
  for (s = 0; s < seeds; s++) {
    double v = 0;
    options(&o, "german-low", 1000, 100 + (uint64_t)s);
    o.lambda_max = 40;
    CHECK_INT(ttb_irregularity_generate(&o, &r, &e), 0); /* period 1000 m, window 400 m */
    for (j = 0; j < WINDOW; j++) v += r.rail[0][j] * r.rail[0][j];
    v /= WINDOW;
    sum += v, sum2 += v * v;
    ttb_irregularity_free(&r);
  }
  target = ttb_spectrum_variance(&o.spectrum, TWO_PI / 40, TWO_PI / 2);
  mean = sum / seeds;
  se = sqrt((sum2 / seeds - mean * mean) / (seeds - 1));
  printf("sample variance over 400 m, %d seeds: %.5e +- %.2e m^2, the band's %.5e\n", seeds, mean,
         se, target);
  CHECK(fabs(mean - target) < 4 * se);
}

static void check_psd(void) {
  const int seeds = 40;
  const long seg = 3200; /* 800 m at 0.25 m */
  ttb_irregularity_opts o;
  ttb_irregularity r;
  ttb_psd p;
  ttb_error e;
  double *mean = NULL, *omega = NULL, nu = 0, sigma, worst = 0, bias = 0;
  long j, nf = 0, inside = 0, outside = 0;
  int s;
  for (s = 0; s < seeds; s++) {
    options(&o, "fra5", 6400, 500 + (uint64_t)s);
    CHECK_INT(ttb_irregularity_generate(&o, &r, &e), 0);
    CHECK_INT(ttb_psd_welch(r.rail[s % 2], r.n, r.dx, seg, &p, &e), 0);
    if (!mean) {
      mean = calloc((size_t)(nf = p.nfreq), sizeof(double));
      omega = malloc(sizeof(double) * (size_t)nf);
      memcpy(omega, p.omega, sizeof(double) * (size_t)nf);
    }
    for (j = 0; j < nf; j++) mean[j] += p.G[j] / seeds;
    nu += p.dof;
    ttb_irregularity_free(&r);
    ttb_psd_free(&p);
  }
  sigma = sqrt(2 / nu);
  for (j = 1; j + 1 < nf; j++) {
    double w = omega[j], z;
    if (w < TWO_PI / 50 + 3 * omega[1] || w > TWO_PI / 2 - 3 * omega[1]) continue;
    z = (mean[j] / ttb_spectrum_psd(&o.spectrum, w) - 1) / sigma;
    bias += z * sigma;
    inside++;
    outside += fabs(z) > 1.96;
    worst = fmax(worst, fabs(z));
  }
  printf("Welch over %d seeds (nu = %.0f, sigma %.3f): %ld of %ld bins outside the 95 %% band, "
         "largest |z| %.2f, mean ratio - 1 %.4f\n", seeds, nu, sigma, outside, inside, worst,
         bias / inside);
  CHECK(inside > 300);
  CHECK(outside <= 0.05 * inside + 3 * sqrt(0.05 * 0.95 * inside));
  CHECK(worst < 4.5);
  CHECK(fabs(bias / inside) < 0.01); /* Welch on a smooth G: no bias beyond 4 sd of the mean */
  free(mean);
  free(omega);
}

/* The correlation of a and b (n values) over them. */
static double correlation(const double *a, const double *b, long n) {
  double ab = 0, aa = 0, bb = 0;
  long j;
  for (j = 0; j < n; j++) ab += a[j] * b[j], aa += a[j] * a[j], bb += b[j] * b[j];
  return ab / sqrt(aa * bb);
}

static void check_independence(void) {
  const int pairs = 99;
  ttb_irregularity_opts o;
  ttb_irregularity r, next;
  ttb_error e;
  double sb = 0, sb2 = 0, sd, c, m[3] = {0, 0, 0}, m2[2] = {0, 0};
  long k;
  int s;
  options(&o, "german-high", 400, 1);
  CHECK_INT(ttb_irregularity_generate(&o, &r, &e), 0);
  for (k = r.k_lo; k <= r.k_hi; k++) { /* b_k = the line's variance */
    double lo = fmax(TWO_PI / 50, (k - 0.5) * r.domega), hi = fmin(TWO_PI / 2, (k + 0.5) * r.domega);
    double b = ttb_spectrum_variance(&o.spectrum, lo, hi);
    sb += b, sb2 += b * b;
  }
  sd = sqrt(sb2 / 2) / sb;
  for (s = 1; s <= pairs; s++) {
    o.seed = (uint64_t)s + 1;
    CHECK_INT(ttb_irregularity_generate(&o, &next, &e), 0);
    c = correlation(r.rail[0], next.rail[0], r.n - 1);
    m[0] += c / pairs, m2[0] += c * c / pairs;
    c = correlation(r.rail[0], r.rail[1], r.n - 1);
    m[1] += c / pairs, m2[1] += c * c / pairs;
    ttb_irregularity_free(&r);
    r = next;
  }
  ttb_irregularity_free(&r);
  for (s = 0; s < 2; s++) {
    double var = m2[s] - m[s] * m[s];
    printf("%s: mean correlation %.4f (sd of the mean %.4f), sd %.4f (expected %.4f)\n",
           s ? "left and right rails, one seed" : "seeds s and s + 1", m[s], sd / sqrt(pairs),
           sqrt(var), sd);
    CHECK(fabs(m[s]) < 4 * sd / sqrt(pairs));
    CHECK_BETWEEN(sqrt(var) / sd, 0.7, 1.3);
  }
  o.correlation = 0.6;
  for (s = 0; s < 20; s++) {
    o.seed = 1000 + (uint64_t)s;
    CHECK_INT(ttb_irregularity_generate(&o, &r, &e), 0);
    m[2] += correlation(r.rail[0], r.rail[1], r.n - 1) / 20;
    ttb_irregularity_free(&r);
  }
  printf("correlation 0.6: mean over 20 seeds %.4f\n", m[2]);
  CHECK(fabs(m[2] - 0.6) < 4 * 0.8 * sd / sqrt(20));
}

static void check_bad(void) {
  ttb_irregularity_opts o;
  ttb_irregularity r;
  ttb_error e;
  options(&o, "fra3", 100, 1);
  o.spectrum.A = 0;
  CHECK(ttb_irregularity_generate(&o, &r, &e) != 0);
  CHECK_CONTAINS(e.msg, "spectrum fra3: the amplitude A_v = 0 must be positive");
  options(&o, "paper", 100, 1);
  o.spectrum.A = -1;
  CHECK(ttb_irregularity_check(&o, &e) != 0);
  CHECK_CONTAINS(e.msg, "A_r = -1 must be positive");
  options(&o, "fra3", 100, 1);
  o.lambda_min = 60;
  CHECK(ttb_irregularity_check(&o, &e) != 0);
  CHECK_CONTAINS(e.msg, "band 60 to 50 m");
  o.lambda_min = 0;
  CHECK(ttb_irregularity_check(&o, &e) != 0);
  o.lambda_min = 0.4;
  CHECK(ttb_irregularity_check(&o, &e) != 0);
  CHECK_CONTAINS(e.msg, "spacing 0.25 m: must be positive and below half the shortest");
  options(&o, "fra3", 100, 1);
  o.correlation = 1.5;
  CHECK(ttb_irregularity_check(&o, &e) != 0);
  CHECK_CONTAINS(e.msg, "correlation 1.5");
  o.correlation = 0, o.length = -1;
  CHECK(ttb_irregularity_check(&o, &e) != 0);
  CHECK_CONTAINS(e.msg, "length -1 m");
}

int main(void) {
  check_random();
  check_spectra();
  check_synthesis();
  check_window_variance();
  check_psd();
  check_independence();
  check_bad();
  return test_report("irregularity");
}
