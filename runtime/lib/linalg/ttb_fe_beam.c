/* ttb_fe_beam.c: modes of a continuous beam by finite elements (ttb_fe_beam.h). */
#include "ttb_fe_beam.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_band.h"

#define MAX_ELEMENTS 1000 /* per span */
#define MAX_SPANS 100
#define TWO_PI 6.283185307179586
#define SUBPOINTS 8 /* where a mode's largest deflection is sought, per element */

double ttb_fe_beam_length(const ttb_fe_beam *b) {
  double L = 0;
  int s;
  for (s = 0; s < b->nspan; s++) L += b->span[s];
  return L;
}

/* The bridges the method is for: spans of a culvert to a long viaduct's, a
   deck's stiffness and mass from a footbridge's to a heavy railway box's
   (and well beyond both). Outside them the frequencies leave what a
   bridge's modes can be (the modes file's range, ttb_bridge_modes.c) or a
   double, and the eigensolver's failure would not say why. */
#define SPAN_MIN 0.5     /* m */
#define SPAN_MAX 1000.0  /* m */
#define EI_MIN 1e4       /* N m^2 */
#define EI_MAX 1e15      /* N m^2 */
#define MU_MIN 1.0       /* kg/m */
#define MU_MAX 1e6       /* kg/m */
#define SUPPORT_MAX 1e20 /* N/m, N m/rad: beyond, a support is fixed */
#define BAND 3 /* super-diagonals of K and M: an element couples two nodes' (w, theta) */
#define SHAPES_MAX 1.25e8 /* doubles of the modes' shapes, 1 GB */
/* The banded reduction's time grows with the square of the unknowns:
   40 002 (100 spans of 200 elements) take 30 s on a loaded 2-core machine. */
#define UNKNOWNS_MAX 50000

static int within(double v, double lo, double hi) { return v >= lo && v <= hi; }

static int check(const ttb_fe_beam *b, ttb_error *err) {
  int s;
  if (b->nspan < 1 || b->nspan > MAX_SPANS)
    return ttb_fail(err, TTB_EINVAL, "%d spans: give 1 to %d", b->nspan, MAX_SPANS);
  for (s = 0; s < b->nspan; s++) {
    if (!(b->span[s] > 0 && isfinite(b->span[s])))
      return ttb_fail(err, TTB_EINVAL, "span %d: length %g m must be positive", s + 1, b->span[s]);
    if (!within(b->span[s], SPAN_MIN, SPAN_MAX))
      return ttb_fail(err, TTB_EINVAL, "span %d: length %g m is beyond the bridges this method "
                      "is for: give %g to %g m", s + 1, b->span[s], SPAN_MIN, SPAN_MAX);
  }
  if (!(b->EI > 0 && isfinite(b->EI)))
    return ttb_fail(err, TTB_EINVAL, "EI = %g N m^2 must be positive", b->EI);
  if (!within(b->EI, EI_MIN, EI_MAX))
    return ttb_fail(err, TTB_EINVAL, "EI = %g N m^2 is beyond the bridges this method is for: "
                    "give %g to %g N m^2", b->EI, EI_MIN, EI_MAX);
  if (!(b->mu > 0 && isfinite(b->mu)))
    return ttb_fail(err, TTB_EINVAL, "mu = %g kg/m must be positive", b->mu);
  if (!within(b->mu, MU_MIN, MU_MAX))
    return ttb_fail(err, TTB_EINVAL, "mu = %g kg/m is beyond the bridges this method is for: "
                    "give %g to %g kg/m", b->mu, MU_MIN, MU_MAX);
  if (b->elements < 1 || b->elements > MAX_ELEMENTS)
    return ttb_fail(err, TTB_EINVAL, "%d elements per span: give 1 to %d", b->elements,
                    MAX_ELEMENTS);
  if (2.0 * ((double)b->nspan * b->elements + 1) > UNKNOWNS_MAX)
    return ttb_fail(err, TTB_EINVAL, "%d spans x %d elements per span are %.0f unknowns, more "
                    "than %d (the eigensolver's time grows with their square): --elements %d "
                    "or fewer for %d spans", b->nspan, b->elements,
                    2.0 * ((double)b->nspan * b->elements + 1), UNKNOWNS_MAX,
                    (UNKNOWNS_MAX / 2 - 1) / b->nspan, b->nspan);
  for (s = 0; s <= b->nspan; s++) {
    const ttb_support *u = &b->support[s];
    if (u->kind == TTB_ELASTIC &&
        !(within(u->k_v, 0, SUPPORT_MAX) && within(u->k_r, 0, SUPPORT_MAX)))
      return ttb_fail(err, TTB_EINVAL, "support %d: the stiffnesses %g N/m and %g N m/rad must "
                      "lie in [0, %g] (a stiffer support is fixed)", s + 1, u->k_v, u->k_r,
                      SUPPORT_MAX);
  }
  return 0;
}

