/*
 * test_en1991: the EN 1991-2 / EN 1990 A2 numbers of a check (ttb_en1991.h)
 * against values worked out here from the standard's formulas, and the static
 * deflections against second methods; the HSLM-A table as ttb check reads it
 * (models/ttb/en1991/hslm.lua through the sandbox) against Table E.1 and Figure E.1
 * written out here.
 */
#include <math.h>
#include <stdio.h>

#include "test_util.h"
#include "ttb_check_file.h"
#include "ttb_en1991.h"

static void damping(void) {
  /* Table 6.6 [%]: 0.5 + 0.125 (20 - L), 1.0 + 0.07 (20 - L), 1.5 + 0.07 (20 - L) below 20 m */
  CHECK_NEAR(ttb_en_damping(TTB_EN_STEEL_COMPOSITE, 10), 0.0175, 1e-15);
  CHECK_NEAR(ttb_en_damping(TTB_EN_STEEL_COMPOSITE, 25), 0.005, 1e-15);
  CHECK_NEAR(ttb_en_damping(TTB_EN_PRESTRESSED_CONCRETE, 10), 0.017, 1e-15);
  CHECK_NEAR(ttb_en_damping(TTB_EN_PRESTRESSED_CONCRETE, 20), 0.010, 1e-15);
  CHECK_NEAR(ttb_en_damping(TTB_EN_REINFORCED_CONCRETE, 5), 0.0255, 1e-15);
  CHECK_NEAR(ttb_en_damping(TTB_EN_REINFORCED_CONCRETE, 40), 0.015, 1e-15);
  /* (6.13): L = 10: (0.187 - 0.064) / (1 - 0.441 - 0.44 + 0.255) = 0.123 / 0.374 % */
  CHECK_NEAR(ttb_en_extra_damping(10), 0.123 / 0.374 / 100, 1e-15);
  /* L = 20: (0.374 - 0.256) / (1 - 0.882 - 1.76 + 2.04) = 0.118 / 0.398 % */
  CHECK_NEAR(ttb_en_extra_damping(20), 0.118 / 0.398 / 100, 1e-15);
  CHECK_NEAR(ttb_en_extra_damping(30), 0.0, 0.0);
  CHECK_NEAR(ttb_en_extra_damping(45), 0.0, 0.0);
}

static void factors(void) {
  double s20 = sqrt(20.0);
  CHECK_NEAR(ttb_en_phi2(20), 1.44 / (s20 - 0.2) + 0.82, 1e-15); /* 1.157 */
  CHECK_NEAR(ttb_en_phi3(20), 2.16 / (s20 - 0.2) + 0.73, 1e-15); /* 1.236 */
  CHECK_NEAR(ttb_en_phi2(1), 1.67, 0.0);  /* 1.44 / 0.8 + 0.82 = 2.62, capped */
  CHECK_NEAR(ttb_en_phi3(1), 2.0, 0.0);   /* 3.43, capped */
  CHECK_NEAR(ttb_en_phi2(400), 1.0, 0.0); /* 0.893, at least 1 */
  CHECK_NEAR(ttb_en_phi3(400), 1.0, 0.0);
  CHECK_NEAR(ttb_en_acceleration_limit(1), 3.5, 0.0);
  CHECK_NEAR(ttb_en_acceleration_limit(0), 5.0, 0.0);
  CHECK(strcmp(ttb_en_comfort_level(0.9), "very good") == 0);
  CHECK(strcmp(ttb_en_comfort_level(1.2), "good") == 0);
  CHECK(strcmp(ttb_en_comfort_level(1.9), "acceptable") == 0);
  CHECK(strcmp(ttb_en_comfort_level(2.1), "not acceptable") == 0);
}

static void modes(void) {
  /* n_i = i^2 pi / (2 L^2) sqrt(EI / mu); EI chosen for n_0 = 4 and 1.5 Hz at L = 20 m */
  double L = 20, mu = 1e4, f;
  double EI4 = mu * pow(2 * L * L * 4.0 / M_PI, 2), EI15 = mu * pow(2 * L * L * 1.5 / M_PI, 2);
  CHECK_NEAR(ttb_en_frequency(1, L, EI4, mu), 4.0, 1e-12);
  CHECK_INT(ttb_en_modes(L, EI4, mu, &f), 3); /* n_3 = 36 Hz bounds them: 4, 16, 36 */
  CHECK_NEAR(f, 36.0, 1e-10);
  CHECK_INT(ttb_en_modes(L, EI15, mu, &f), 4); /* 30 Hz: 1.5, 6, 13.5, 24 */
  CHECK_NEAR(f, 30.0, 0.0);
}

/* The midspan deflection under a force P at a, P a (3 L^2 - 4 a^2) / (48 EI),
   integrated over LM71's distributed load by the midpoint rule. */
