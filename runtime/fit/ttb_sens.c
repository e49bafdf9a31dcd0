/* ttb_sens.c: the augmented state + sensitivity system and its initial and
   output sensitivities. */
#include "ttb_sens.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_names.h"
#include "ttb_static.h"

struct ttb_sens {
  const ttb_model *m;
  ttb_instance *in;       /* the model at the parameters set */
  int nf, with_sens, nqa; /* nqa: coordinates of the system integrated now */
  int *cols, *pidx;       /* jac_p column and parameter index of each p_k */
  /* scratch of the augmented rhs, the initial state and the outputs */
  double *x, *xd, *sx, *sxd, *jx, *jp, *g, *ojx, *oja, *ojp;
  ttb_sparsity aug_sp; /* the block-diagonal Newton Jacobian of aug */
  ttb_system aug, plain;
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

/* The augmented rhs (params: the ttb_sens, whose scratch it writes). */
static int aug_rhs(double t, const double *X, double *Xd, void *params) {
  ttb_sens *s = params;
  const ttb_model *m = s->m;
  const ttb_sparsity *sp = m->jac_x_sparsity;
  const double *p = s->in->p, *w = s->in->w;
  int k, j, e, rc;
  gather(s, X, 0, s->x);
  if ((rc = m->jac_x(t, s->x, p, w, s->xd, s->jx))) return rc;
  if ((rc = m->jac_p(t, s->x, p, w, s->jp))) return rc;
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

/* The augmented system's Newton Jacobian diag(J_x, ..., J_x) in aug_sp order
   (see ttb_sens.h); Xd, when wanted, the augmented rhs. */
static int aug_jac(double t, const double *X, double *Xd, double *jac, void *params) {
  ttb_sens *s = params;
  const ttb_model *m = s->m;
  const int *colind = m->jac_x_sparsity->colind, nqa = s->aug.nx / 2;
  int c, rc;
  if (Xd) {
    if ((rc = aug_rhs(t, X, Xd, params))) return rc;
  } else {
    gather(s, X, 0, s->x);
    if ((rc = m->jac_x(t, s->x, s->in->p, s->in->w, NULL, s->jx))) return rc;
  }
  for (c = 0; c < s->aug.nx; c++) { /* column c: block b, model column j */
    int j = (c % nqa) % m->nq + (c >= nqa) * m->nq;
    size_t len = (size_t)(colind[j + 1] - colind[j]);
    memcpy(jac, s->jx + colind[j], sizeof(double) * len);
    jac += len;
  }
  return 0;
}

/* aug_sp: block b of column c holds J_x's column j at rows mapped like the
   state (q rows into the Q part of block b, q' rows into its V part). */
static int aug_sparsity(ttb_sens *s, ttb_error *err) {
  const ttb_model *m = s->m;
  const ttb_sparsity *sp = m->jac_x_sparsity;
  const int nxa = s->aug.nx, nqa = nxa / 2, nq = m->nq;
  int *colind = malloc(sizeof(int) * ((size_t)nxa + 1 + (size_t)sp->colind[m->nx] * (1 + s->nf)));
  int *row, c, k, at = 0;
  if (!colind) return ttb_fail(err, TTB_ENOMEM, "out of memory for the sensitivities");
  row = colind + nxa + 1;
  for (c = 0; c < nxa; c++) {
    int b = (c % nqa) / nq, j = (c % nqa) % nq + (c >= nqa) * nq;
    colind[c] = at;
    for (k = sp->colind[j]; k < sp->colind[j + 1]; k++)
      row[at++] = sp->row[k] < nq ? b * nq + sp->row[k] : nqa + b * nq + sp->row[k] - nq;
  }
  colind[nxa] = at;
  s->aug_sp.nrow = s->aug_sp.ncol = nxa;
  s->aug_sp.colind = colind;
  s->aug_sp.row = row;
  return 0;
}

/* State component i of X, named like the model's (ttb_state_name), the
   sensitivity of coordinate q to p_k as "dq/dp_k". */
static const char *aug_state_name(const void *params, int i, char *buf, size_t size) {
  const ttb_sens *s = params;
  const ttb_model *m = s->m;
  int velocity = i >= s->nqa, b = (i % s->nqa) / m->nq, j = (i % s->nqa) % m->nq;
  if (b == 0) return ttb_state_name(m, j + velocity * m->nq, buf, size);
  snprintf(buf, size, "d%s/d%s%s", m->coord_names[j], m->param_names[s->pidx[b - 1]],
           velocity ? " d/dt" : "");
  return buf;
}

static int aug_explain(const void *params, int rc, const char *context, ttb_error *err) {
  return ttb_model_fail(err, ((const ttb_sens *)params)->m, "rhs", rc, context);
}

void ttb_sens_free(ttb_sens *s) {
  if (!s) return;
  ttb_instance_free(s->in);
  free((int *)s->aug_sp.colind);
  free(s->cols);
  free(s->x);
  free(s);
}

int ttb_sens_alloc(ttb_sens **out, const ttb_model *m, int nf, const int *cols, ttb_error *err) {
  ttb_sens *s = calloc(1, sizeof *s);
  size_t nx = (size_t)m->nx, nq = (size_t)m->nq, ny = (size_t)m->ny, nfit = (size_t)m->nfit, n;
  size_t nnz = m->jac_x_sparsity ? (size_t)m->jac_x_sparsity->colind[m->nx] : 0;
  int k;
  *out = NULL;
  if (!s) return ttb_fail(err, TTB_ENOMEM, "out of memory for sensitivities");
  s->m = m;
  s->nf = nf;
  n = 4 * nx + nnz + nx * nfit + nq * nfit + ny * (nx + nq + nfit);
  s->x = malloc(sizeof(double) * n);
  s->cols = malloc(sizeof(int) * (size_t)(2 * nf + 1));
  if (!s->x || !s->cols || !(s->in = ttb_instance_new(m, err))) {
    ttb_sens_free(s);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the sensitivities of model %s", m->name);
  }
  s->xd = s->x + nx, s->sx = s->xd + nx, s->sxd = s->sx + nx, s->jx = s->sxd + nx;
  s->jp = s->jx + nnz, s->g = s->jp + nx * nfit;
  s->ojx = s->g + nq * nfit, s->oja = s->ojx + ny * nx, s->ojp = s->oja + ny * nq;
  s->pidx = s->cols + nf;
  for (k = 0; k < nf; k++) {
    if (cols[k] < 0 || cols[k] >= m->nfit) {
      ttb_sens_free(s);
      return ttb_fail(err, TTB_EINVAL, "model %s: jac_p has no column %d", m->name, cols[k]);
    }
    s->cols[k] = cols[k];
    s->pidx[k] = m->fit_params[cols[k]];
  }
  s->aug.nx = 2 * m->nq * (1 + nf);
  s->aug.rhs = aug_rhs;
  s->aug.params = s;
  s->aug.name = s->in->label;
  s->aug.state_name = aug_state_name;
  s->aug.explain = aug_explain;
  if (m->jac_x && aug_sparsity(s, err)) {
    ttb_sens_free(s);
    return TTB_ENOMEM;
  }
  s->aug.jac = m->jac_x ? aug_jac : NULL;
  s->aug.jac_sparsity = m->jac_x ? &s->aug_sp : NULL;
  s->plain = ttb_instance_system(s->in);
  s->nqa = m->nq;
  *out = s;
  return 0;
}

ttb_instance *ttb_sens_instance(ttb_sens *s) { return s->in; }

int ttb_sens_set_params(ttb_sens *s, const double *p, int with_sens, ttb_error *err) {
  ttb_instance_set_params(s->in, p);
  s->with_sens = with_sens && s->nf > 0;
  s->nqa = s->with_sens ? s->aug.nx / 2 : s->m->nq;
  return ttb_instance_update(s->in, err);
}

const ttb_system *ttb_sens_system(const ttb_sens *s) { return s->with_sens ? &s->aug : &s->plain; }

/* A model function fn's failure rc at time t. */
static int model_fail(const ttb_sens *s, const char *fn, int rc, double t, ttb_error *err) {
  char at[48];
  snprintf(at, sizeof at, "at t = %.10g s", t);
  return ttb_model_fail(err, s->m, fn, rc, at);
}

/* dq0/dp_k = -K^-1 dg/dp_k into the Q part of X0 (whose blocks 1 .. nf lie
   one after the other, nq each), dg/dp from static_jac_p at the equilibrium
   q0 = s->x, K solved as the static solver solves it (sparse for a large
   model: no nq x nq matrix). */
static int static_sensitivities(ttb_sens *s, double t0, double *X0, ttb_error *err) {
  const ttb_model *m = s->m;
  const int nq = m->nq;
  const double *p = s->in->p, *w = s->in->w;
  int k, i, rc;
  if ((rc = m->static_jac_p(t0, s->x, p, w, s->g)))
    return model_fail(s, "static_jac_p", rc, t0, err);
  for (k = 0; k < s->nf; k++)
    for (i = 0; i < nq; i++) X0[(size_t)(1 + k) * nq + i] = -s->g[i + (size_t)s->cols[k] * nq];
  if ((rc = ttb_static_solve_columns(m, p, w, t0, s->x, s->nf, X0 + nq, err)) && err) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err->msg);
    snprintf(err->msg, sizeof err->msg, "initial sensitivities: %.2000s", msg);
  }
  return rc;
}

