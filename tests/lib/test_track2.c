/*
 * test_track2: the 3D track of finite elements (TTB_SUB_TRACK2: two rails
 * on sleepers rigid in roll, ttb_substructure.h) against what it must
 * equal, computed here independently:
 *   - symmetric loading: a 3D track whose rails carry equal loads is two 2D
 *     tracks (TTB_SUB_TRACK) with the same per-rail properties and half the
 *     sleeper each (m_s(2D) = m_s(3D) / 2): its rolls stay 0, both rails
 *     deflect as the 2D rail, its sleepers, ballast and both deck lines as
 *     the 2D ones. Checked on the static solution (dense LU) under gravity
 *     and point loads and on the accelerations of a symmetric state
 *     (ttb_sub_accel: M, K, C and the weight at once), over the subgrade
 *     and decks of every layout;
 *   - antisymmetric loading of a single sleeper (rails pinned 0.3 m each
 *     side of it, loads +P right, -P left at the sleeper): by symmetry
 *     w_s = 0, the right rail w = -(left), and by hand
 *       P = (48 EI / L^3 + k_p) w - k_p b_r phi,
 *       2 b_r k_p (w - b_r phi) = 2 b_b^2 k_g phi,
 *     k_g the stiffness in series under a sleeper end (subgrade: k_b, k_f;
 *     BED: k_b, k_d, the deck's 48 EI_d / L_d^3; SPRING and LUMPED: k_b and
 *     the deck's), so
 *       w = P / (48 EI / L^3 + k_p - k_p^2 b_r^2 / (k_p b_r^2 + k_g b_b^2)),
 *       phi = k_p b_r w / (k_p b_r^2 + k_g b_b^2);
 *   - the masses: the vertical ones sum to both rails', the sleepers', both
 *     sides' ballast and both deck lines' (less what rests on the
 *     supports), the weight to -g times that, each roll's mass is I_s;
 *   - the pattern symmetric, K and C symmetric to the bit, Rayleigh per
 *     component (each rail, each deck line its own), the dampers on their
 *     springs, ttb_sub_accel and ttb_sub_static against dense products;
 *   - refused layouts and properties (b_r, b_b, I_s), the message naming
 *     the item.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_dense.h"
#include "ttb_substructure.h"
#include "sub_test_util.h"

static const double B_R = 0.7175, B_B = 0.95; /* half the rail spacing; the ballast springs */

static ttb_sub_props track_props(void) {
  ttb_sub_props pr;
  int k;
  memset(&pr, 0, sizeof pr);
  pr.g = 9.81, pr.EI = 6.625e6, pr.mu = 60.64, pr.a = 0.5, pr.b = 2e-5;
  pr.k_p = 7.8e7, pr.c_p = 5e4, pr.m_s = 340, pr.I_s = 105, pr.k_b = 1.8e8, pr.c_b = 6e4;
  pr.m_b = 530, pr.k_f = 6.5e7, pr.c_f = 3.1e4, pr.k_w = 7.8e7, pr.c_w = 8e4;
  for (k = 0; k < TTB_SUB_MAX_BRIDGES; k++) {
    ttb_sub_deck_props *d = &pr.deck[k];
    d->EI = 3e9 * (k + 1), d->mu = 6e3 + 100 * k, d->a = 0.3, d->b = 1e-3, d->k_d = 1e9 + 1e7 * k;
    d->c_d = 1e5;
  }
  return pr;
}

/* A track over three decks, one of each layout (kind TRACK or TRACK2). */
static ttb_sub_spec decked(ttb_sub_kind kind) {
  ttb_sub_spec s;
  memset(&s, 0, sizeof s);
  s.kind = kind, s.x_a = 0, s.x_b = 24, s.l_s = 0.6, s.sleeper_offset = 0.3;
  s.rail_per_bay = 2, s.ends = TTB_END_PINNED;
  if (kind == TTB_SUB_TRACK2) s.b_r = B_R, s.b_b = B_B;
  s.ndeck = 3;
  s.deck[0] = (ttb_sub_deck){4.0, 10.0, 1, {7.0}, TTB_DECK_BED};
  s.deck[1] = (ttb_sub_deck){12.0, 16.0, 0, {0}, TTB_DECK_SPRING};
  s.deck[2] = (ttb_sub_deck){18.0, 22.0, 0, {0}, TTB_DECK_LUMPED};
  return s;
}

