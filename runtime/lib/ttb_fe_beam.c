/* ttb_fe_beam.c: modes of a continuous beam by finite elements (ttb_fe_beam.h). */
#include "ttb_fe_beam.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_dense.h"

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
#define SUPPORT_MAX 1e15 /* N/m, N m/rad: beyond, a support is fixed */
/* The dense eigensolver holds four ndof x ndof matrices: at most 1 GiB. */
#define DOF_MAX 5792

static int within(double v, double lo, double hi) { return v >= lo && v <= hi; }

/* The size of the dense problem up front, with the elements that fit. */
static int check_size(const ttb_fe_beam *b, ttb_error *err) {
  double ndof = 2.0 * ((double)b->nspan * b->elements + 1);
  if (ndof <= DOF_MAX) return 0;
  return ttb_fail(err, TTB_EINVAL,
                  "%d spans x %d elements per span are %.0f unknowns: the dense eigensolver "
                  "would need %.3g GB for them; at most %d unknowns (--elements %d or fewer "
                  "for %d spans)",
                  b->nspan, b->elements, ndof, 4 * 8 * ndof * ndof / 1e9, DOF_MAX,
                  (DOF_MAX / 2 - 1) / b->nspan, b->nspan);
}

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
  for (s = 0; s <= b->nspan; s++) {
    const ttb_support *u = &b->support[s];
    if (u->kind == TTB_ELASTIC &&
        !(within(u->k_v, 0, SUPPORT_MAX) && within(u->k_r, 0, SUPPORT_MAX)))
      return ttb_fail(err, TTB_EINVAL, "support %d: the stiffnesses %g N/m and %g N m/rad must "
                      "lie in [0, %g] (a stiffer support is fixed)", s + 1, u->k_v, u->k_r,
                      SUPPORT_MAX);
  }
  return check_size(b, err);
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

/* Adds element (node a, length l) into the full ndof x ndof K and M. */
static void add_element(double *K, double *M, int ndof, int a, double l, double EI, double mu) {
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
      K[(size_t)(2 * a + c) * ndof + 2 * a + r] += ck * k[r][c];
      M[(size_t)(2 * a + c) * ndof + 2 * a + r] += cm * m[r][c];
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

int ttb_fe_beam_modes(const ttb_fe_beam *b, int n, ttb_fe_modes *out, ttb_error *err) {
  const int e = b->elements;
  int nodes, ndof, nr = 0, s, i, j, rc;
  int *map = NULL;
  double *K = NULL, *M = NULL, *Kr = NULL, *Mr = NULL, *lambda = NULL;
  memset(out, 0, sizeof *out);
  if ((rc = check(b, err))) return rc;
  nodes = b->nspan * e + 1, ndof = 2 * nodes;
  map = malloc(sizeof *map * (size_t)ndof);
  K = calloc((size_t)ndof * ndof, sizeof *K);
  M = calloc((size_t)ndof * ndof, sizeof *M);
  if (!map || !K || !M) goto nomem;
  for (s = 0; s < b->nspan; s++)
    for (i = 0; i < e; i++) add_element(K, M, ndof, s * e + i, b->span[s] / e, b->EI, b->mu);
  for (i = 0; i < ndof; i++) map[i] = 0;
  for (s = 0; s <= b->nspan; s++) {
    const ttb_support *u = &b->support[s];
    const int w = 2 * s * e, th = w + 1;
    if (u->kind == TTB_PINNED || u->kind == TTB_FIXED) map[w] = -1;
    if (u->kind == TTB_FIXED) map[th] = -1;
    if (u->kind == TTB_ELASTIC) {
      K[(size_t)w * ndof + w] += u->k_v;
      K[(size_t)th * ndof + th] += u->k_r;
    }
  }
  for (i = 0; i < ndof; i++)
    if (map[i] == 0) map[i] = nr++;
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
  Kr = malloc(sizeof *Kr * (size_t)nr * nr);
  Mr = malloc(sizeof *Mr * (size_t)nr * nr);
  lambda = malloc(sizeof *lambda * (size_t)nr);
  out->f = malloc(sizeof *out->f * (size_t)n);
  out->m = malloc(sizeof *out->m * (size_t)n);
  out->phi = calloc((size_t)n * ndof, sizeof *out->phi);
  if (!Kr || !Mr || !lambda || !out->f || !out->m || !out->phi) goto nomem;
  for (j = 0; j < ndof; j++)
    for (i = 0; i < ndof; i++)
      if (map[i] >= 0 && map[j] >= 0) {
        Kr[(size_t)map[j] * nr + map[i]] = K[(size_t)j * ndof + i];
        Mr[(size_t)map[j] * nr + map[i]] = M[(size_t)j * ndof + i];
      }
  if (ttb_sym_eigen(nr, Kr, Mr, lambda) != -1) {
    rc = ttb_fail(err, TTB_EINVAL, "the eigenproblem of the beam failed (LAPACK dsygvd)");
    goto done;
  }
  out->n = n, out->ndof = ndof, out->beam = b;
  for (j = 0; j < n; j++) {
    double *phi = out->phi + (size_t)j * ndof, big = 0;
    for (i = 0; i < ndof; i++) phi[i] = map[i] >= 0 ? Kr[(size_t)j * nr + map[i]] : 0.0;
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
  free(Kr);
  free(Mr);
  free(lambda);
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
