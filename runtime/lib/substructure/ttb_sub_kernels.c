/*
 * ttb_sub_kernels.c: what generated model code calls on a substructure in
 * its right-hand side (ttb_substructure.h): the shape functions of a line,
 * the field they interpolate, the forces they spread, and the accelerations
 * and static residual through the assembled work array. None allocates;
 * each only reads the ttb_sub and w.
 *
 * The Hermite cubics of an element [x1, x1 + l] in xi = (x - x1) / l on
 * (w1, theta1, w2, theta2):
 *   N1 = 1 - 3 xi^2 + 2 xi^3,  N2 = l (xi - 2 xi^2 + xi^3),
 *   N3 = 3 xi^2 - 2 xi^3,      N4 = l (xi^3 - xi^2),
 * their x-derivatives (d/dx = (1/l) d/dxi)
 *   N1' = 6 (xi^2 - xi) / l,   N2' = 1 - 4 xi + 3 xi^2,
 *   N3' = 6 (xi - xi^2) / l,   N4' = 3 xi^2 - 2 xi,
 *   N1'' = (12 xi - 6) / l^2,  N2'' = (6 xi - 4) / l,
 *   N3'' = (6 - 12 xi) / l^2,  N4'' = (6 xi - 2) / l.
 * x at a node takes the element to its right (the last node: the last
 * element), where the curvature of neighbouring elements may differ.
 *
 * udd = Minv (r + f_g - K u - C ud) = Minv (r + f_g) - (Minv K) u - (Minv C) ud:
 * udd starts at Minv (r + f_g), then one pass over the columns of the
 * pattern, udd the accumulator: column j scatters -(u_j (Minv K)_:j +
 * ud_j (Minv C)_:j). (The row-scaled blocks save the scaling pass; a
 * gather over K's rows, K being symmetric, runs no faster: both stream
 * the same bytes.) The static residual K u - f_g - r likewise, g the
 * accumulator.
 */
#include "ttb_sub_data.h"

/* The element of ln holding x (ln->x[0] <= x <= its last node). */
static int element(const ttb_sub_line *ln, double x) {
  int lo = 0, hi = ln->nnode - 2;
  while (lo < hi) {
    const int mid = lo + (hi - lo + 1) / 2;
    if (ln->x[mid] <= x) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

int ttb_sub_shape(const ttb_sub *sub, int l, int order, double x, int dof[4], double N[4]) {
  const ttb_sub_line *ln;
  double L, s;
  int e;
  if (l < 0 || l >= sub->nlines || order < 0 || order > 2) return 0;
  ln = &sub->line[l];
  if (!(x >= ln->x[0] && x <= ln->x[ln->nnode - 1])) return 0;
  e = element(ln, x);
  L = ln->x[e + 1] - ln->x[e], s = (x - ln->x[e]) / L;
  ttb_sub_element_dofs(ln, e, dof);
  if (order == 0) {
    N[0] = 1 - s * s * (3 - 2 * s), N[1] = L * s * (1 - s) * (1 - s);
    N[2] = s * s * (3 - 2 * s), N[3] = L * s * s * (s - 1);
  } else if (order == 1) {
    N[0] = 6 * s * (s - 1) / L, N[1] = 1 - s * (4 - 3 * s);
    N[2] = 6 * s * (1 - s) / L, N[3] = s * (3 * s - 2);
  } else {
    N[0] = (12 * s - 6) / (L * L), N[1] = (6 * s - 4) / L;
    N[2] = (6 - 12 * s) / (L * L), N[3] = (6 * s - 2) / L;
  }
  return 4;
}

double ttb_sub_field(const ttb_sub *sub, int l, int order, double x, const double *u) {
  int dof[4], i;
  double N[4], v = 0;
  if (!ttb_sub_shape(sub, l, order, x, dof, N)) return 0;
  for (i = 0; i < 4; i++)
    if (dof[i] >= 0) v += N[i] * u[dof[i]];
  return v;
}

void ttb_sub_spread(const ttb_sub *sub, int l, int order, double x, double f, double *r) {
  int dof[4], i;
  double N[4];
  if (!ttb_sub_shape(sub, l, order, x, dof, N)) return;
  for (i = 0; i < 4; i++)
    if (dof[i] >= 0) r[dof[i]] += f * N[i];
}

void ttb_sub_accel(const ttb_sub *sub, const double *w, const double *u, const double *ud,
                   const double *r, double *udd) {
  const int n = sub->n, *colind = sub->colind, *row = sub->row;
  const double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV);
  const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
  const double *MK = w + ttb_sub_w_offset(sub, TTB_SUB_MINVK);
  const double *MC = w + ttb_sub_w_offset(sub, TTB_SUB_MINVC);
  int i, j, p;
  if (r)
    for (i = 0; i < n; i++) udd[i] = Minv[i] * (r[i] + fg[i]);
  else
    for (i = 0; i < n; i++) udd[i] = Minv[i] * fg[i];
  for (j = 0; j < n; j++) {
    const double uj = u[j], vj = ud[j];
    for (p = colind[j]; p < colind[j + 1]; p++) udd[row[p]] -= MK[p] * uj + MC[p] * vj;
  }
}

void ttb_sub_static(const ttb_sub *sub, const double *w, const double *u, const double *r,
                    double *g) {
  const int n = sub->n, *colind = sub->colind, *row = sub->row;
  const double *K = w + ttb_sub_w_offset(sub, TTB_SUB_K);
  const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
  int i, j, p;
  if (r)
    for (i = 0; i < n; i++) g[i] = -fg[i] - r[i];
  else
    for (i = 0; i < n; i++) g[i] = -fg[i];
  for (j = 0; j < n; j++) {
    const double uj = u[j];
    for (p = colind[j]; p < colind[j + 1]; p++) g[row[p]] += K[p] * uj;
  }
}