/* The 2D DOF each 3D DOF mirrors (its name without the side: "rail_r_w_4"
   -> "rail_w_4", "ballast_l_3" -> "ballast_3", "deck2_r_theta_1" ->
   "deck2_theta_1"), -1 for a roll; side[i] 0 right, 1 left, -1 neither. */
static int *mirror(const ttb_sub *s3, const ttb_sub *s2, int *side) {
  const int n3 = ttb_sub_ndof(s3), n2 = ttb_sub_ndof(s2);
  int *m = malloc(sizeof *m * (size_t)n3), i, j;
  char (*names)[64] = malloc(sizeof *names * (size_t)n2);
  for (j = 0; j < n2; j++) ttb_sub_dof_name(s2, j, names[j], sizeof names[j]);
  for (i = 0; i < n3; i++) {
    char name[64], plain[64], *p;
    ttb_sub_dof_name(s3, i, name, sizeof name);
    side[i] = -1, m[i] = -1;
    if (!strncmp(name, "sleeper_roll_", 13)) continue;
    strcpy(plain, name);
    if ((p = strstr(plain, "_r_")) || (p = strstr(plain, "_l_"))) {
      side[i] = p[1] == 'l';
      memmove(p, p + 2, strlen(p + 2) + 1);
    }
    for (j = 0; j < n2; j++)
      if (!strcmp(names[j], plain)) m[i] = j;
    CHECK(m[i] >= 0);
  }
  free(names);
  return m;
}

