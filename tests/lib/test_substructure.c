/*
 * test_substructure: finite-element substructures (ttb_substructure.h)
 * against what they must equal, computed here independently:
 *   - static: a rail on discrete supports (pad, sleeper, ballast and
 *     subgrade in series, k = 1 / (1/k_p + 1/k_b + 1/k_f)), pinned at its
 *     ends, under a point load P, against the superposition of the simply
 *     supported beam's Green's function
 *       G(x, a) = b x (L^2 - b^2 - x^2) / (6 EI L),  x <= a, b = L - a
 *     (and its mirror for x > a) with the support reactions R_j = k w(p_j)
 *     unknown (a small dense system). Hermite elements are exact at the
 *     nodes for any load; within the loaded element the deflection misses
 *     the clamped-clamped element's own, P a^3 b^3 / (3 EI h^3), at its
 *     middle P h^3 / (192 EI): order 3 in h;
 *   - the pinned-pinned frequency f = (pi / l_s)^2 sqrt(EI / mu) / (2 pi)
 *     of a rail on stiff supports: an exact mode (half-sines alternating
 *     between sleepers, the supports never move), which the lumped (HRZ)
 *     mass approaches at O(h^2);
 *   - a simply supported beam's frequencies (i pi / L)^2 sqrt(EI/mu) / (2 pi),
 *     at O(h^2), and a beam of two equal spans whose lowest is one span's;
 *   - the shapes: sum_i r_i u_i after ttb_sub_spread is f times
 *     ttb_sub_field, the derivatives are the finite differences of the
 *     field, the field at a node is its w;
 *   - the masses: the vertical masses sum to the rail's, the sleepers',
 *     the ballast's and the decks' (less what rests on the supports), the
 *     weight to -g times that;
 *   - the links, entry by entry, as each layout joins sleeper, ballast,
 *     subgrade and deck (no shear spring across a deck's end);
 *   - Rayleigh and the dampers: C = a M + b K entrywise per component, the
 *     dampers on their springs' pattern;
 *   - ttb_sub_accel and ttb_sub_static against the dense products;
 *   - the numbering: held ends, the last sleeper at x_b up to rounding;
 *   - bad layouts and properties refused, the message naming the item.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_dense.h"
#include "ttb_substructure.h"
#include "sub_test_util.h"

#define PI 3.14159265358979323846

static const double EI_RAIL = 6.4e6, MU_RAIL = 60.0;

static ttb_sub_props track_props(void) {
  ttb_sub_props pr;
  int k;
  memset(&pr, 0, sizeof pr);
  pr.g = 9.81, pr.EI = EI_RAIL, pr.mu = MU_RAIL, pr.a = 0.5, pr.b = 2e-5;
  pr.k_p = 1.2e8, pr.c_p = 5e4, pr.m_s = 125, pr.k_b = 2.4e8, pr.c_b = 6e4;
  pr.m_b = 480, pr.k_f = 6.5e7, pr.c_f = 3e4, pr.k_w = 7.8e7, pr.c_w = 8e4;
  for (k = 0; k < TTB_SUB_MAX_BRIDGES; k++) {
    ttb_sub_deck_props *d = &pr.deck[k];
    d->EI = 1e10 * (k + 1), d->mu = 1.2e4, d->a = 0.3, d->b = 1e-3, d->k_d = 1e9, d->c_d = 1e5;
  }
  return pr;
}

static ttb_sub_spec track_spec(double x_b, double l_s, double offset, int per_bay,
                               ttb_rail_end ends) {
  ttb_sub_spec s;
  memset(&s, 0, sizeof s);
  s.kind = TTB_SUB_TRACK, s.x_a = 0, s.x_b = x_b, s.l_s = l_s, s.sleeper_offset = offset;
  s.rail_per_bay = per_bay, s.ends = ends;
  return s;
}

/* The simply supported beam's deflection at x under a unit force at a. */
static double green(double x, double a, double L, double EI) {
  if (x > a) return green(L - x, L - a, L, EI);
  return (L - a) * x * (L * L - (L - a) * (L - a) - x * x) / (6 * EI * L);
}

/* The exact deflection at x of a beam [0, L] pinned at its ends on springs k
   at p[0..n) under the force P at a, by superposition. */