static double lm71_numeric(double L, double EI) {
  double w = 0, h = 1e-4, x;
  static const double axle[4] = {-2.4, -0.8, 0.8, 2.4};
  int k;
  for (k = 0; k < 4; k++) {
    double a = fmin(L / 2 + axle[k], L / 2 - axle[k]);
    if (a >= 0) w += 250e3 * a * (3 * L * L - 4 * a * a) / (48 * EI);
  }
  for (x = h / 2; x < L / 2 - 3.2; x += h) w += 2 * 80e3 * h * x * (3 * L * L - 4 * x * x) / (48 * EI);
  return w;
}

static void deflections(void) {
  double L = 20, EI = 1e10, x = 10, P = 1e5, x3[3] = {5, 10, 15}, P3[3] = {1e5, 1e5, 1e5};
  double s[2] = {0, 3}, P2[2] = {1e5, 1e5};
  /* a force at midspan in many modes: P L^3 / (48 EI) (the series converges as i^-4) */
  CHECK_NEAR(ttb_en_static_midspan(L, EI, 99, &x, &P, 1), P * L * L * L / (48 * EI), 1e-6 * P * L * L * L / (48 * EI));
  /* one mode: 2 P L^3 / (pi^4 EI) */
  CHECK_NEAR(ttb_en_static_midspan(L, EI, 1, &x, &P, 1), 2 * P * L * L * L / (pow(M_PI, 4) * EI), 1e-12);
  /* three forces at the quarter points and midspan: (11/768 * 2 + 1/48) P L^3 / EI */
  CHECK_NEAR(ttb_en_static_midspan(L, EI, 99, x3, P3, 3),
             (2 * 11.0 / 768 + 1.0 / 48) * P * L * L * L / EI, 1e-5 * P * L * L * L / EI);
  /* two forces 3 m apart crossing: the largest when they straddle midspan, a = 8.5 m */
  CHECK_NEAR(ttb_en_static_crossing(L, EI, 99, s, P2, 2, 0.01),
             2 * P * 8.5 * (3 * L * L - 4 * 8.5 * 8.5) / (48 * EI), 1e-5 * P * L * L * L / EI);
  CHECK_NEAR(ttb_en_lm71_midspan(20, EI), lm71_numeric(20, EI), 1e-8 * lm71_numeric(20, EI));
  CHECK_NEAR(ttb_en_lm71_midspan(5, EI), lm71_numeric(5, EI), 1e-12);
  CHECK_NEAR(ttb_en_lm71_midspan(100, EI), lm71_numeric(100, EI), 1e-8 * lm71_numeric(100, EI));
}

/* Table E.1 and Figure E.1 as the check reads them. */
static void trains(void) {
  static const int N[10] = {18, 17, 16, 15, 14, 13, 13, 12, 11, 11};
  static const double D[10] = {18, 19, 20, 21, 22, 23, 24, 25, 26, 27};
  static const double d[10] = {2.0, 3.5, 2.0, 3.0, 2.0, 2.0, 2.0, 2.5, 2.0, 2.0};
  static const double P[10] = {170, 200, 180, 190, 170, 180, 190, 190, 210, 210};
  ttb_hslm_train tr[TTB_HSLM_TRAINS];
  ttb_error err;
  int j;
  CHECK_INT(ttb_hslm_load(TTB_MODELS_DIR, tr, &err), TTB_OK);
  for (j = 0; j < 10; j++) {
    int n = tr[j].naxles;
    CHECK_INT(tr[j].N, N[j]);
    CHECK_NEAR(tr[j].D, D[j], 0.0);
    CHECK_NEAR(tr[j].d, d[j], 0.0);
    CHECK_NEAR(tr[j].P, 1e3 * P[j], 0.0);
    CHECK_INT(n, 2 * N[j] + 14);
    /* power car 3, 11, 3 m; 2 x 3.525 m to the end coach's 3 m bogie; 15 m to the
       first articulated bogie; then bogies of spacing d every D; mirrored */
    CHECK_NEAR(tr[j].x[3], 17.0, 1e-12);
    CHECK_NEAR(tr[j].x[4], 24.05, 1e-12);
    CHECK_NEAR(tr[j].x[6], 42.05, 1e-12);
    CHECK_NEAR(tr[j].x[7] - tr[j].x[6], d[j], 1e-12);
    CHECK_NEAR(tr[j].x[8] - tr[j].x[6], D[j], 1e-12);
    CHECK_NEAR(tr[j].x[n - 1], 84.1 + N[j] * D[j] + d[j], 1e-9);
    CHECK_NEAR(tr[j].x[n - 1] - tr[j].x[n - 4], 17.0, 1e-9);
    CHECK_NEAR(tr[j].x[n - 7] - tr[j].x[n - 8], d[j], 1e-9);
  }
}

int main(void) {
  damping();
  factors();
  modes();
  deflections();
  trains();
  return test_report("en1991");
}