/* Symmetric loading: the 3D track is two 2D tracks with half a sleeper. */
static void test_symmetric(void) {
  ttb_sub_spec s2 = decked(TTB_SUB_TRACK), s3 = decked(TTB_SUB_TRACK2);
  ttb_sub_props p2 = track_props(), p3 = track_props();
  ttb_sub *a = make(&s2), *b = make(&s3);
  const int n2 = ttb_sub_ndof(a), n3 = ttb_sub_ndof(b);
  int *side = malloc(sizeof *side * (size_t)n3), *m = mirror(b, a, side), i, l, k;
  double *w2, *w3, *u2, *u3, *r2 = calloc((size_t)n2, sizeof *r2), *r3 = calloc((size_t)n3, sizeof *r3);
  double worst = 0, scale = 0, roll = 0, fworst = 0;
  const double loads[][3] = {{2.1, -8e4, 0}, {7.45, -1.1e5, 0}, {13.3, -9e4, 0}, {20.0, 2e3, 1}};
  unsigned seed = 11;
  p2.m_s = p3.m_s / 2;
  for (k = 0; k < 3; k++) p3.deck[2 * k] = p3.deck[2 * k + 1] = p2.deck[k];
  w2 = assemble(a, &p2), w3 = assemble(b, &p3);
  CHECK_INT(ttb_sub_nlines(b), 2 + 2 * 3);
  CHECK_INT(n3, 2 * n2); /* a sleeper's two DOFs, the 2D track's two */
  for (k = 0; k < 4; k++) {
    const double x = loads[k][0], f = loads[k][1];
    const int order = (int)loads[k][2];
    ttb_sub_spread(a, 0, order, x, f, r2);
    ttb_sub_spread(b, 0, order, x, f, r3);
    ttb_sub_spread(b, 1, order, x, f, r3);
  }
  u2 = static_solution(a, w2, r2), u3 = static_solution(b, w3, r3);
  for (i = 0; i < n2; i++) scale = fmax(scale, fabs(u2[i]));
  for (i = 0; i < n3; i++) {
    if (m[i] < 0) roll = fmax(roll, fabs(u3[i]) * B_R);
    else worst = fmax(worst, fabs(u3[i] - u2[m[i]]));
  }
  /* the fields along every line: the rails' on 2D line 0, deck k's lines on k */
  for (l = 0; l < 2 + 2 * 3; l++)
    for (i = 0; i <= 480; i++) {
      const double x = 0.05 * i;
      const int l2 = l < 2 ? 0 : 1 + (l - 2) / 2;
      fworst = fmax(fworst, fabs(ttb_sub_field(b, l, 0, x, u3) - ttb_sub_field(a, l2, 0, x, u2)));
    }
  fprintf(stderr, "symmetric static: 3D - 2D %.2e m of %.3e m (relative %.2e), fields %.2e m, "
          "roll x b_r %.2e m\n", worst, scale, worst / scale, fworst, roll);
  CHECK(worst <= 1e-12 * scale);
  CHECK(fworst <= 1e-12 * scale);
  CHECK(roll <= 1e-12 * scale);
  free(u2), free(u3);
  /* accelerations of a symmetric state */
  {
    double *v2 = malloc(sizeof *v2 * (size_t)n2), *d2 = malloc(sizeof *d2 * (size_t)n2);
    double *v3 = calloc((size_t)n3, sizeof *v3), *d3 = calloc((size_t)n3, sizeof *d3);
    double *a2 = malloc(sizeof *a2 * (size_t)n2), *a3 = malloc(sizeof *a3 * (size_t)n3);
    double amax = 0, aworst = 0, aroll = 0;
    for (i = 0; i < n2; i++) v2[i] = 1e-3 * (lcg(&seed) - 0.5), d2[i] = 1e-2 * (lcg(&seed) - 0.5);
    for (i = 0; i < n3; i++)
      if (m[i] >= 0) v3[i] = v2[m[i]], d3[i] = d2[m[i]];
    ttb_sub_accel(a, w2, v2, d2, r2, a2);
    ttb_sub_accel(b, w3, v3, d3, r3, a3);
    for (i = 0; i < n2; i++) amax = fmax(amax, fabs(a2[i]));
    for (i = 0; i < n3; i++) {
      if (m[i] < 0) aroll = fmax(aroll, fabs(a3[i]) * B_R);
      else aworst = fmax(aworst, fabs(a3[i] - a2[m[i]]) / fmax(fabs(a2[m[i]]), 1e-3 * amax));
    }
    fprintf(stderr, "symmetric accel: 3D - 2D relative %.2e (of %.3e m/s^2), roll x b_r %.2e "
            "m/s^2\n", aworst, amax, aroll);
    CHECK(aworst <= 1e-11);
    CHECK(aroll <= 1e-11 * amax);
    free(v2), free(d2), free(v3), free(d3), free(a2), free(a3);
  }
  free(side), free(m), free(w2), free(w3), free(r2), free(r3);
  ttb_sub_free(a), ttb_sub_free(b);
}

/* Antisymmetric loading of one sleeper against the hand solution, over the
   subgrade and on a deck of each layout. */
