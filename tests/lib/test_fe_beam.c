/*
 * test_fe_beam: the finite-element modes of continuous beams (ttb_fe_beam.h)
 * against the closed forms of Euler-Bernoulli beams, w'''' EI = omega^2 mu w,
 * omega = (beta L)^2 sqrt(EI / (mu L^4)):
 *   - one simply supported span: beta_j L = j pi, modal mass mu L / 2 of the
 *     shape sin(j pi x/L) (largest deflection 1: m_j / phi_j(x_peak)^2
 *     whatever the scale);
 *   - two equal simply supported spans, continuous over the middle support:
 *     mode 1 is a span's first sine mode antisymmetric about the middle
 *     (beta L = pi), mode 2 the symmetric one, each span then pinned-fixed,
 *     tan(beta L) = tanh(beta L), beta L = 3.9266: f_2 / f_1 = 1.5622;
 *   - a beam fixed at both ends: cos(beta L) cosh(beta L) = 1, beta L =
 *     4.7300, 7.8532, 10.9956, 14.1372;
 *   - the same beam on very stiff elastic supports tends to it.
 * The characteristic equations are solved here by bisection. The elements
 * converge as l^4 (omega_h / omega - 1 = (beta l)^4 / 1440 to leading
 * order), checked: the error of mode 4 falls 16-fold from 20 to 40 elements;
 * with 100 per span it is below 2e-7 for the modes checked (and rounding,
 * eps times the condition of K, about 5e-8), which must agree to 1e-6
 * (frequencies, modal masses, shapes).
 */
#include <math.h>
#include <stdio.h>

#include "test_util.h"
#include "ttb_fe_beam.h"

#define PI 3.14159265358979323846

static const double EI = 2.1e11 * 0.6, mu = 12000, L = 30;

/* The root of f in [a, b] (f changes sign there). */
static double bisect(double (*f)(double), double a, double b) {
  int i;
  for (i = 0; i < 200; i++) {
    double c = (a + b) / 2;
    if ((f(a) < 0) == (f(c) < 0)) a = c;
    else b = c;
  }
  return (a + b) / 2;
}

static double pinned_fixed(double x) { return tan(x) - tanh(x); }
static double fixed_fixed(double x) { return cos(x) * cosh(x) - 1; }

static double freq(double betaL, double span) {
  return betaL * betaL * sqrt(EI / (mu * pow(span, 4))) / (2 * PI);
}