int ttb_sens_initial_state(ttb_sens *s, double t0, int from_rest, double *X0, ttb_error *err) {
  memset(X0, 0, sizeof(double) * 2 * (size_t)s->nqa);
  if (from_rest) return 0;
  memcpy(s->x, s->in->x0, sizeof(double) * (size_t)s->m->nx);
  scatter(s, s->x, 0, X0);
  return s->with_sens ? static_sensitivities(s, t0, X0, err) : 0;
}

/* dy_k = Jx S_k + Ja dq''/dp_k + Jp e_k, S_k and its derivative from the
   sensitivity blocks of X and Xdot (the latter the augmented rhs, whose lower
   half is dq''/dp_k = (J_x S_k + J_p)[nq..nx)). */
int ttb_sens_outputs(ttb_sens *s, double t, const double *X, const double *Xdot, double *y,
                     double *dy, ttb_error *err) {
  const ttb_model *m = s->m;
  const int nq = m->nq, ny = m->ny;
  const double *p = s->in->p, *w = s->in->w;
  int k, i, j, rc;
  gather(s, X, 0, s->x);
  gather(s, Xdot, 0, s->xd);
  if ((rc = m->outputs(t, s->x, s->xd, p, w, y))) return model_fail(s, "outputs", rc, t, err);
  if (!s->with_sens || !dy) return 0;
  if ((rc = m->outputs_jac(t, s->x, s->xd, p, w, s->ojx, s->oja, s->ojp)))
    return model_fail(s, "outputs_jac", rc, t, err);
  for (k = 0; k < s->nf; k++) {
    double *d = dy + (size_t)k * ny;
    gather(s, X, 1 + k, s->sx);
    gather(s, Xdot, 1 + k, s->sxd);
    memcpy(d, s->ojp + (size_t)s->cols[k] * ny, sizeof(double) * (size_t)ny);
    for (j = 0; j < m->nx; j++)
      for (i = 0; i < ny; i++) d[i] += s->ojx[i + (size_t)j * ny] * s->sx[j];
    for (j = 0; j < nq; j++)
      for (i = 0; i < ny; i++) d[i] += s->oja[i + (size_t)j * ny] * s->sxd[nq + j];
  }
  return 0;
}
