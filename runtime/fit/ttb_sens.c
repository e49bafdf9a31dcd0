/* ttb_sens.c: the augmented state + sensitivity system and its initial and
   output sensitivities. */
#include "ttb_sens.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_lu.h"
#include "ttb_names.h"
#include "ttb_static.h"

#define FD_REL 1e-6 /* central-difference step relative to |p_k| */

struct ttb_sens {
  const ttb_model *m;
  int nf, with_sens, nqa; /* nqa: coordinates of the system integrated now */
  int *cols, *pidx;       /* jac_p column and parameter index of each p_k */
  double *h;              /* nf difference steps */
  double *p, *pp, *pm;    /* p; nf rows of p + h_k e_k and p - h_k e_k */
  double *w, *wp, *wm;    /* their work arrays (nwork each) */
  /* scratch of the augmented rhs and of the outputs */
  double *x, *xd, *sx, *sxd, *xa, *xda, *jx, *jp, *y1, *y2, *kd, *g1, *g2;
  int *piv;
  ttb_model aug;
  char **names;
};

/* x = block b of X (b = 0 the state, 1 + k the sensitivity to p_k). */
static void gather(const ttb_sens *s, const double *X, int b, double *x) {
  int nq = s->m->nq;
  memcpy(x, X + (size_t)b * nq, sizeof(double) * (size_t)nq);
  memcpy(x + nq, X + s->nqa + (size_t)b * nq, sizeof(double) * (size_t)nq);
}

static void scatter(const ttb_sens *s, const double *x, int b, double *X) {
  int nq = s->m->nq;
  memcpy(X + (size_t)b * nq, x, sizeof(double) * (size_t)nq);
  memcpy(X + s->nqa + (size_t)b * nq, x + nq, sizeof(double) * (size_t)nq);
}

/* The augmented rhs; w is the ttb_sens itself (see ttb_sens_w). */
static int aug_rhs(double t, const double *X, const double *p, const double *w, double *Xd) {
  const ttb_sens *s = (const ttb_sens *)(const void *)w;
  const ttb_model *m = s->m;
  const ttb_sparsity *sp = m->jac_x_sparsity;
  int k, j, e, rc;
  gather(s, X, 0, s->x);
  if ((rc = m->jac_x(t, s->x, p, s->w, s->xd, s->jx))) return rc;
  if ((rc = m->jac_p(t, s->x, p, s->w, s->jp))) return rc;
  scatter(s, s->xd, 0, Xd);
  for (k = 0; k < s->nf; k++) {
    gather(s, X, 1 + k, s->sx);
    memcpy(s->sxd, s->jp + (size_t)s->cols[k] * m->nx, sizeof(double) * (size_t)m->nx);
    for (j = 0; j < m->nx; j++)
      for (e = sp->colind[j]; e < sp->colind[j + 1]; e++) s->sxd[sp->row[e]] += s->jx[e] * s->sx[j];
    scatter(s, s->sxd, 1 + k, Xd);
  }
  return 0;
}

void ttb_sens_free(ttb_sens *s) {
  int i;
  if (!s) return;
  if (s->names)
    for (i = s->m->nq; i < s->aug.nq; i++) free(s->names[i]);
  free(s->names);
  free(s->cols);
  free(s->h);
  free(s->x);
  free(s->piv);
  free(s);
}