static double exact_deflection(double x, double P, double a, const double *p, int n, double k,
                               double L, double EI) {
  double *A = calloc((size_t)n * n, sizeof *A), *R = malloc(sizeof *R * (size_t)n), w;
  double *one = calloc((size_t)n, sizeof *one);
  int *piv = malloc(sizeof *piv * (size_t)n), i, j;
  /* w_i + sum_j k G(p_i, p_j) w_j = P G(p_i, a) */
  for (i = 0; i < n; i++) {
    for (j = 0; j < n; j++) A[i + (size_t)j * n] = (i == j) + k * green(p[i], p[j], L, EI);
    R[i] = P * green(p[i], a, L, EI);
    one[i] = 1;
  }
  CHECK_INT(ttb_lu_factor(n, A, piv, one, 1e-12), -1);
  ttb_lu_solve(n, A, piv, R);
  w = P * green(x, a, L, EI);
  for (j = 0; j < n; j++) w -= k * R[j] * green(x, p[j], L, EI);
  free(A), free(R), free(one), free(piv);
  return w;
}

static void test_static(void) {
  const double L = 12, l_s = 0.6, P = -1e5;
  ttb_sub_props pr = track_props();
  const double k = 1 / (1 / pr.k_p + 1 / pr.k_b + 1 / pr.k_f);
  double p[64], errs[3];
  int ns = 0, j, trial;
  pr.g = 0, pr.k_w = 0;
  for (j = 0; 0.3 + j * l_s < L; j++) p[ns++] = 0.3 + j * l_s;
  /* a load at a node: every node exact */
  {
    ttb_sub_spec s = track_spec(L, l_s, 0.3, 4, TTB_END_PINNED);
    ttb_sub *sub = make(&s);
    double *w = assemble(sub, &pr), *r = calloc((size_t)ttb_sub_ndof(sub), sizeof *r), *u;
    double worst = 0, big = 0, x;
    ttb_sub_spread(sub, 0, 0, 5.25, P, r); /* 5.25: a rail node, between sleepers */
    u = static_solution(sub, w, r);
    for (x = 0; x <= L + 1e-9; x += 0.15) {
      double we = exact_deflection(x, P, 5.25, p, ns, k, L, EI_RAIL);
      worst = fmax(worst, fabs(ttb_sub_field(sub, 0, 0, x, u) - we)), big = fmax(big, fabs(we));
    }
    fprintf(stderr, "static, load at a node: max |w - exact| / max |w| = %.2e at the nodes\n",
            worst / big);
    CHECK(worst <= 1e-10 * big);
    free(w), free(r), free(u);
    ttb_sub_free(sub);
  }
  /* a load in the middle of an element: the nodes exact, the deflection
     under it off by P h^3 / (192 EI) */
  for (trial = 0; trial < 3; trial++) {
    const int per_bay = trial == 0 ? 1 : trial == 1 ? 3 : 9;
    const double h = l_s / per_bay, a = 6.0; /* the middle of the bay [5.7, 6.3] */
    ttb_sub_spec s = track_spec(L, l_s, 0.3, per_bay, TTB_END_PINNED);
    ttb_sub *sub = make(&s);
    double *w = assemble(sub, &pr), *r = calloc((size_t)ttb_sub_ndof(sub), sizeof *r), *u;
    double node_err = 0, big = 0, we, miss;
    ttb_sub_spread(sub, 0, 0, a, P, r);
    u = static_solution(sub, w, r);
    for (j = 0; 0.3 + j * h <= 11.7 + 1e-9; j++) { /* the rail nodes from sleeper 0 to 19 */
      const double x = 0.3 + j * h;
      we = exact_deflection(x, P, a, p, ns, k, L, EI_RAIL);
      node_err = fmax(node_err, fabs(ttb_sub_field(sub, 0, 0, x, u) - we));
      big = fmax(big, fabs(we));
    }
    we = exact_deflection(a, P, a, p, ns, k, L, EI_RAIL);
    miss = we - ttb_sub_field(sub, 0, 0, a, u);
    errs[trial] = fabs(miss);
    fprintf(stderr, "static, load mid-element, h = %.4f m: nodes %.2e relative; under the load "
            "%.4e m, P h^3/(192 EI) = %.4e m\n", h, node_err / big, miss,
            P * h * h * h / (192 * EI_RAIL));
    CHECK(node_err <= 1e-9 * big);
    CHECK_NEAR(miss, P * h * h * h / (192 * EI_RAIL),
               1e-6 * fabs(P * h * h * h / (192 * EI_RAIL)) + 1e-9 * big);
    free(w), free(r), free(u);
    ttb_sub_free(sub);
  }
  fprintf(stderr, "static, observed order under the load: %.3f, %.3f\n",
          log(errs[0] / errs[1]) / log(3), log(errs[1] / errs[2]) / log(3));
  CHECK_BETWEEN(log(errs[1] / errs[2]) / log(3), 2.95, 3.05);
}