static void test_antisymmetric(void) {
  const double P = 5e4, L = 0.6, Ld = 0.2;
  int layout;
  for (layout = -1; layout < 3; layout++) {
    ttb_sub_spec s;
    ttb_sub_props pr = track_props();
    ttb_sub *sub;
    double *w, *r, *u, kg, kdeck, wr, phi, we, phie;
    int n, rw, lw, sw, ph;
    memset(&s, 0, sizeof s);
    s.kind = TTB_SUB_TRACK2, s.x_a = 0, s.x_b = L, s.l_s = 0.6, s.sleeper_offset = 0.3;
    s.rail_per_bay = 1, s.ends = TTB_END_PINNED, s.b_r = B_R, s.b_b = B_B;
    if (layout >= 0) s.ndeck = 1, s.deck[0] = (ttb_sub_deck){0.2, 0.4, 0, {0}, (ttb_deck_layout)layout};
    pr.g = 0, pr.deck[1] = pr.deck[0]; /* both deck lines alike: antisymmetric */
    sub = make(&s);
    n = ttb_sub_ndof(sub);
    w = assemble(sub, &pr), r = calloc((size_t)n, sizeof *r);
    ttb_sub_spread(sub, 0, 0, 0.3, P, r);
    ttb_sub_spread(sub, 1, 0, 0.3, -P, r);
    u = static_solution(sub, w, r);
    kdeck = 48 * pr.deck[0].EI / (Ld * Ld * Ld);
    if (layout < 0) kg = 1 / (1 / pr.k_b + 1 / pr.k_f);
    else if (layout == TTB_DECK_BED) kg = 1 / (1 / pr.k_b + 1 / pr.deck[0].k_d + 1 / kdeck);
    else kg = 1 / (1 / pr.k_b + 1 / kdeck);
    {
      const double kr = 48 * pr.EI / (L * L * L), den = pr.k_p * B_R * B_R + kg * B_B * B_B;
      we = P / (kr + pr.k_p - pr.k_p * pr.k_p * B_R * B_R / den);
      phie = pr.k_p * B_R * we / den;
    }
    rw = dof_named(sub, "rail_r_w_1"), lw = dof_named(sub, "rail_l_w_1");
    sw = dof_named(sub, "sleeper_0"), ph = dof_named(sub, "sleeper_roll_0");
    CHECK(rw >= 0 && lw >= 0 && sw >= 0 && ph >= 0);
    wr = u[rw], phi = u[ph];
    fprintf(stderr, "antisymmetric (%s): w %.10e m (hand %.10e, relative %.1e), phi %.10e "
            "(hand %.10e, relative %.1e), w_s %.1e m\n",
            layout < 0 ? "subgrade" : layout == 0 ? "bed" : layout == 1 ? "spring" : "lumped",
            wr, we, wr / we - 1, phi, phie, phi / phie - 1, u[sw]);
    CHECK_NEAR(wr, we, 1e-11 * fabs(we));
    CHECK_NEAR(u[lw], -we, 1e-11 * fabs(we));
    CHECK_NEAR(phi, phie, 1e-11 * fabs(phie));
    CHECK(fabs(u[sw]) <= 1e-11 * fabs(we));
    CHECK_NEAR(ttb_sub_field(sub, 0, 0, 0.3, u), we, 1e-11 * fabs(we));
    free(w), free(r), free(u);
    ttb_sub_free(sub);
  }
}

static void test_mass(void) {
  ttb_sub_spec s = decked(TTB_SUB_TRACK2);
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const int n = ttb_sub_ndof(sub);
  double *w = assemble(sub, &pr), total = 0, weight = 0, expect, rail_held;
  const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
  const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
  int i, k, nsl = 0, nspring = 0, nroll = 0;
  for (i = 0; i < n; i++) {
    char name[64];
    ttb_sub_dof_name(sub, i, name, sizeof name);
    if (ttb_sub_dof_vertical(sub, i)) total += 1 / Minv[i];
    else CHECK(fg[i] == 0);
    if (!strncmp(name, "sleeper_roll_", 13)) {
      nroll++;
      CHECK_NEAR(1 / Minv[i], pr.I_s, 1e-15 * pr.I_s);
      CHECK(!strcmp(ttb_sub_dof_unit(sub, i), "rad") && !ttb_sub_dof_vertical(sub, i));
    }
    weight += fg[i];
    CHECK(!strcmp(ttb_sub_dof_unit(sub, i), ttb_sub_dof_vertical(sub, i) ? "m" : "rad"));
  }
  for (i = 0; 0.3 + 0.6 * i <= 24; i++) {
    const double x = 0.3 + 0.6 * i;
    nsl++;
    nspring += x >= 12.0 && x <= 16.0;
  }
  CHECK_INT(nroll, nsl);
  /* the rails pinned at 0 and 24: half of each end element on the support */
  rail_held = 2 * pr.mu * 0.3 / 2;
  expect = 2 * (pr.mu * 24 - rail_held) + nsl * pr.m_s + 2 * (nsl - nspring) * pr.m_b;
  for (k = 0; k < 6; k++) /* each line its own mu */
    expect += pr.deck[k].mu * (s.deck[k / 2].to - s.deck[k / 2].from) -
              held_deck_mass(&s.deck[k / 2], pr.deck[k].mu, 0.6, 0.3);
  fprintf(stderr, "mass: %.10g kg, expected %.10g kg (relative %.2e); weight %.10g N (relative "
          "%.2e)\n", total, expect, total / expect - 1, weight, weight / (-pr.g * expect) - 1);
  CHECK_NEAR(total, expect, 1e-12 * expect);
  CHECK_NEAR(weight, -pr.g * expect, 1e-12 * pr.g * expect);
  free(w);
  ttb_sub_free(sub);
}