/* Whether the supports leave a rigid motion w = a + b x free: they hold it
   unless two hold w, or one holds w and one theta. */
static int rigid(const ttb_fe_beam *b) {
  int s, nw = 0, nth = 0;
  for (s = 0; s <= b->nspan; s++) {
    const ttb_support *u = &b->support[s];
    nw += u->kind == TTB_PINNED || u->kind == TTB_FIXED || (u->kind == TTB_ELASTIC && u->k_v > 0);
    nth += u->kind == TTB_FIXED || (u->kind == TTB_ELASTIC && u->k_r > 0);
  }
  return !(nw >= 2 || (nw >= 1 && nth >= 1));
}

/* Adds element (node a, length l) into the banded K and M of the unknowns
   (map: each degree of freedom's unknown, -1 where a support holds it). */
static void add_element(double *K, double *M, const int *map, int a, double l, double EI,
                        double mu) {
  const double k[4][4] = {{12, 6 * l, -12, 6 * l},
                          {6 * l, 4 * l * l, -6 * l, 2 * l * l},
                          {-12, -6 * l, 12, -6 * l},
                          {6 * l, 2 * l * l, -6 * l, 4 * l * l}};
  const double m[4][4] = {{156, 22 * l, 54, -13 * l},
                          {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                          {54, 13 * l, 156, -22 * l},
                          {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  const double ck = EI / (l * l * l), cm = mu * l / 420;
  int r, c;
  for (r = 0; r < 4; r++)
    for (c = 0; c < 4; c++) {
      const int i = map[2 * a + r], j = map[2 * a + c];
      if (i < 0 || j < 0 || i > j) continue; /* held, or the lower triangle */
      TTB_BAND_AT(K, BAND, i, j) += ck * k[r][c];
      TTB_BAND_AT(M, BAND, i, j) += cm * m[r][c];
    }
}

/* The deflection of largest magnitude of mode j, at the nodes and at
   SUBPOINTS - 1 points within each element. */
static double largest(const ttb_fe_modes *md, int j) {
  const ttb_fe_beam *b = md->beam;
  double x0 = 0, big = 0;
  int s, k, q;
  for (s = 0; s < b->nspan; s++) {
    const double l = b->span[s] / b->elements;
    for (k = 0; k < b->elements; k++)
      for (q = 0; q <= SUBPOINTS; q++) {
        double w = ttb_fe_shape(md, j, x0 + (k + (double)q / SUBPOINTS) * l);
        if (fabs(w) > fabs(big)) big = w;
      }
    x0 += b->span[s];
  }
  return big;
}

void ttb_fe_modes_free(ttb_fe_modes *md) {
  free(md->f);
  free(md->m);
  free(md->phi);
  memset(md, 0, sizeof *md);
}

/* map[0..ndof): each degree of freedom's unknown in order, -1 where a
   support holds it; the number of unknowns. */
static int unknowns(const ttb_fe_beam *b, int *map, int ndof) {
  int s, i, nr = 0;
  for (i = 0; i < ndof; i++) map[i] = 0;
  for (s = 0; s <= b->nspan; s++) {
    const ttb_support_kind kind = b->support[s].kind;
    const int w = 2 * s * b->elements;
    if (kind == TTB_PINNED || kind == TTB_FIXED) map[w] = -1;
    if (kind == TTB_FIXED) map[w + 1] = -1;
  }
  for (i = 0; i < ndof; i++)
    if (map[i] == 0) map[i] = nr++;
  return nr;
}

/* The banded K and M of the unknowns: the elements and the elastic supports. */
static void assemble(const ttb_fe_beam *b, const int *map, double *K, double *M) {
  const int e = b->elements;
  int s, i;
  for (s = 0; s < b->nspan; s++)
    for (i = 0; i < e; i++) add_element(K, M, map, s * e + i, b->span[s] / e, b->EI, b->mu);
  for (s = 0; s <= b->nspan; s++) {
    const ttb_support *u = &b->support[s];
    const int w = map[2 * s * e], th = map[2 * s * e + 1];
    if (u->kind != TTB_ELASTIC) continue;
    TTB_BAND_AT(K, BAND, w, w) += u->k_v;
    TTB_BAND_AT(K, BAND, th, th) += u->k_r;
  }
}

int ttb_fe_beam_modes(const ttb_fe_beam *b, int n, ttb_fe_modes *out, ttb_error *err) {
  int nodes, ndof, nr, i, j, rc;
  int *map = NULL;
  double *K = NULL, *M = NULL, *lambda = NULL, *vec = NULL;
  memset(out, 0, sizeof *out);
  if ((rc = check(b, err))) return rc;
  nodes = b->nspan * b->elements + 1, ndof = 2 * nodes;
  if (!(map = malloc(sizeof *map * (size_t)ndof))) goto nomem;
  nr = unknowns(b, map, ndof);
  if (rigid(b)) {
    rc = ttb_fail(err, TTB_EINVAL, "the supports leave the beam free to move as a rigid body: "
                  "hold it vertically at two supports, or vertically and in rotation at one");
    goto done;
  }
  if (n < 1 || n > nr) {
    rc = ttb_fail(err, TTB_EINVAL, "%d modes: the beam has %d unknowns (give 1 to %d, or more "
                  "elements)", n, nr, nr);
    goto done;
  }
  if ((double)n * ndof > SHAPES_MAX) {
    rc = ttb_fail(err, TTB_EINVAL, "%d modes of %d unknowns are %.3g GB of shapes, more than "
                  "%.3g GB: fewer modes or --elements", n, ndof, 8.0 * n * ndof / 1e9,
                  8.0 * SHAPES_MAX / 1e9);
    goto done;
  }
  K = calloc((size_t)(BAND + 1) * (size_t)nr, sizeof *K);
  M = calloc((size_t)(BAND + 1) * (size_t)nr, sizeof *M);
  lambda = malloc(sizeof *lambda * (size_t)n);
  vec = malloc(sizeof *vec * (size_t)n * (size_t)nr);
  out->f = malloc(sizeof *out->f * (size_t)n);
  out->m = malloc(sizeof *out->m * (size_t)n);
  out->phi = calloc((size_t)n * ndof, sizeof *out->phi);
  if (!K || !M || !lambda || !vec || !out->f || !out->m || !out->phi) goto nomem;
  assemble(b, map, K, M);
  if ((rc = ttb_band_eigen(nr, BAND, K, M, n, lambda, vec)) != 0) {
    if (rc == -3) goto nomem;
    rc = ttb_fail(err, TTB_EINVAL, "the eigenproblem of the beam failed (LAPACK dsbgvx and "
                  "inverse iteration)");
    goto done;
  }
  out->n = n, out->ndof = ndof, out->beam = b;
  for (j = 0; j < n; j++) {
    double *phi = out->phi + (size_t)j * ndof, big = 0;
    for (i = 0; i < ndof; i++) phi[i] = map[i] >= 0 ? vec[(size_t)j * nr + map[i]] : 0.0;
    big = largest(out, j);
    for (i = 0; i < ndof; i++) phi[i] /= big;
    out->f[j] = sqrt(lambda[j]) / TWO_PI;
    out->m[j] = 1 / (big * big); /* phi^T M phi = 1 before the scaling */
  }
  goto done;
nomem:
  rc = ttb_fail(err, TTB_ENOMEM, "out of memory for a beam of %d unknowns", ndof);
done:
  if (rc) ttb_fe_modes_free(out);
  free(map);
  free(K);
  free(M);
  free(lambda);
  free(vec);
  return rc;
}

double ttb_fe_shape(const ttb_fe_modes *md, int j, double x) {
  const ttb_fe_beam *b = md->beam;
  const double *phi = md->phi + (size_t)j * md->ndof;
  double x0 = 0;
  int s;
  if (x < 0) return 0;
  for (s = 0; s < b->nspan; s++) {
    const double L = b->span[s], l = L / b->elements;
    if (x <= x0 + L) {
      int k = (int)floor((x - x0) / l), a;
      double u, h1, h2, h3, h4;
      if (k >= b->elements) k = b->elements - 1;
      a = s * b->elements + k;
      u = (x - x0 - k * l) / l;
      h1 = 1 - 3 * u * u + 2 * u * u * u, h2 = l * (u - 2 * u * u + u * u * u);
      h3 = 3 * u * u - 2 * u * u * u, h4 = l * (u * u * u - u * u);
      return h1 * phi[2 * a] + h2 * phi[2 * a + 1] + h3 * phi[2 * a + 2] + h4 * phi[2 * a + 3];
    }
    x0 += L;
  }
  return 0;
}
