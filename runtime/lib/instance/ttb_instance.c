/* ttb_instance.c: a model with its parameters, work array, inputs and initial state. */
#include "ttb_instance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_modes.h"
#include "ttb_names.h"
#include "ttb_params.h"
#include "ttb_spline.h"
#include "ttb_static.h"

ttb_instance *ttb_instance_new(const ttb_model *m, ttb_error *err) {
  ttb_instance *in = calloc(1, sizeof *in);
  if (!in) {
    ttb_fail(err, TTB_ENOMEM, "model %s: out of memory", m->name);
    return NULL;
  }
  in->model = m;
  in->p = malloc(sizeof(double) * (size_t)(m->np + 1));
  in->x0 = calloc((size_t)m->nx + 1, sizeof(double));
  in->inputs = calloc((size_t)m->ninput + 1, sizeof *in->inputs);
  if (!in->p || !in->x0 || !in->inputs) {
    ttb_instance_free(in);
    ttb_fail(err, TTB_ENOMEM, "model %s: out of memory", m->name);
    return NULL;
  }
  ttb_params_defaults(m, in->p);
  snprintf(in->label, sizeof in->label, "model %s", m->name);
  return in;
}

void ttb_instance_free(ttb_instance *in) {
  int k;
  if (!in) return;
  for (k = 0; in->inputs && k < in->model->ninput; k++) {
    free((double *)in->inputs[k].s.values);
    free((double *)in->inputs[k].s.x);
    free((char *)in->inputs[k].s.file);
  }
  free(in->inputs);
  free(in->p);
  free(in->w);
  free(in->x0);
  free(in);
}

int ttb_instance_set(ttb_instance *in, const char *name, double value, ttb_error *err) {
  const ttb_model *m = in->model;
  int i = ttb_param_index(m, name);
  if (i < 0) return ttb_unknown_param(err, m, name);
  return ttb_instance_set_index(in, i, value, err);
}

int ttb_instance_set_index(ttb_instance *in, int i, double value, ttb_error *err) {
  const ttb_model *m = in->model;
  if (i < 0 || i >= m->np)
    return ttb_fail(err, TTB_EPARAM, "model %s has no parameter %d", m->name, i);
  if (!isfinite(value))
    return ttb_fail(err, TTB_EPARAM, "parameter %s: value %g is not a finite number",
                    m->param_names[i], value);
  in->p[i] = value;
  in->updated = 0;
  return 0;
}

int ttb_instance_assign(ttb_instance *in, const char *assignment, ttb_error *err) {
  int rc = ttb_params_set(in->model, in->p, assignment, err);
  if (rc == 0) in->updated = 0;
  return rc;
}

void ttb_instance_set_params(ttb_instance *in, const double *p) {
  if (in->model->np > 0) memcpy(in->p, p, sizeof(double) * (size_t)in->model->np);
  in->updated = 0;
}

/* Doubles of the spline table of an attached profile (0 when none). */
static long table_size(const ttb_input_store *st) {
  if (!st->s.n) return 0;
  return st->s.x ? TTB_SPLINE_KNOTS_SIZE(st->s.n) : TTB_SPLINE_SIZE(st->s.n);
}

int ttb_instance_update(ttb_instance *in, ttb_error *err) {
  const ttb_model *m = in->model;
  long size = m->nwork > 0 ? m->nwork : 1, at;
  int k, rc;
  for (k = 0; k < m->ninput; k++) size += table_size(&in->inputs[k]);
  if (size != in->nw) {
    double *w = realloc(in->w, sizeof(double) * (size_t)size);
    if (!w)
      return ttb_fail(err, TTB_ENOMEM, "model %s: no memory for a work array of %ld values",
                      m->name, size);
    in->w = w;
    in->nw = size;
  }
  memset(in->w, 0, sizeof(double) * (size_t)size);
  if ((rc = m->precompute(in->p, in->w)))
    return ttb_model_fail(err, m, "precompute", rc, "with these parameters");
  at = m->nwork > 0 ? m->nwork : 1;
  for (k = 0; k < m->ninput; k++) {
    const ttb_input_store *st = &in->inputs[k];
    if (!st->s.n) continue;
    if (st->s.x) /* checked by attach */
      ttb_spline_build_knots(st->s.x, st->s.values, st->s.n, in->w + at);
    else
      ttb_spline_build(st->x0, st->h, st->s.n, st->s.values, in->w + at);
    in->w[m->input_base + k] = (double)at;
    at += table_size(st);
  }
  in->t_end = 0.0;
  if (m->duration && (rc = m->duration(in->p, &in->t_end)))
    return ttb_fail(err, TTB_EMODEL, "model %s: duration failed with code %d", m->name, rc);

  in->updated = 1;
  return 0;
}