/* The eigenvalues (ascending) of K phi = lambda M phi of sub, M = Minv^-1;
   the modes (M-normalised columns, n x n) into *modes when not NULL. */
static double *eigenvalues(const ttb_sub *sub, const double *w, double **modes) {
  const int n = ttb_sub_ndof(sub);
  const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
  double *K = dense(sub, w, TTB_SUB_K, NULL), *M = calloc((size_t)n * n, sizeof *M);
  double *lambda = malloc(sizeof *lambda * (size_t)n);
  int i;
  for (i = 0; i < n; i++) M[i + (size_t)i * n] = 1 / Minv[i];
  CHECK_INT(ttb_sym_eigen(n, K, M, lambda), -1);
  free(M);
  if (modes) *modes = K;
  else free(K);
  return lambda;
}

static void test_pinned_pinned(void) {
  const double l_s = 0.6, f_pp = (PI / l_s) * (PI / l_s) * sqrt(EI_RAIL / MU_RAIL) / (2 * PI);
  double err[4];
  int t;
  for (t = 0; t < 4; t++) {
    const int per_bay = 2 << t;
    ttb_sub_spec s = track_spec(6.0, l_s, 0, per_bay, TTB_END_FREE);
    ttb_sub_props pr = track_props();
    ttb_sub *sub;
    double *w, *lambda, *phi, f = 0;
    int i, n;
    pr.k_p = pr.k_b = pr.k_f = 1e15, pr.k_w = 0;
    sub = make(&s);
    n = ttb_sub_ndof(sub);
    w = assemble(sub, &pr);
    lambda = eigenvalues(sub, w, &phi);
    /* the mode of half-sines alternating from bay to bay: the deflections
       at the bays' middles alternate, equal (to 1e-3 of the largest: the
       other modes of the band miss by 0.3 or more, this one by 3e-6, the
       eigenvectors' rounding under the supports' 1e15 N/m) */
    for (i = 0; i < n && !f; i++) {
      double alt = 0, big = 0, prev = 0;
      int b;
      for (b = 0; b < 10; b++) {
        const double m = ttb_sub_field(sub, 0, 0, (b + 0.5) * l_s, phi + (size_t)i * n);
        if (b) alt = fmax(alt, fabs(m + prev));
        big = fmax(big, fabs(m)), prev = m;
      }
      if (alt < 1e-3 * big) f = sqrt(lambda[i]) / (2 * PI);
    }
    err[t] = f / f_pp - 1;
    fprintf(stderr, "pinned-pinned %d elements per bay: f = %.6f Hz, exact %.6f Hz, relative "
            "error %.3e\n", per_bay, f, f_pp, err[t]);
    free(w), free(lambda), free(phi);
    ttb_sub_free(sub);
  }
  for (t = 1; t < 4; t++) {
    fprintf(stderr, "pinned-pinned observed order %.3f\n", log(err[t - 1] / err[t]) / log(2));
    if (t > 1) CHECK_BETWEEN(log(err[t - 1] / err[t]) / log(2), 1.95, 2.05); /* asymptotic */
  }
  CHECK(fabs(err[3]) < 1e-3);
}

