/* ttb_simulate.c: one crossing of an instance (the end-time rule, the checks
   before the integration, the quasi-static response, the integration at
   given output times). */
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
  if (o->times) return; /* the times are the schedule */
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

/* A sink that keeps the state it is handed, the start of the next segment. */
typedef struct segment {
  ttb_output_fn sink;
  void *ctx;
  double *x;
  int nx;
} segment;

static int keep(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  segment *sg = ctx;
  memcpy(sg->x, x, sizeof(double) * (size_t)sg->nx);
  return sg->sink(sg->ctx, t, x, xdot, err);
}

/* sys from x0 (2 nx values: the state, then a scratch one) at o->times. */
static int integrate_times(const ttb_system *sys, double *x0, double t_end,
                           const ttb_simulate_opts *o, ttb_integrate_opts *io, ttb_output_fn sink,
                           void *ctx, ttb_integrate_stats *stats, ttb_error *err) {
  const double *t = o->times;
  segment sg = {sink, ctx, x0 + sys->nx, sys->nx};
  ttb_integrate_stats one;
  long i;
  int rc = 0;
  if (o->ntimes == 1) io->out_dt = t_end;
  if (io->out_dt > 0.0)
    return ttb_integrate(sys, 0.0, x0, o->ntimes > 1 ? t[o->ntimes - 1] : t_end, io, sink, ctx,
                         stats, err);
  memset(stats, 0, sizeof *stats);
  memcpy(sg.x, x0, sizeof(double) * (size_t)sys->nx);
  for (i = 1; i < o->ntimes && !rc; i++) {
    memcpy(x0, sg.x, sizeof(double) * (size_t)sys->nx);
    io->out_dt = t[i] - t[i - 1];
    rc = ttb_integrate(sys, t[i - 1], x0, t[i], io, keep, &sg, &one, err);
    stats->steps += one.steps, stats->rejected += one.rejected, stats->nrhs += one.nrhs;
    stats->njac += one.njac, stats->nsetup += one.nsetup, stats->t = one.t;
    stats->err_est_max = fmax(stats->err_est_max, one.err_est_max);
  }
  return rc;
}

int ttb_simulate(ttb_instance *in, const ttb_simulate_opts *o, ttb_output_fn sink, void *ctx,
                 ttb_integrate_stats *stats, ttb_error *err) {
  ttb_simulate_start st;
  ttb_integrate_opts io;
  ttb_integrate_stats mine;
  ttb_system own = ttb_instance_system(in);
  const ttb_system *sys = o->system ? o->system : &own;
  double t_end, *x = NULL;
  int rc;
  if (o->quasi_static && o->from_rest)
    return ttb_fail(err, TTB_EINVAL, "a quasi-static response is a sequence of static "
                    "equilibria: it cannot start from rest");
  if (!stats) stats = &mine;
  if ((rc = ttb_instance_update(in, err)) ||
      (rc = ttb_end_time(in->model, in->p, o->t_end, o->t_end_hint, &t_end, err)))
    return rc;
  in->t_end = t_end;
  if (!o->inputs_checked && (rc = ttb_instance_check_inputs(in, 0.0, t_end, err))) return rc;
  schedule(o, t_end, &io);
  if ((o->initial || o->times) && !(x = calloc(2 * (size_t)sys->nx + 1, sizeof *x)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for model %s", in->model->name);
  if (o->from_rest)
    memset(in->x0, 0, sizeof(double) * (size_t)in->model->nx);
  else if ((rc = ttb_instance_equilibrium(in, 0.0, err)))
    goto done;
  if (x && !o->initial) memcpy(x, in->x0, sizeof(double) * (size_t)sys->nx);
  if ((o->initial && (rc = o->initial(ctx, in, 0.0, o->from_rest, x, err))) ||
      (rc = ttb_instance_check_modes(in, 0.0, &io, &st.unstable, &st.omega2_min, err)))
    goto done;
  st.t_end = t_end;
  st.integ = &io;
  if (o->ready && (rc = o->ready(ctx, in, &st, err))) goto done;
  if (o->quasi_static)
    rc = quasi_static(in, o, &io, sink, ctx, stats, err);
  else if (o->times)
    rc = integrate_times(sys, x, t_end, o, &io, sink, ctx, stats, err);
  else
    rc = ttb_integrate(sys, 0.0, x ? x : in->x0, t_end, &io, sink, ctx, stats, err);
done:
  free(x);
  return rc;
}
