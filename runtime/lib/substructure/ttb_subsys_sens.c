/*
 * ttb_subsys_sens.c: the derivatives by the fitted parameters p of a model
 * with substructures (ttb_subsys.h), for ttb fit's sensitivities.
 *
 * The generator admits a fitted parameter only where it enters neither a
 * substructure's properties nor a field point's position x_k(t). Then M, K,
 * C, f_g of every substructure and the shape functions N_k = N(x_k) are
 * independent of p, the field points z_k = N_k u are too (at a given state),
 * and only the core and the point forces lam_k, lamS_k depend on p:
 *
 *   dF/dp = [ 0 ; 0 ; dq_g''/dp ; Minv sum_k N_k dlam_k/dp ]      (x = [q_g, u, q_g', u'])
 *   dg/dp = [ dg_g/dp ; -sum_k N_k dlamS_k/dp ]                    (g = [g_g; K u - f_g - N lamS])
 *
 * with the core's derivatives at fixed z (core_jac_p, core_static_jac_p).
 * An output y(x_g, z, q_g'') has dy/du = sum_k dy/dz_k N_k over the points of
 * time order 0, dy/du' over those of order 1, and dy/du'' (part of
 * Ja = dy/dq'') over those of order 2; dy/dp is the core's.
 */
#include <stdlib.h>
#include <string.h>

#include "ttb_subsys.h"

/* Point k's shape (its DOFs relative to its substructure, -1 for a fixed one). */
static int shape(const ttb_subsys *s, int k, const double *pos, int dof[4], double N[4]) {
  const ttb_subsys_point *pt = &s->points[k];
  return ttb_sub_shape(ttb_subsys_sub(s, pt->sub), pt->line, pt->order, pos[k], dof, N);
}

int ttb_subsys_jac_p(const ttb_subsys *s, double t, const double *x, const double *p,
                     const double *w, double *jac) {
  if (!s->built || !s->core_jac_p) return -1;
  const int ng = s->ng, nz = s->nz, nq = s->nq, nf = s->nfit;
  const size_t nx = 2 * (size_t)nq;
  double xc[2 * ng + nz + 1], pos[nz + 1];
  /* the core's derivatives and the point forces' (on the heap: ng and nz times nf) */
  double *jc = malloc(sizeof(double) * (2 * (size_t)ng * nf + (size_t)nz * nf + 2));
  double *dl = jc + 2 * (size_t)ng * nf + 1;
  if (!jc) return -1;
  int rc = ttb_subsys_core_state(s, t, x, NULL, p, w, xc, pos);
  if (rc || (rc = s->core_jac_p(t, xc, p, w, jc, dl))) {
    free(jc);
    return rc;
  }
  memset(jac, 0, sizeof(double) * nx * (size_t)nf);
  for (int c = 0; c < nf; ++c) {
    double *col = jac + (size_t)c * nx;
    memcpy(col + nq, jc + (size_t)(ng + 2 * ng * c), sizeof(double) * (size_t)ng);
    for (int k = 0; k < nz; ++k) {
      double d = dl[k + nz * c];
      if (d == 0) continue;
      int sub = s->points[k].sub, at = ttb_subsys_first(s, sub), dof[4];
      const double *minv = ttb_subsys_minv(s, w, sub);
      double N[4];
      int nd = shape(s, k, pos, dof, N);
      for (int i = 0; i < nd; ++i)
        if (dof[i] >= 0) col[nq + at + dof[i]] += minv[dof[i]] * N[i] * d;
    }
  }
  free(jc);
  return 0;
}

int ttb_subsys_outputs_jac(const ttb_subsys *s, double t, const double *x, const double *xdot,
                           const double *p, const double *w, double *Jx, double *Ja, double *Jp) {
  if (!s->built || !s->core_outputs_jac) return -1;
  const int ng = s->ng, nz = s->nz, nq = s->nq, nc = 2 * ng + nz;
  double xc[nc + 1], xcd[2 * ng + 1], pos[nz + 1];
  int rc = ttb_subsys_core_state(s, t, x, xdot, p, w, xc, pos);
  if (rc) return rc;
  memcpy(xcd, xdot, sizeof(double) * (size_t)ng);
  memcpy(xcd + ng, xdot + nq, sizeof(double) * (size_t)ng);
  size_t ny = (size_t)s->ny;
  double *jx = malloc(sizeof(double) * (ny * (size_t)(nc + ng) + 1)), *ja = jx + ny * (size_t)nc;
  if (!jx) return -1;
  if ((rc = s->core_outputs_jac(t, xc, xcd, p, w, jx, ja, Jp))) {
    free(jx);
    return rc;
  }
  if (Jx) memset(Jx, 0, sizeof(double) * ny * 2 * (size_t)nq);
  if (Ja) memset(Ja, 0, sizeof(double) * ny * (size_t)nq);
  for (int c = 0; c < 2 * ng; ++c) /* q_g, q_g' */
    if (Jx) memcpy(Jx + ny * (size_t)(c < ng ? c : nq + c - ng), jx + ny * (size_t)c, sizeof(double) * ny);
  if (Ja) memcpy(Ja, ja, sizeof(double) * ny * (size_t)ng);
  for (int k = 0; k < nz; ++k) { /* the field points, spread */
    const ttb_subsys_point *pt = &s->points[k];
    double *to = pt->torder == 2 ? Ja : Jx;
    if (!to) continue;
    int at = ttb_subsys_first(s, pt->sub) + (pt->torder == 1 ? nq : 0), dof[4];
    double N[4];
    int nd = shape(s, k, pos, dof, N);
    const double *from = jx + ny * (size_t)(2 * ng + k);
    for (int i = 0; i < nd; ++i) {
      if (dof[i] < 0) continue;
      double *col = to + ny * (size_t)(at + dof[i]);
      for (size_t r = 0; r < ny; ++r) col[r] += from[r] * N[i];
    }
  }
  free(jx);
  return 0;
}

int ttb_subsys_static_jac_p(const ttb_subsys *s, double t, const double *q, const double *p,
                            const double *w, double *G) {
  if (!s->built || !s->core_static_jac_p) return -1;
  const int ng = s->ng, nz = s->nz, nq = s->nq, nf = s->nfit;
  double qc[2 * ng + nz + 1], pos[nz + 1];
  double *x = calloc(2 * (size_t)nq + (size_t)ng * nf + (size_t)nz * nf + 2, sizeof *x);
  if (!x) return -1;
  double *gc = x + 2 * (size_t)nq, *dl = gc + (size_t)ng * nf + 1; /* on the heap */
  memcpy(x, q, sizeof(double) * (size_t)nq); /* [q, 0]: at rest */
  int rc = ttb_subsys_core_state(s, t, x, NULL, p, w, qc, pos);
  if (rc || (rc = s->core_static_jac_p(t, qc, p, w, gc, dl))) {
    free(x);
    return rc;
  }
  memset(G, 0, sizeof(double) * (size_t)nq * (size_t)nf);
  for (int c = 0; c < nf; ++c) {
    double *col = G + (size_t)c * (size_t)nq;
    memcpy(col, gc + (size_t)ng * c, sizeof(double) * (size_t)ng);
    for (int k = 0; k < nz; ++k) {
      const ttb_subsys_point *pt = &s->points[k];
      if (dl[k + nz * c] != 0)
        ttb_sub_spread(ttb_subsys_sub(s, pt->sub), pt->line, pt->order, pos[k], -dl[k + nz * c],
                       col + ttb_subsys_first(s, pt->sub));
    }
  }
  free(x);
  return 0;
}