static void test_beam(void) {
  const double L = 30, EI = 1e10, mu = 1e4;
  double err[3][3];
  int t, i;
  ttb_sub_props pr;
  memset(&pr, 0, sizeof pr);
  pr.EI = EI, pr.mu = mu;
  for (t = 0; t < 3; t++) {
    ttb_sub_spec s;
    ttb_sub *sub;
    double *w, *lambda;
    memset(&s, 0, sizeof s);
    s.kind = TTB_SUB_BEAM, s.x_a = 0, s.x_b = L, s.elements = 10 << t;
    sub = make(&s);
    CHECK_INT(ttb_sub_ndof(sub), 2 * (s.elements + 1) - 2);
    w = assemble(sub, &pr);
    lambda = eigenvalues(sub, w, NULL);
    for (i = 0; i < 3; i++) {
      const double exact = pow((i + 1) * PI / L, 2) * sqrt(EI / mu) / (2 * PI);
      err[t][i] = sqrt(lambda[i]) / (2 * PI) / exact - 1;
    }
    fprintf(stderr, "beam %d elements: frequencies 1..3 relative errors %.3e %.3e %.3e\n",
            s.elements, err[t][0], err[t][1], err[t][2]);
    free(w), free(lambda);
    ttb_sub_free(sub);
  }
  for (i = 0; i < 3; i++) {
    const double order = log(err[1][i] / err[2][i]) / log(2);
    fprintf(stderr, "beam mode %d observed order %.3f\n", i + 1, order);
    CHECK_BETWEEN(order, 1.9, 2.1);
    CHECK(fabs(err[2][i]) < 1e-3);
  }
  { /* two equal spans: the lowest mode is a span's, antisymmetric */
    ttb_sub_spec s;
    ttb_sub *sub;
    double *w, *lambda, f1;
    memset(&s, 0, sizeof s);
    s.kind = TTB_SUB_BEAM, s.x_a = 0, s.x_b = 2 * L, s.elements = 40, s.ninner = 1;
    s.inner[0] = L;
    sub = make(&s);
    w = assemble(sub, &pr);
    lambda = eigenvalues(sub, w, NULL);
    f1 = sqrt(lambda[0]) / (2 * PI) / (pow(PI / L, 2) * sqrt(EI / mu) / (2 * PI)) - 1;
    fprintf(stderr, "two spans: lowest frequency relative error %.3e (one span's %.3e)\n", f1,
            err[2][0]);
    CHECK_NEAR(f1, err[2][0], 1e-9);
    CHECK_INT(dof_named(sub, "beam_w_0"), -1);
    CHECK_INT(dof_named(sub, "beam_theta_0"), 0);
    CHECK_INT(dof_named(sub, "beam_w_1"), 1);
    CHECK_INT(dof_named(sub, "beam_w_40"), -1);
    free(w), free(lambda);
    ttb_sub_free(sub);
  }
}

/* A track over three decks, one of each layout. */
static ttb_sub_spec decked_spec(void) {
  ttb_sub_spec s = track_spec(60, 0.6, 0.3, 3, TTB_END_FREE);
  s.ndeck = 3;
  s.deck[0] = (ttb_sub_deck){10.0, 22.0, 1, {16.0}, TTB_DECK_BED};
  s.deck[1] = (ttb_sub_deck){25.0, 35.0, 0, {0}, TTB_DECK_SPRING};
  s.deck[2] = (ttb_sub_deck){40.0, 55.0, 2, {45.0, 50.0}, TTB_DECK_LUMPED};
  return s;
}

static void test_shapes(void) {
  ttb_sub_spec s = decked_spec();
  ttb_sub *sub = make(&s);
  const int n = ttb_sub_ndof(sub);
  double *u = malloc(sizeof *u * (size_t)n), *r = malloc(sizeof *r * (size_t)n);
  double worst_adj = 0, worst_d1 = 0, worst_d2 = 0, from, to;
  unsigned seed = 12345;
  int i, l, order, t;
  CHECK_INT(ttb_sub_nlines(sub), 4);
  for (i = 0; i < n; i++) u[i] = lcg(&seed) - 0.5;
  for (l = 0; l < 4; l++) {
    ttb_sub_line_range(sub, l, &from, &to);
    for (t = 0; t < 200; t++) {
      const double x = from + (to - from) * lcg(&seed), f = lcg(&seed) - 0.3, dx = 1e-6;
      for (order = 0; order <= 2; order++) {
        double dot = 0;
        memset(r, 0, sizeof *r * (size_t)n);
        ttb_sub_spread(sub, l, order, x, f, r);
        for (i = 0; i < n; i++) dot += r[i] * u[i];
        worst_adj = fmax(worst_adj, fabs(dot - f * ttb_sub_field(sub, l, order, x, u)));
      }
      if (x - dx > from && x + dx < to) {
        /* central differences, inside an element: O(dx^2) */
        double d1 = (ttb_sub_field(sub, l, 0, x + dx, u) - ttb_sub_field(sub, l, 0, x - dx, u)) /
                    (2 * dx);
        double d2 = (ttb_sub_field(sub, l, 1, x + dx, u) - ttb_sub_field(sub, l, 1, x - dx, u)) /
                    (2 * dx);
        double c1 = ttb_sub_field(sub, l, 1, x, u), c2 = ttb_sub_field(sub, l, 2, x, u);
        worst_d1 = fmax(worst_d1, fabs(d1 - c1) / (1 + fabs(c1)));
        worst_d2 = fmax(worst_d2, fabs(d2 - c2) / (1 + fabs(c2)));
      }
    }
    CHECK(ttb_sub_field(sub, l, 0, from - 1e-3, u) == 0);
    CHECK(ttb_sub_field(sub, l, 0, to + 1e-3, u) == 0);
  }
  fprintf(stderr, "shapes: adjointness %.2e, slope vs differences %.2e, curvature vs "
          "differences %.2e\n", worst_adj, worst_d1, worst_d2);
  CHECK(worst_adj < 1e-12);
  CHECK(worst_d1 < 1e-6);
  CHECK(worst_d2 < 1e-4);
  /* at a node: its w; a held w: 0 */
  ttb_sub_line_range(sub, 0, &from, &to);
  /* rail nodes 0, 0.15 (the end piece), 0.3 (sleeper 0) */
  CHECK_NEAR(ttb_sub_field(sub, 0, 0, 0.3, u), u[dof_named(sub, "rail_w_2")], 1e-15);
  CHECK_NEAR(ttb_sub_field(sub, 0, 1, 0.3, u), u[dof_named(sub, "rail_theta_2")], 1e-15);
  CHECK_NEAR(ttb_sub_field(sub, 1, 0, 16.0, u), 0, 1e-15);
  CHECK_INT(dof_named(sub, "deck1_w_0"), -1);
  CHECK(dof_named(sub, "deck1_theta_0") >= 0);
  CHECK(dof_named(sub, "deck3_w_1") >= 0);
  CHECK(dof_named(sub, "sleeper_0") >= 0);
  CHECK(dof_named(sub, "ballast_0") >= 0);
  /* deck 2 (SPRING) and deck 3 (LUMPED) carry no ballast DOFs: sleeper 50 at 30.3 m */
  CHECK_INT(dof_named(sub, "ballast_50"), -1);
  CHECK(dof_named(sub, "ballast_20") >= 0); /* 12.3 m: on deck 1 (BED) */
  free(u), free(r);
  ttb_sub_free(sub);
}