/* Which component DOF i belongs to: 1 right rail, 2 left rail, 2 + 2k - 1
   + side deck k's lines, 0 none (sleepers, rolls, ballast). */
static int component(const ttb_sub *sub, int i) {
  char name[64];
  ttb_sub_dof_name(sub, i, name, sizeof name);
  if (!strncmp(name, "rail_r_", 7)) return 1;
  if (!strncmp(name, "rail_l_", 7)) return 2;
  if (!strncmp(name, "deck", 4)) return 1 + 2 * atoi(name + 4) + (strstr(name, "_l_") != NULL);
  return 0;
}

static void test_pattern_damping(void) {
  ttb_sub_spec s = decked(TTB_SUB_TRACK2);
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const ttb_sparsity *sp = ttb_sub_pattern(sub);
  const int n = ttb_sub_ndof(sub);
  double *w, *K, *C, worst = 0, tau = 3e-4, worst_a = 0, worst_g = 0;
  int i, j, p, k, asym = 0, diag_ok = 1, asc_ok = 1, pasym = 0;
  /* the pattern: rows ascending, the diagonal there, symmetric */
  for (j = 0; j < n; j++) {
    int has = 0;
    for (p = sp->colind[j]; p < sp->colind[j + 1]; p++) {
      const int r = sp->row[p];
      int q, found = 0;
      has |= r == j;
      if (p > sp->colind[j] && r <= sp->row[p - 1]) asc_ok = 0;
      for (q = sp->colind[r]; q < sp->colind[r + 1]; q++) found |= sp->row[q] == j;
      pasym += !found;
    }
    diag_ok &= has;
  }
  CHECK(diag_ok && asc_ok);
  CHECK_INT(pasym, 0);
  /* K and C symmetric to the bit; the kernels against dense products */
  w = assemble(sub, &pr), K = dense(sub, w, TTB_SUB_K, NULL), C = dense(sub, w, TTB_SUB_C, NULL);
  {
    const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
    const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
    double *u = malloc(sizeof *u * (size_t)n), *ud = malloc(sizeof *ud * (size_t)n);
    double *r = calloc((size_t)n, sizeof *r), *udd = malloc(sizeof *udd * (size_t)n);
    double *g = malloc(sizeof *g * (size_t)n);
    unsigned seed = 5;
    for (i = 0; i < n; i++)
      for (j = 0; j < n; j++)
        asym += K[j + (size_t)i * n] != K[i + (size_t)j * n] ||
                C[j + (size_t)i * n] != C[i + (size_t)j * n];
    CHECK_INT(asym, 0);
    for (i = 0; i < n; i++) u[i] = 1e-3 * (lcg(&seed) - 0.5), ud[i] = 1e-2 * (lcg(&seed) - 0.5);
    ttb_sub_spread(sub, 0, 0, 5.55, -8e4, r);
    ttb_sub_spread(sub, 1, 0, 14.2, -6e4, r);
    ttb_sub_spread(sub, 1, 1, 19.0, 3e3, r);
    ttb_sub_accel(sub, w, u, ud, r, udd);
    ttb_sub_static(sub, w, u, r, g);
    for (i = 0; i < n; i++) {
      double f = r[i] + fg[i], scale = fabs(r[i]) + fabs(fg[i]), ku = 0;
      for (j = 0; j < n; j++) {
        f -= K[i + (size_t)j * n] * u[j] + C[i + (size_t)j * n] * ud[j];
        ku += K[i + (size_t)j * n] * u[j];
        scale += fabs(K[i + (size_t)j * n] * u[j]) + fabs(C[i + (size_t)j * n] * ud[j]);
      }
      worst_a = fmax(worst_a, fabs(udd[i] - Minv[i] * f) / (Minv[i] * scale));
      worst_g = fmax(worst_g, fabs(g[i] - (ku - fg[i] - r[i])) / scale);
    }
    fprintf(stderr, "kernels: accel %.2e, static %.2e against dense products\n", worst_a, worst_g);
    CHECK(worst_a < 1e-14);
    CHECK(worst_g < 1e-14);
    free(u), free(ud), free(r), free(udd), free(g);
  }
  free(w), free(K), free(C);
  /* Rayleigh alone, per component */
  pr.k_p = pr.k_b = pr.k_f = pr.k_w = pr.c_p = pr.c_b = pr.c_f = pr.c_w = 0;
  for (k = 0; k < 6; k++) pr.deck[k].k_d = pr.deck[k].c_d = 0;
  pr.deck[1].a = 0.7, pr.deck[1].b = 3e-4; /* deck 1's left line unlike its right */
  pr.deck[4].a = 0.1, pr.deck[5].b = 7e-4;
  w = assemble(sub, &pr);
  for (j = 0; j < n; j++) {
    double kmax = 0;
    for (p = sp->colind[j]; p < sp->colind[j + 1]; p++)
      kmax = fmax(kmax, fabs(w[ttb_sub_w_offset(sub, TTB_SUB_K) + p]));
    for (p = sp->colind[j]; p < sp->colind[j + 1]; p++) {
      const int i2 = sp->row[p], ci = component(sub, i2), cj = component(sub, j);
      const double Kv = w[ttb_sub_w_offset(sub, TTB_SUB_K) + p];
      const double Cv = w[ttb_sub_w_offset(sub, TTB_SUB_C) + p];
      const double M = i2 == j ? 1 / w[ttb_sub_w_offset(sub, TTB_SUB_MINV) + i2] : 0;
      double a = 0, b = 0;
      CHECK(ci == cj || Kv == 0);
      if (ci == 1 || ci == 2) a = pr.a, b = pr.b;
      else if (ci > 2) a = pr.deck[ci - 3].a, b = pr.deck[ci - 3].b; /* its line's own */
      worst = fmax(worst, fabs(Cv - (a * M + b * Kv)) / (fabs(a * M) + fabs(b * kmax) + 1e-300));
      if (ci == 0) CHECK(Cv == 0);
    }
  }
  fprintf(stderr, "Rayleigh: C = a M + b K entrywise per component to %.2e relative\n", worst);
  CHECK(worst < 1e-14);
  free(w);
  check_dampers_alone(sub, track_props(), 6, tau);
  ttb_sub_free(sub);
}