int ttb_sens_alloc(ttb_sens **out, const ttb_model *m, int nf, const int *cols, ttb_error *err) {
  ttb_sens *s = calloc(1, sizeof *s);
  size_t nx = (size_t)m->nx, nw = (size_t)(m->nwork > 0 ? m->nwork : 1), np = (size_t)m->np;
  size_t nnz = m->jac_x_sparsity ? (size_t)m->jac_x_sparsity->colind[m->nx] : 0, n;
  int k, b, j;
  *out = NULL;
  if (!s) return ttb_fail(err, TTB_ENOMEM, "out of memory for sensitivities");
  s->m = m;
  s->nf = nf;
  n = 8 * nx + nnz + nx * (size_t)m->nfit + 2 * (size_t)m->ny + 3 * (size_t)m->nq * m->nq +
      np * (1 + 2 * (size_t)nf) + nw * (1 + 2 * (size_t)nf);
  s->x = malloc(sizeof(double) * n);
  s->cols = malloc(sizeof(int) * (size_t)(2 * nf + 1));
  s->h = malloc(sizeof(double) * (size_t)(nf + 1));
  s->piv = malloc(sizeof(int) * (size_t)(m->nq + 1));
  s->names = calloc((size_t)m->nq * (size_t)(1 + nf), sizeof(char *));
  if (!s->x || !s->cols || !s->h || !s->piv || !s->names) goto oom;
  s->xd = s->x + nx, s->sx = s->xd + nx, s->sxd = s->sx + nx;
  s->xa = s->sxd + nx, s->xda = s->xa + nx, s->g1 = s->xda + nx, s->g2 = s->g1 + nx;
  s->jx = s->g2 + nx, s->jp = s->jx + nnz, s->y1 = s->jp + nx * (size_t)m->nfit;
  s->y2 = s->y1 + m->ny, s->kd = s->y2 + m->ny;
  s->p = s->kd + 3 * (size_t)m->nq * m->nq, s->pp = s->p + np, s->pm = s->pp + np * nf;
  s->w = s->pm + np * nf, s->wp = s->w + nw, s->wm = s->wp + nw * nf;
  s->pidx = s->cols + nf;
  for (k = 0; k < nf; k++) {
    if (cols[k] < 0 || cols[k] >= m->nfit) {
      ttb_sens_free(s);
      return ttb_fail(err, TTB_EINVAL, "model %s: jac_p has no column %d", m->name, cols[k]);
    }
    s->cols[k] = cols[k];
    s->pidx[k] = m->fit_params[cols[k]];
  }
  s->aug.abi = m->abi;
  s->aug.name = m->name;
  s->aug.source = m->source;
  s->aug.nq = m->nq * (1 + nf);
  s->aug.nx = 2 * s->aug.nq;
  s->aug.np = m->np;
  s->aug.coord_names = (const char *const *)s->names;
  s->aug.rhs = aug_rhs;
  for (j = 0; j < m->nq; j++) s->names[j] = (char *)m->coord_names[j];
  for (b = 1; b <= nf; b++)
    for (j = 0; j < m->nq; j++) {
      const char *c = m->coord_names[j], *pn = m->param_names[s->pidx[b - 1]];
      size_t len = strlen(c) + strlen(pn) + 6;
      if (!(s->names[b * m->nq + j] = malloc(len))) goto oom;
      snprintf(s->names[b * m->nq + j], len, "d%s/d%s", c, pn);
    }
  s->nqa = m->nq;
  *out = s;
  return 0;
oom:
  ttb_sens_free(s);
  return ttb_fail(err, TTB_ENOMEM, "out of memory for the sensitivities of model %s", m->name);
}

static int precompute(const ttb_sens *s, const double *p, double *w, ttb_error *err) {
  int rc = s->m->precompute(p, w);
  return rc ? ttb_model_fail(err, s->m, "precompute", rc, "for these parameters") : 0;
}

int ttb_sens_set_params(ttb_sens *s, const double *p, int with_sens, ttb_error *err) {
  const ttb_model *m = s->m;
  size_t np = (size_t)m->np, nw = (size_t)(m->nwork > 0 ? m->nwork : 1);
  int k, rc;
  memcpy(s->p, p, sizeof(double) * np);
  s->with_sens = with_sens && s->nf > 0;
  s->nqa = s->with_sens ? s->aug.nq : m->nq;
  if ((rc = precompute(s, s->p, s->w, err))) return rc;
  if (!s->with_sens) return 0;
  for (k = 0; k < s->nf; k++) {
    double pk = p[s->pidx[k]];
    double *pp = s->pp + k * np, *pm = s->pm + k * np;
    s->h[k] = pk != 0.0 ? FD_REL * fabs(pk) : FD_REL;
    memcpy(pp, p, sizeof(double) * np);
    memcpy(pm, p, sizeof(double) * np);
    pp[s->pidx[k]] += s->h[k];
    pm[s->pidx[k]] -= s->h[k];
    if ((rc = precompute(s, pp, s->wp + k * nw, err)) ||
        (rc = precompute(s, pm, s->wm + k * nw, err)))
      return rc;
  }
  return 0;
}

const ttb_model *ttb_sens_system(const ttb_sens *s) { return s->with_sens ? &s->aug : s->m; }
const double *ttb_sens_p(const ttb_sens *s) { return s->p; }
const double *ttb_sens_w(const ttb_sens *s) {
  return s->with_sens ? (const double *)(const void *)s : s->w;
}