/* The w DOF of line l's node at x (the element to the right's first). */
static int w_at(const ttb_sub *sub, int l, double x) {
  int dof[4];
  double N[4];
  CHECK_INT(ttb_sub_shape(sub, l, 0, x, dof, N), 4);
  CHECK_NEAR(N[0], 1, 1e-12);
  return dof[0];
}

/* The links as the layouts say, entry by entry: a sleeper on the subgrade,
   one on a deck's bed, the shear spring not across a deck's end, a sleeper
   on a deck's spring, the ballast lumped on a deck's node. */
static void test_links(void) {
  ttb_sub_spec s = decked_spec();
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const int n = ttb_sub_ndof(sub);
  double *w = assemble(sub, &pr), *K = dense(sub, w, TTB_SUB_K, NULL);
  const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
  const double tol = 1e-6;
#define KK(a, b) K[(a) + (size_t)(b) * n]
  int s2 = dof_named(sub, "sleeper_2"), b2 = dof_named(sub, "ballast_2");
  int b3 = dof_named(sub, "ballast_3"), r2 = w_at(sub, 0, 1.5);
  int s20 = dof_named(sub, "sleeper_20"), b20 = dof_named(sub, "ballast_20");
  int b16 = dof_named(sub, "ballast_16"), b17 = dof_named(sub, "ballast_17");
  int s50 = dof_named(sub, "sleeper_50"), d50 = w_at(sub, 2, 30.3), d77 = w_at(sub, 3, 46.5);
  int d20 = w_at(sub, 1, 12.3);
  /* sleeper 2 (1.5 m) on the subgrade, between two neighbours */
  CHECK_NEAR(KK(r2, s2), -pr.k_p, tol);
  CHECK_NEAR(KK(s2, s2), pr.k_p + pr.k_b, tol);
  CHECK_NEAR(KK(s2, b2), -pr.k_b, tol);
  CHECK_NEAR(KK(b2, b2), pr.k_b + pr.k_f + 2 * pr.k_w, tol);
  CHECK_NEAR(KK(b2, b3), -pr.k_w, tol);
  CHECK_NEAR(KK(b3, b2), -pr.k_w, tol);
  /* sleeper 20 (12.3 m) on deck 1's bed */
  CHECK_NEAR(KK(s20, b20), -pr.k_b, tol);
  CHECK_NEAR(KK(b20, d20), -pr.deck[0].k_d, tol);
  CHECK_NEAR(KK(b20, b20), pr.k_b + pr.deck[0].k_d + 2 * pr.k_w, tol);
  /* sleepers 16 (9.9 m, the subgrade) and 17 (10.5 m, deck 1): no shear */
  CHECK(KK(b16, b17) == 0);
  CHECK_NEAR(KK(b16, b16), pr.k_b + pr.k_f + pr.k_w, tol);
  CHECK_NEAR(KK(b17, b17), pr.k_b + pr.deck[0].k_d + pr.k_w, tol);
  /* sleeper 50 (30.3 m) on deck 2's spring, sleeper 77 (46.5 m) on deck 3
     with the ballast lumped on the deck node (elements 0.6 m both sides) */
  CHECK_NEAR(KK(s50, d50), -pr.k_b, tol);
  CHECK_NEAR(1 / Minv[d77], pr.deck[2].mu * 0.6 + pr.m_b, 1e-9);
  CHECK_INT(dof_named(sub, "ballast_77"), -1);
#undef KK
  free(w), free(K);
  ttb_sub_free(sub);
}