/* The links' levers entry by entry at a sleeper on the subgrade. */
static void test_levers(void) {
  ttb_sub_spec s = decked(TTB_SUB_TRACK2);
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const int n = ttb_sub_ndof(sub);
  double *w = assemble(sub, &pr), *K = dense(sub, w, TTB_SUB_K, NULL);
  const double tol = 1e-6;
#define KK(a, b) K[(a) + (size_t)(b) * n]
  const int sw = dof_named(sub, "sleeper_2"), ph = dof_named(sub, "sleeper_roll_2");
  const int br = dof_named(sub, "ballast_r_2"), bl = dof_named(sub, "ballast_l_2");
  const int rr = dof_named(sub, "rail_r_w_5"), rl = dof_named(sub, "rail_l_w_5");
  CHECK(sw >= 0 && ph >= 0 && br >= 0 && bl >= 0 && rr >= 0 && rl >= 0);
  CHECK_NEAR(KK(rr, sw), -pr.k_p, tol);
  CHECK_NEAR(KK(rr, ph), -pr.k_p * B_R, tol);
  CHECK_NEAR(KK(rl, ph), pr.k_p * B_R, tol);
  CHECK_NEAR(KK(sw, sw), 2 * (pr.k_p + pr.k_b), tol);
  CHECK_NEAR(KK(ph, ph), 2 * (pr.k_p * B_R * B_R + pr.k_b * B_B * B_B), tol);
  CHECK(KK(sw, ph) == 0); /* the sides cancel exactly */
  CHECK_NEAR(KK(br, ph), -pr.k_b * B_B, tol);
  CHECK_NEAR(KK(bl, ph), pr.k_b * B_B, tol);
  CHECK_NEAR(KK(br, br), pr.k_b + pr.k_f + 2 * pr.k_w, tol);
  CHECK(KK(br, bl) == 0);
  CHECK_NEAR(KK(br, dof_named(sub, "ballast_r_3")), -pr.k_w, tol);
#undef KK
  free(w), free(K);
  ttb_sub_free(sub);
}