int ttb_instance_equilibrium(ttb_instance *in, double t0, ttb_error *err) {
  int rc;
  if (!in->updated && (rc = ttb_instance_update(in, err))) return rc;
  return ttb_initial_state(in->model, in->p, in->w, t0, in->x0, err);
}

int ttb_instance_check_modes(const ttb_instance *in, double t0, const ttb_integrate_opts *o,
                             int *unstable, double *omega2_min, ttb_error *err) {
  const ttb_model *m = in->model;
  double *omega2;
  ttb_error ignored;
  int rc = 0;
  *unstable = 0;
  *omega2_min = 0.0;
  if (!m->mass || !m->static_residual || !m->stiff_sparsity || m->nq == 0) return 0;
  if (m->nq > TTB_CHECK_MODES_MAX) return 0; /* a dense eigenproblem of O(nq^3): see the header */
  if (!(omega2 = malloc(sizeof(double) * (size_t)m->nq)))
    return ttb_fail(err, TTB_ENOMEM, "model %s: out of memory for its modes", m->name);
  if (ttb_modes(m, in->p, in->w, t0, in->x0, NULL, m->nq, omega2, NULL, &ignored) == 0) {
    *unstable = ttb_modes_unstable(m->nq, omega2);
    *omega2_min = omega2[0];
    rc = ttb_integrate_check_omega(o, sqrt(fmax(omega2[m->nq - 1], 0.0)), in->label, err);
  }
  free(omega2);
  return rc;
}

int ttb_instance_report(const ttb_instance *in, const char *name, double *value,
                        ttb_error *err) {
  const ttb_model *m = in->model;
  double *r;
  int i = ttb_report_index(m, name), rc;
  if (i < 0) {
    char tail[TTB_DID_YOU_MEAN_MAX];
    return ttb_fail(err, TTB_EINVAL, "model %s has no report '%s'%s", m->name, name,
                    ttb_did_you_mean(name, m->report_names, m->nreport, " (it has none)", tail,
                                     sizeof tail));
  }
  if (!(r = malloc(sizeof(double) * (size_t)m->nreport)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  if ((rc = m->reports(in->p, r)))
    rc = ttb_fail(err, TTB_EMODEL, "model %s: reports failed with code %d", m->name, rc);
  else
    *value = r[i];
  free(r);
  return rc;
}

/* ---- the model as a ttb_system ---- */

static int model_rhs(double t, const double *x, double *xdot, void *params) {
  const ttb_instance *in = params;
  return in->model->rhs(t, x, in->p, in->w, xdot);
}

static int model_jac(double t, const double *x, double *xdot, double *jac, void *params) {
  const ttb_instance *in = params;
  return in->model->jac_x(t, x, in->p, in->w, xdot, jac);
}

static const char *model_state_name(const void *params, int i, char *buf, size_t size) {
  return ttb_state_name(((const ttb_instance *)params)->model, i, buf, size);
}

static int model_explain(const void *params, int rc, const char *context, ttb_error *err) {
  return ttb_model_fail(err, ((const ttb_instance *)params)->model, "rhs", rc, context);
}

ttb_system ttb_instance_system(const ttb_instance *in) {
  ttb_system s;
  memset(&s, 0, sizeof s);
  s.nx = in->model->nx;
  s.rhs = model_rhs;
  s.jac = in->model->jac_x ? model_jac : NULL;
  s.jac_sparsity = in->model->jac_x_sparsity;
  s.params = (void *)in;
  s.second_order = 1;
  s.name = in->label;
  s.state_name = model_state_name;
  s.explain = model_explain;
  return s;
}