static void test_mass(void) {
  ttb_sub_spec s = decked_spec();
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const int n = ttb_sub_ndof(sub);
  double *w = assemble(sub, &pr), total = 0, weight = 0, expect;
  const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
  const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
  int i, k, nsl = 0, nspring = 0;
  for (i = 0; i < n; i++) {
    if (ttb_sub_dof_vertical(sub, i)) total += 1 / Minv[i];
    else CHECK(fg[i] == 0);
    weight += fg[i];
    CHECK(!strcmp(ttb_sub_dof_unit(sub, i), ttb_sub_dof_vertical(sub, i) ? "m" : "rad"));
  }
  for (i = 0; 0.3 + 0.6 * i <= 60; i++) {
    const double x = 0.3 + 0.6 * i;
    nsl++;
    nspring += x >= 25.0 && x <= 35.0;
  }
  expect = MU_RAIL * 60 + nsl * pr.m_s + (nsl - nspring) * pr.m_b;
  for (k = 0; k < 3; k++)
    expect += pr.deck[k].mu * (s.deck[k].to - s.deck[k].from) -
              held_deck_mass(&s.deck[k], pr.deck[k].mu, 0.6, 0.3);
  fprintf(stderr, "mass: %.10g kg, expected %.10g kg (relative %.2e); weight %.10g N\n", total,
          expect, total / expect - 1, weight);
  CHECK_NEAR(total, expect, 1e-12 * expect);
  CHECK_NEAR(weight, -pr.g * expect, 1e-12 * pr.g * expect);
  free(w);
  ttb_sub_free(sub);
}

/* Whether DOF i belongs to the rail (0), deck k (k), or neither (-1). */
static int component(const ttb_sub *sub, int i) {
  char name[64];
  ttb_sub_dof_name(sub, i, name, sizeof name);
  if (!strncmp(name, "rail_", 5)) return 0;
  if (!strncmp(name, "deck", 4)) return atoi(name + 4);
  return -1;
}

static void test_damping(void) {
  ttb_sub_spec s = decked_spec();
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const ttb_sparsity *sp = ttb_sub_pattern(sub);
  const int n = ttb_sub_ndof(sub);
  double *w, worst = 0, tau = 3e-4;
  int j, p, k;
  /* Rayleigh alone: the discrete springs and dampers off */
  pr.k_p = pr.k_b = pr.k_f = pr.k_w = pr.c_p = pr.c_b = pr.c_f = pr.c_w = 0;
  for (k = 0; k < 3; k++) pr.deck[k].k_d = pr.deck[k].c_d = 0;
  w = assemble(sub, &pr);
  for (j = 0; j < n; j++) {
    double kmax = 0; /* the column's scale: w-theta entries of two elements cancel */
    for (p = sp->colind[j]; p < sp->colind[j + 1]; p++)
      kmax = fmax(kmax, fabs(w[ttb_sub_w_offset(sub, TTB_SUB_K) + p]));
    for (p = sp->colind[j]; p < sp->colind[j + 1]; p++) {
      const int i = sp->row[p], ci = component(sub, i), cj = component(sub, j);
      const double K = w[ttb_sub_w_offset(sub, TTB_SUB_K) + p];
      const double C = w[ttb_sub_w_offset(sub, TTB_SUB_C) + p];
      const double M = i == j ? 1 / w[ttb_sub_w_offset(sub, TTB_SUB_MINV) + i] : 0;
      double a = 0, b = 0, expect;
      CHECK(ci == cj || K == 0);
      if (ci == 0) a = pr.a, b = pr.b;
      else if (ci > 0) a = pr.deck[ci - 1].a, b = pr.deck[ci - 1].b;
      expect = a * M + b * K;
      worst = fmax(worst, fabs(C - expect) / (fabs(a * M) + fabs(b * kmax) + 1e-300));
      if (ci < 0) CHECK(C == 0);
    }
  }
  fprintf(stderr, "Rayleigh: C = a M + b K entrywise to %.2e relative\n", worst);
  CHECK(worst < 1e-14);
  free(w);
  check_dampers_alone(sub, track_props(), 3, tau);
  ttb_sub_free(sub);
}