static void test_refused(void) {
  ttb_sub_spec s = decked(TTB_SUB_TRACK2);
  ttb_sub_props pr = track_props();
  ttb_error err;
  ttb_sub *sub;
  double *w;
  s.b_r = 0;
  refused(&s, "substructure: half the rail spacing b_r = 0 m must be positive and finite");
  s.b_r = NAN;
  refused(&s, "substructure: half the rail spacing b_r = nan m must be positive and finite");
  s = decked(TTB_SUB_TRACK2), s.b_b = -1;
  refused(&s, "substructure: the ballast springs' offset b_b = -1 m must be positive and finite");
  s = decked(TTB_SUB_TRACK2), s.deck[1].from = 20;
  refused(&s, "substructure: deck 2 [20, 16] m: its ends do not increase");
  s = decked(TTB_SUB_TRACK2), s.kind = (ttb_sub_kind)7;
  refused(&s, "substructure: kind 7: give TTB_SUB_TRACK (1), TTB_SUB_BEAM (2) or TTB_SUB_TRACK2 (3)");
  s = decked(TTB_SUB_TRACK2), s.ndeck = 5;
  s.deck[3] = (ttb_sub_deck){22.5, 23.0, 0, {0}, TTB_DECK_BED};
  s.deck[4] = (ttb_sub_deck){23.2, 23.8, 0, {0}, TTB_DECK_BED};
  refused(&s, "substructure: 5 decks: give 0 to 4 on a 3D track");
  s = decked(TTB_SUB_TRACK2), s.rail_per_bay = 20000;
  refused(&s, "DOFs or more, beyond 2000000");
  s = decked(TTB_SUB_TRACK2);
  sub = make(&s);
  w = malloc(sizeof *w * (size_t)ttb_sub_nwork(sub));
  CHECK_INT(ttb_sub_check(sub, &pr, &err), 0);
  pr.I_s = 0;
  CHECK_INT(ttb_sub_assemble(sub, &pr, w), 1 + dof_named(sub, "sleeper_roll_0"));
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: I_s = 0 kg m^2 must be positive and finite");
  pr = track_props(), pr.I_s = NAN;
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: I_s = nan kg m^2 must be positive and finite");
  pr = track_props(), pr.deck[3].k_d = -3;
  CHECK_INT(ttb_sub_assemble(sub, &pr, w), -1);
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: deck 2 left's k_d = -3 N/m must be finite and not negative");
  pr = track_props(), pr.deck[4].mu = 0;
  CHECK(ttb_sub_assemble(sub, &pr, w) > 0);
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: deck 3 right's mu = 0 kg/m must be positive");
  pr = track_props(), pr.deck[6].mu = NAN; /* a fourth bridge's: not there, not read */
  CHECK_INT(ttb_sub_check(sub, &pr, &err), 0);
  free(w);
  ttb_sub_free(sub);
  /* a 2D track does not read I_s */
  s = decked(TTB_SUB_TRACK);
  sub = make(&s);
  pr = track_props(), pr.I_s = NAN;
  CHECK_INT(ttb_sub_check(sub, &pr, &err), 0);
  ttb_sub_free(sub);
}

int main(void) {
  test_symmetric();
  test_antisymmetric();
  test_mass();
  test_pattern_damping();
  test_levers();
  test_refused();
  return test_report("test_track2");
}
