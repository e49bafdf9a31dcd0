/* ttb_en1991.c: the EN 1991-2 / EN 1990 A2 numbers of a dynamic check (ttb_en1991.h). */
#include "ttb_en1991.h"

#include <math.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static const char *const structure_names[TTB_EN_NSTRUCTURES] = {
    "steel_composite", "prestressed_concrete", "reinforced_concrete"};

const char *ttb_en_structure_name(ttb_en_structure s) {
  return s >= 0 && s < TTB_EN_NSTRUCTURES ? structure_names[s] : "?";
}

int ttb_en_structure_of(const char *name) {
  int s;
  for (s = 0; s < TTB_EN_NSTRUCTURES; s++)
    if (strcmp(name, structure_names[s]) == 0) return s;
  return -1;
}

double ttb_en_damping(ttb_en_structure s, double L) {
  /* Table 6.6 in per cent: base value for L >= 20 m and its growth per metre below */
  static const double base[TTB_EN_NSTRUCTURES] = {0.5, 1.0, 1.5};
  static const double slope[TTB_EN_NSTRUCTURES] = {0.125, 0.07, 0.07};
  double zeta = base[s] + (L < 20.0 ? slope[s] * (20.0 - L) : 0.0);
  return zeta / 100.0;
}

double ttb_en_extra_damping(double L) {
  double num, den;
  if (!(L < 30.0)) return 0.0;
  num = 0.0187 * L - 0.00064 * L * L;
  den = 1.0 - 0.0441 * L - 0.0044 * L * L + 0.000255 * L * L * L;
  return num / den / 100.0;
}

static double clamp(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

double ttb_en_phi2(double L_phi) { return clamp(1.44 / (sqrt(L_phi) - 0.2) + 0.82, 1.0, 1.67); }
double ttb_en_phi3(double L_phi) { return clamp(2.16 / (sqrt(L_phi) - 0.2) + 0.73, 1.0, 2.0); }

double ttb_en_acceleration_limit(int ballasted) { return ballasted ? 3.5 : 5.0; }

const char *ttb_en_comfort_level(double b) {
  return b <= 1.0 ? "very good" : b <= 1.3 ? "good" : b <= 2.0 ? "acceptable" : "not acceptable";
}

double ttb_en_frequency(int i, double L, double EI, double mu) {
  return (double)(i * i) * PI / (2.0 * L * L) * sqrt(EI / mu);
}

int ttb_en_modes(double L, double EI, double mu, double *f_max) {
  double n0 = ttb_en_frequency(1, L, EI, mu), top = 30.0;
  int m = 3;
  if (1.5 * n0 > top) top = 1.5 * n0;
  if (ttb_en_frequency(3, L, EI, mu) > top) top = ttb_en_frequency(3, L, EI, mu);
  while (ttb_en_frequency(m + 1, L, EI, mu) <= top) m++;
  if (f_max) *f_max = top;
  return m;
}

/* sum_i phi_i(L/2) phi_i(x) / (i pi / L)^4 over i = 1..modes: the modal
   flexibility at midspan for a unit force at x (times 1/EI), with
   sin(i theta) by the recurrence s_i = 2 cos(theta) s_(i-1) - s_(i-2). */
static double flexibility(double L, int modes, double x) {
  double theta = PI * x / L, c2 = 2.0 * cos(theta), s_prev = 0.0, s = sin(theta), sum = 0.0;
  int i;
  for (i = 1; i <= modes; i++) {
    double k = i * PI / L, mid = (i % 2) ? ((i / 2) % 2 ? -1.0 : 1.0) : 0.0; /* sin(i pi/2) */
    double next = c2 * s - s_prev;
    sum += mid * s / (k * k * k * k);
    s_prev = s, s = next;
  }
  return 2.0 / L * sum;
}

double ttb_en_static_midspan(double L, double EI, int modes, const double *x, const double *P,
                             int n) {
  double w = 0.0;
  int k;
  for (k = 0; k < n; k++)
    if (x[k] >= 0.0 && x[k] <= L && P[k] != 0.0) w += P[k] * flexibility(L, modes, x[k]);
  return w / EI;
}

double ttb_en_static_crossing(double L, double EI, int modes, const double *s, const double *P,
                              int n, double dx) {
  double front, best = 0.0, end = L + (n > 0 ? s[n - 1] : 0.0);
  long j, steps = (long)ceil(end / dx);
  for (j = 0; j <= steps; j++) {
    double w = 0.0;
    int k;
    front = j * dx;
    for (k = 0; k < n; k++) {
      double x = front - s[k];
      if (x >= 0.0 && x <= L && P[k] != 0.0) w += P[k] * flexibility(L, modes, x);
    }
    if (w / EI > best) best = w / EI;
  }
  return best;
}

/* Exact midspan deflection under a point force F at a (0 <= a <= L). */
static double point_midspan(double L, double EI, double F, double a) {
  if (a > L / 2.0) a = L - a;
  if (a < 0.0) return 0.0;
  return F * a * (3.0 * L * L - 4.0 * a * a) / (48.0 * EI);
}

double ttb_en_lm71_midspan(double L, double EI) {
  static const double axle[4] = {-2.4, -0.8, 0.8, 2.4}; /* from midspan [m] */
  const double Q = 250e3, q = 80e3, c = L / 2.0 - 3.2;  /* c: loaded length from a support */
  double w = 0.0;
  int k;
  for (k = 0; k < 4; k++) {
    double a = L / 2.0 + axle[k];
    if (a >= 0.0 && a <= L) w += point_midspan(L, EI, Q, a);
  }
  /* the distributed load on [0, c] and [L - c, L]: 2 int_0^c q a (3 L^2 - 4 a^2) / (48 EI) da */
  if (c > 0.0) w += q * (3.0 * L * L * c * c - 2.0 * c * c * c * c) / (48.0 * EI);
  return w;
}