/* The pattern: rows ascending, the diagonal present, symmetric, K symmetric;
   ttb_sub_accel and ttb_sub_static against dense products. */
static void test_kernels(void) {
  ttb_sub_spec s = decked_spec();
  ttb_sub_props pr = track_props();
  ttb_sub *sub = make(&s);
  const ttb_sparsity *sp = ttb_sub_pattern(sub);
  const int n = ttb_sub_ndof(sub);
  double *w = assemble(sub, &pr), *K = dense(sub, w, TTB_SUB_K, NULL);
  double *C = dense(sub, w, TTB_SUB_C, NULL), *MK = dense(sub, w, TTB_SUB_MINVK, NULL);
  const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
  const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
  double *u = malloc(sizeof *u * (size_t)n), *ud = malloc(sizeof *ud * (size_t)n);
  double *r = calloc((size_t)n, sizeof *r), *udd = malloc(sizeof *udd * (size_t)n);
  double *g = malloc(sizeof *g * (size_t)n), worst_a = 0, worst_g = 0;
  unsigned seed = 7;
  int i, j, p, diag_ok = 1, asc_ok = 1, asym = 0;
  CHECK_INT(sp->nrow, n);
  CHECK_INT(sp->ncol, n);
  CHECK_INT(ttb_sub_nwork(sub), 2L * n + 4L * sp->colind[n]);
  for (j = 0; j < n; j++) {
    int has = 0;
    for (p = sp->colind[j]; p < sp->colind[j + 1]; p++) {
      has |= sp->row[p] == j;
      if (p > sp->colind[j] && sp->row[p] <= sp->row[p - 1]) asc_ok = 0;
    }
    diag_ok &= has;
  }
  CHECK(diag_ok && asc_ok);
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      const double a = K[i + (size_t)j * n];
      asym += K[j + (size_t)i * n] != a || C[j + (size_t)i * n] != C[i + (size_t)j * n];
      CHECK(fabs(MK[i + (size_t)j * n] - Minv[i] * a) <= 1e-15 * fabs(Minv[i] * a));
    }
  CHECK_INT(asym, 0); /* K and C symmetric to the bit */
  for (i = 0; i < n; i++) u[i] = 1e-3 * (lcg(&seed) - 0.5), ud[i] = 1e-2 * (lcg(&seed) - 0.5);
  ttb_sub_spread(sub, 0, 0, 12.34, -8e4, r);
  ttb_sub_spread(sub, 0, 1, 41.0, 3e3, r);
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
  fprintf(stderr, "kernels: accel %.2e, static %.2e against dense products (relative to the "
          "terms)\n", worst_a, worst_g);
  CHECK(worst_a < 1e-14);
  CHECK(worst_g < 1e-14);
  ttb_sub_accel(sub, w, u, ud, NULL, udd);
  for (i = 0; i < n; i++) r[i] = 0;
  ttb_sub_accel(sub, w, u, ud, r, g);
  for (i = 0; i < n; i++) CHECK(udd[i] == g[i]);
  free(w), free(K), free(C), free(MK), free(u), free(ud), free(r), free(udd), free(g);
  ttb_sub_free(sub);
}

/* The last sleeper at x_b up to rounding (0.3 + 20 x 0.6 is not 12.3 in
   doubles) is at x_b: no end piece after it. */