static int modes(int nspan, const double *spans, const ttb_support *sup, int elements, int n,
                 ttb_fe_modes *md) {
  ttb_fe_beam b = {nspan, spans, sup, EI, mu, elements};
  ttb_error err;
  static ttb_fe_beam keep[8];
  static int nkeep;
  keep[nkeep % 8] = b;
  if (ttb_fe_beam_modes(&keep[nkeep++ % 8], n, md, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  return 0;
}

static void simply_supported(void) {
  const double span[1] = {L};
  const ttb_support sup[2] = {{TTB_PINNED, 0, 0}, {TTB_PINNED, 0, 0}};
  ttb_fe_modes md;
  int j;
  if (modes(1, span, sup, 100, 4, &md)) return;
  for (j = 0; j < 4; j++) {
    printf("simply supported mode %d: f %.10g Hz (closed form %.10g), m / phi(peak)^2 %.10g kg "
           "(%.10g)\n", j + 1, md.f[j], freq((j + 1) * PI, L),
           md.m[j] / pow(ttb_fe_shape(&md, j, L / (2 * (j + 1))), 2), mu * L / 2);
    CHECK_NEAR(md.f[j] / freq((j + 1) * PI, L), 1, 1e-6);
    /* the modal mass belongs to the shapes' scale: m_j / phi_j(x)^2 does not */
    CHECK_NEAR(md.m[j] / pow(ttb_fe_shape(&md, j, L / (2 * (j + 1))), 2) / (mu * L / 2), 1, 1e-6);
  }
  CHECK_NEAR(ttb_fe_shape(&md, 0, L / 3), sin(PI / 3), 1e-6); /* mode 1 peaks at a node */
  CHECK_INT(ttb_fe_shape(&md, 0, L + 1) == 0.0, 1);
  ttb_fe_modes_free(&md);
}

static void two_spans(void) {
  const double span[2] = {L, L};
  const ttb_support sup[3] = {{TTB_PINNED, 0, 0}, {TTB_PINNED, 0, 0}, {TTB_PINNED, 0, 0}};
  const double b2 = bisect(pinned_fixed, PI + 0.1, 1.5 * PI - 0.01);
  ttb_fe_modes md;
  if (modes(2, span, sup, 100, 2, &md)) return;
  printf("two equal spans: f1 %.10g Hz (%.10g), f2 %.10g Hz (%.10g), f2/f1 %.6f (closed form "
         "%.6f, beta L = %.6f)\n", md.f[0], freq(PI, L), md.f[1], freq(b2, L), md.f[1] / md.f[0],
         b2 * b2 / (PI * PI), b2);
  CHECK_NEAR(md.f[0] / freq(PI, L), 1, 1e-6);
  CHECK_NEAR(md.f[1] / freq(b2, L), 1, 1e-6);
  CHECK_NEAR(md.f[1] / md.f[0], 1.5622, 5e-5);
  /* mode 1 antisymmetric, mode 2 symmetric about the middle support */
  CHECK_NEAR(ttb_fe_shape(&md, 0, L / 2) + ttb_fe_shape(&md, 0, 1.5 * L), 0, 1e-6);
  CHECK_NEAR(ttb_fe_shape(&md, 1, L / 3) - ttb_fe_shape(&md, 1, 2 * L - L / 3), 0, 1e-6);
  ttb_fe_modes_free(&md);
}

static void fixed_ends(void) {
  const double span[1] = {L};
  const ttb_support sup[2] = {{TTB_FIXED, 0, 0}, {TTB_FIXED, 0, 0}};
  const ttb_support stiff[2] = {{TTB_ELASTIC, 1e15, 1e17}, {TTB_ELASTIC, 1e15, 1e17}};
  ttb_fe_modes md, coarse, fine, sp;
  double e20, e40;
  int j;
  if (modes(1, span, sup, 100, 4, &md) || modes(1, span, sup, 20, 4, &coarse) ||
      modes(1, span, sup, 40, 4, &fine) || modes(1, span, stiff, 100, 4, &sp))
    return;
  for (j = 0; j < 4; j++) {
    double bL = bisect(fixed_fixed, (j + 1.5) * PI - 0.3, (j + 1.5) * PI + 0.3);
    printf("fixed-fixed mode %d: beta L %.6f, f %.10g Hz (closed form %.10g), elastic supports "
           "%.10g Hz\n", j + 1, bL, md.f[j], freq(bL, L), sp.f[j]);
    CHECK_NEAR(md.f[j] / freq(bL, L), 1, 1e-6);
    CHECK_NEAR(sp.f[j] / md.f[j], 1, 1e-5);
    if (j == 3) {
      e20 = coarse.f[j] / freq(bL, L) - 1, e40 = fine.f[j] / freq(bL, L) - 1;
      printf("mode 4 error: 20 elements %.3e, 40 elements %.3e, ratio %.2f (l^4: 16)\n", e20, e40,
             e20 / e40);
      CHECK_BETWEEN(e20 / e40, 14, 18);
    }
  }
  ttb_fe_modes_free(&md);
  ttb_fe_modes_free(&coarse);
  ttb_fe_modes_free(&fine);
  ttb_fe_modes_free(&sp);
}

static void bad(void) {
  const double span[1] = {L};
  const ttb_support free_ends[2] = {{TTB_FREE, 0, 0}, {TTB_FREE, 0, 0}};
  ttb_fe_beam b = {1, span, free_ends, EI, mu, 10};
  ttb_fe_modes md;
  ttb_error err;
  CHECK_INT(ttb_fe_beam_modes(&b, 2, &md, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "rigid body");
  printf("free ends: %s\n", err.msg);
}

int main(void) {
  simply_supported();
  two_spans();
  fixed_ends();
  bad();
  return test_report("fe_beam");
}