/* Dense column-major K from its CSC values, and each column's largest |entry|. */
/* dq0/dp_k = -K^-1 (g(p + h e_k) - g(p - h e_k)) / 2h into the Q part of X0. */
static int static_sensitivities(ttb_sens *s, double t0, double *X0, ttb_error *err) {
  const ttb_model *m = s->m;
  const int nq = m->nq;
  size_t np = (size_t)m->np, nw = (size_t)(m->nwork > 0 ? m->nwork : 1);
  double *kv = s->kd, *a = kv + (size_t)nq * nq, *colmax = a + (size_t)nq * nq;
  int k, i, rc, sing;
  if ((rc = m->static_residual(t0, s->x, s->p, s->w, NULL, kv)))
    return ttb_fail(err, TTB_EMODEL, "model %s: static_residual failed with code %d", m->name, rc);
  ttb_csc_to_dense(m->stiff_sparsity, kv, a, colmax);
  if ((sing = ttb_lu_factor(nq, a, s->piv, colmax, 1e-12)) >= 0)
    return ttb_fail(err, TTB_ESINGULAR,
                    "model %s: initial sensitivities: K = dg/dq is singular at coordinate %s",
                    m->name, m->coord_names[sing]);
  for (k = 0; k < s->nf; k++) {
    if ((rc = m->static_residual(t0, s->x, s->pp + k * np, s->wp + k * nw, s->g1, NULL)) ||
        (rc = m->static_residual(t0, s->x, s->pm + k * np, s->wm + k * nw, s->g2, NULL)))
      return ttb_fail(err, TTB_EMODEL, "model %s: static_residual failed with code %d", m->name,
                      rc);
    for (i = 0; i < nq; i++) s->g1[i] = -(s->g1[i] - s->g2[i]) / (2.0 * s->h[k]);
    ttb_lu_solve(nq, a, s->piv, s->g1);
    memcpy(X0 + (size_t)(1 + k) * nq, s->g1, sizeof(double) * (size_t)nq);
  }
  return 0;
}

int ttb_sens_initial_state(ttb_sens *s, double t0, int from_rest, double *X0, ttb_error *err) {
  const ttb_model *m = s->m;
  int rc;
  memset(X0, 0, sizeof(double) * 2 * (size_t)s->nqa);
  if (from_rest) return 0;
  if ((rc = ttb_initial_state(m, s->p, s->w, t0, s->x, err))) return rc;
  scatter(s, s->x, 0, X0);
  return s->with_sens ? static_sensitivities(s, t0, X0, err) : 0;
}

static int outputs(const ttb_sens *s, double t, const double *x, const double *xd,
                   const double *p, const double *w, double *y, ttb_error *err) {
  int rc = s->m->outputs(t, x, xd, p, w, y);
  if (rc)
    return ttb_fail(err, TTB_EMODEL, "model %s: outputs failed with code %d at t = %.10g s",
                    s->m->name, rc, t);
  return 0;
}

int ttb_sens_outputs(ttb_sens *s, double t, const double *X, const double *Xdot, double *y,
                     double *dy, ttb_error *err) {
  const ttb_model *m = s->m;
  size_t np = (size_t)m->np, nw = (size_t)(m->nwork > 0 ? m->nwork : 1);
  int k, i, rc;
  gather(s, X, 0, s->x);
  gather(s, Xdot, 0, s->xd);
  if ((rc = outputs(s, t, s->x, s->xd, s->p, s->w, y, err))) return rc;
  if (!s->with_sens || !dy) return 0;
  for (k = 0; k < s->nf; k++) {
    double h = s->h[k];
    gather(s, X, 1 + k, s->sx);
    gather(s, Xdot, 1 + k, s->sxd);
    for (i = 0; i < m->nx; i++) s->xa[i] = s->x[i] + h * s->sx[i], s->xda[i] = s->xd[i] + h * s->sxd[i];
    if ((rc = outputs(s, t, s->xa, s->xda, s->pp + k * np, s->wp + k * nw, s->y1, err))) return rc;
    for (i = 0; i < m->nx; i++) s->xa[i] = s->x[i] - h * s->sx[i], s->xda[i] = s->xd[i] - h * s->sxd[i];
    if ((rc = outputs(s, t, s->xa, s->xda, s->pm + k * np, s->wm + k * nw, s->y2, err))) return rc;
    for (i = 0; i < m->ny; i++) dy[i + (size_t)k * m->ny] = (s->y1[i] - s->y2[i]) / (2.0 * h);
  }
  return 0;
}