static void test_snap(void) {
  ttb_sub_spec s = track_spec(12.3, 0.6, 0.3, 3, TTB_END_FREE);
  ttb_sub *sub = make(&s);
  double from, to;
  /* rail nodes: 1 + 2 (the first end piece) + 20 bays x 3 */
  CHECK_INT(ttb_sub_ndof(sub), 2 * 63 + 21 + 21);
  CHECK(dof_named(sub, "sleeper_20") >= 0);
  CHECK(dof_named(sub, "rail_w_62") >= 0);
  ttb_sub_line_range(sub, 0, &from, &to);
  CHECK(from == 0 && to == 12.3);
  ttb_sub_free(sub);
  s.ends = TTB_END_FIXED; /* w and theta held at both ends */
  sub = make(&s);
  CHECK_INT(ttb_sub_ndof(sub), 2 * 63 - 4 + 21 + 21);
  CHECK_INT(dof_named(sub, "rail_w_0"), -1);
  CHECK_INT(dof_named(sub, "rail_theta_0"), -1);
  CHECK_INT(dof_named(sub, "rail_w_1"), 0);
  CHECK_INT(dof_named(sub, "rail_theta_62"), -1);
  ttb_sub_free(sub);
}

static void test_refused(void) {
  ttb_sub_spec s = decked_spec();
  ttb_sub_props pr = track_props();
  ttb_error err;
  ttb_sub *sub;
  double *w;
  s.deck[1].from = 30, s.deck[1].to = 20;
  refused(&s, "substructure: deck 2 [30, 20] m: its ends do not increase");
  s = decked_spec(), s.deck[1].from = 20;
  refused(&s, "substructure: deck 2 [20, 35] m does not begin after deck 1 [10, 22] m ends");
  s = decked_spec(), s.deck[2].to = 61;
  refused(&s, "substructure: deck 3 [40, 61] m lies outside the line [0, 60] m");
  s = decked_spec(), s.deck[0].inner[0] = 25;
  refused(&s, "substructure: deck 1: inner support 1 at 25 m does not lie between 10 m");
  s = decked_spec(), s.deck[0].to = 10.1, s.deck[0].ninner = 0;
  refused(&s, "substructure: deck 1 [10, 10.1] m: no sleeper lies on it");
  s = decked_spec(), s.sleeper_offset = 0.6;
  refused(&s, "substructure: sleeper_offset = 0.6 m must lie in [0, l_s = 0.6 m)");
  s = decked_spec(), s.x_b = NAN;
  refused(&s, "substructure: line [0, nan] m: its ends must be finite");
  s = decked_spec(), s.rail_per_bay = 100000;
  refused(&s, "DOFs or more, beyond 2000000");
  s = decked_spec(), s.ndeck = 9;
  refused(&s, "substructure: 9 decks: give 0 to 8");
  s = track_spec(0.2, 0.6, 0.3, 3, TTB_END_FREE);
  refused(&s, "substructure: no sleeper on the line [0, 0.2] m: the first would lie at 0.3 m");
  memset(&s, 0, sizeof s);
  s.kind = TTB_SUB_BEAM, s.x_a = 0, s.x_b = 30, s.elements = 0;
  refused(&s, "substructure: beam: 0 elements per span");
  s.x_a = 1e6, s.x_b = 1e6 + 1, s.elements = 1000;
  refused(&s, "substructure: elements of 0.001 m at positions near 1e+06 m");
  s.x_a = 0, s.x_b = 30, s.elements = 10, s.ninner = 1, s.inner[0] = 31;
  refused(&s, "substructure: beam: inner support 1 at 31 m does not lie between 0 m");
  /* properties */
  s = decked_spec();
  sub = make(&s);
  w = malloc(sizeof *w * (size_t)ttb_sub_nwork(sub));
  CHECK_INT(ttb_sub_check(sub, &pr, &err), 0);
  pr.k_p = -1;
  CHECK_INT(ttb_sub_assemble(sub, &pr, w), -1);
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: k_p = -1 N/m must be finite and not negative");
  pr = track_props(), pr.deck[1].c_d = INFINITY;
  CHECK_INT(ttb_sub_assemble(sub, &pr, w), -1);
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: deck 2's c_d = inf N s/m must be finite");
  pr = track_props(), pr.m_s = 0;
  CHECK_INT(ttb_sub_assemble(sub, &pr, w), 1 + dof_named(sub, "sleeper_0"));
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: m_s = 0 kg must be positive");
  pr = track_props(), pr.deck[2].mu = -5;
  CHECK(ttb_sub_assemble(sub, &pr, w) > 0);
  CHECK_INT(ttb_sub_check(sub, &pr, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "substructure: deck 3's mu = -5 kg/m must be positive");
  free(w);
  ttb_sub_free(sub);
}

int main(void) {
  test_static();
  test_pinned_pinned();
  test_beam();
  test_shapes();
  test_mass();
  test_links();
  test_damping();
  test_kernels();
  test_snap();
  test_refused();
  return test_report("test_substructure");
}
