/* ttb_simulate.c: one crossing of an instance (the end-time rule, the checks
   before the integration, the quasi-static response). */
#include "ttb_simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_static.h"

void ttb_simulate_defaults(ttb_simulate_opts *o) {
  memset(o, 0, sizeof *o);
  ttb_integrate_defaults(&o->integ);
}

int ttb_end_time(const ttb_model *m, const double *p, double given, const char *hint,
                 double *t_end, ttb_error *err) {
  int rc;
  if (!hint) hint = "--t-end";
  *t_end = given;
  if (given == 0.0) {
    if (!m->duration)
      return ttb_fail(err, TTB_EINVAL, "model %s names no duration: give an end time (%s)",
                      m->name, hint);
    if ((rc = m->duration(p, t_end)))
      return ttb_fail(err, TTB_EMODEL, "model %s: duration failed with code %d", m->name, rc);
  }
  if (!(*t_end > 0.0 && isfinite(*t_end)))
    return ttb_fail(err, TTB_EINVAL, "model %s: end time %g s%s is not a positive finite time%s%s%s",
                    m->name, *t_end,
                    given != 0.0 ? "" : " (the model's duration at these parameters)",
                    given != 0.0 ? "" : ": is a speed or a length zero? (or give ",
                    given != 0.0 ? "" : hint, given != 0.0 ? "" : ")");
  return 0;
}

/* The output schedule of o's integration over 0 .. t_end into io. */
static void schedule(const ttb_simulate_opts *o, double t_end, ttb_integrate_opts *io) {
  *io = o->integ;
  if (io->out_dt == 0.0 && io->out_every == 0) {
    if (o->outputs <= 0)
      io->out_every = 1;
    else if (ttb_stepper_adaptive(io->method))
      io->out_dt = t_end / (double)o->outputs;
    else if (io->dt > 0.0) /* a count beyond a long fails ttb_integrate's step limit */
      io->out_every =
          (long)fmin(1e15, fmax(1.0, floor(t_end / io->dt / (double)o->outputs + 0.5)));
  }
  if (o->samples > 0 && io->out_dt == 0.0) io->out_gap = t_end / (double)o->samples;
}

/* The quasi-static response of ttb_simulate_opts.quasi_static, to sink. */
static int quasi_static(ttb_instance *in, const ttb_simulate_opts *o, const ttb_integrate_opts *io,
                        ttb_output_fn sink, void *ctx, ttb_integrate_stats *stats,
                        ttb_error *err) {
  const ttb_model *m = in->model;
  long outputs = o->outputs > 0 ? o->outputs : TTB_SIMULATE_OUTPUTS;
  double dt = io->out_dt > 0.0 ? io->out_dt : in->t_end / (double)outputs;
  long n = (long)ceil(in->t_end / dt - 1e-9), j;
  double *x = calloc(2 * (size_t)m->nx, sizeof *x), *xdot = x + m->nx;
  int rc = 0, it;
  if (!x) return ttb_fail(err, TTB_ENOMEM, "out of memory for model %s", m->name);
  memset(stats, 0, sizeof *stats);
  memcpy(x, in->x0, sizeof(double) * (size_t)m->nq); /* the equilibrium at t = 0 */
  double *back = calloc((size_t)m->nq + 1, sizeof *back), t_prev = 0.0;
  if (!back) {
    free(x);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for model %s", m->name);
  }
  for (j = 0; j <= n && rc == 0; j++) {
    double t = j == n ? in->t_end : j * dt;
    memcpy(back, x, sizeof(double) * (size_t)m->nq);
    rc = ttb_static_solve(m, in->p, in->w, t, x, NULL, &it, err);
    /* a Newton start too far from the new equilibrium (a wheel that would
       lift off the rail where it was): walk there in halved steps */
    for (int halves = 1; rc && halves <= 12; halves++) {
      long k, parts = 1L << halves;
      memcpy(x, back, sizeof(double) * (size_t)m->nq);
      for (k = 1, rc = 0; k <= parts && rc == 0; k++)
        rc = ttb_static_solve(m, in->p, in->w, t_prev + (t - t_prev) * k / parts, x, NULL, &it, err);
      stats->nrhs += it;
    }
    t_prev = t;
    if (rc) {
      char what[TTB_ERROR_MAX];
      snprintf(what, sizeof what, "%s", err ? err->msg : "");
      rc = ttb_fail(err, rc, "quasi-static response at t = %g s: %s", t, what);
      break;
    }
    stats->steps++, stats->nrhs += it;
    stats->t = t;
    rc = sink(ctx, t, x, xdot, err);
  }
  free(back);
  free(x);
  return rc;
}

int ttb_simulate(ttb_instance *in, const ttb_simulate_opts *o, ttb_output_fn sink, void *ctx,
                 ttb_integrate_stats *stats, ttb_error *err) {
  ttb_simulate_start st;
  ttb_integrate_opts io;
  ttb_integrate_stats mine;
  ttb_system sys;
  double t_end;
  int rc;
  if (o->quasi_static && o->from_rest)
    return ttb_fail(err, TTB_EINVAL, "a quasi-static response is a sequence of static "
                    "equilibria: it cannot start from rest");
  if (!stats) stats = &mine;
  if ((rc = ttb_instance_update(in, err)) ||
      (rc = ttb_end_time(in->model, in->p, o->t_end, o->t_end_hint, &t_end, err)))
    return rc;
  in->t_end = t_end;
  if ((rc = ttb_instance_check_inputs(in, 0.0, t_end, err))) return rc;
  schedule(o, t_end, &io);
  if (o->from_rest)
    memset(in->x0, 0, sizeof(double) * (size_t)in->model->nx);
  else if ((rc = ttb_instance_equilibrium(in, 0.0, err)))
    return rc;
  if ((rc = ttb_instance_check_modes(in, 0.0, &io, &st.unstable, &st.omega2_min, err))) return rc;
  st.t_end = t_end;
  st.integ = &io;
  if (o->ready && (rc = o->ready(ctx, in, &st, err))) return rc;
  if (o->quasi_static) return quasi_static(in, o, &io, sink, ctx, stats, err);
  sys = ttb_instance_system(in);
  return ttb_integrate(&sys, 0.0, in->x0, t_end, &io, sink, ctx, stats, err);
}
