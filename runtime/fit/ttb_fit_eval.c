/* ttb_fit_eval.c: integrating a fit problem's runs and measuring its
   observations on them. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_fit_eval.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_parallel.h"
#include "ttb_sens.h"
#include "ttb_simulate.h"

/* One run's outputs at its times: y[i ny + j], dy[(i ny + j) + k ny ... ] as
   dy[i ny nf + j + k ny]. */
typedef struct run_out {
  double *y, *dy;
} run_out;

typedef struct recorder {
  const ttb_fit_run *run;
  ttb_sens *s;
  run_out *o;
  int ny, nf;
  long next;
  double tol;
} recorder;

static int record(void *ctx, double t, const double *X, const double *Xd, ttb_error *err) {
  recorder *c = ctx;
  const ttb_fit_run *run = c->run;
  int rc;
  if (c->next >= run->nt || run->t[c->next] > t + c->tol) return 0;
  if (run->t[c->next] < t - c->tol)
    return ttb_fail(err, TTB_EINVAL, "output time %.10g s was skipped (at t = %.10g s)",
                    run->t[c->next], t);
  rc = ttb_sens_outputs(c->s, t, X, Xd, c->o->y + c->next * c->ny,
                        c->o->dy ? c->o->dy + c->next * c->ny * c->nf : NULL, err);
  c->next++;
  return rc;
}

/* The sensitivity system's initial state (a ttb_simulate_opts.initial hook). */
static int initial(void *ctx, ttb_instance *in, double t0, int from_rest, double *X0,
                   ttb_error *err) {
  (void)in;
  return ttb_sens_initial_state(((recorder *)ctx)->s, t0, from_rest, X0, err);
}

/* Integrates run r at theta into o (y, dy allocated by the caller). */
static int eval_run(const ttb_fit_problem *pb, int r, const double *theta, run_out *o,
                    ttb_error *err) {
  const ttb_model *m = pb->m;
  const ttb_fit_run *run = &pb->runs[r];
  int *cols = malloc(sizeof(int) * (size_t)(pb->nf + 1)), k, j, rc;
  double *p = malloc(sizeof(double) * (size_t)(m->np + 1));
  ttb_sens *s = NULL;
  ttb_simulate_opts so;
  recorder c;
  long i;
  memset(&c, 0, sizeof c);
  if (!cols || !p) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
    goto done;
  }
  memcpy(p, run->p, sizeof(double) * (size_t)m->np);
  for (k = 0; k < pb->nf; k++) {
    cols[k] = pb->par[k].col;
    p[pb->par[k].index] = ttb_fit_param_value(pb, k, theta[k]);
  }
  if ((rc = ttb_sens_alloc(&s, m, pb->nf, cols, err)) ||
      (rc = ttb_fit_problem_attach(pb, r, ttb_sens_instance(s), err)) ||
      (rc = ttb_sens_set_params(s, p, o->dy != NULL, err)))
    goto done;
  c.run = run, c.s = s, c.o = o, c.ny = m->ny, c.nf = pb->nf;
  c.tol = 1e-9 * run->t_end;
  /* the end time and the inputs' coverage are the problem's, of its start
     values; the sensitivities' system has the model's modes: rk4's limit holds */
  ttb_simulate_defaults(&so);
  so.integ = pb->integ;
  so.integ.out_dt = run->out_dt;
  so.t_end = run->t_end;
  so.from_rest = pb->from_rest;
  so.system = ttb_sens_system(s);
  so.initial = initial;
  so.inputs_checked = 1;
  so.times = run->t, so.ntimes = run->nt;
  rc = ttb_simulate(ttb_sens_instance(s), &so, record, &c, NULL, err);
  if (!rc && c.next != run->nt)
    rc = ttb_fail(err, TTB_EINVAL, "%ld of %ld output times reached", c.next, run->nt);
  if (rc) goto done;
  for (j = 0; j < m->ny; j++) /* relative outputs: change from t = 0 */
    if (m->output_relative[j])
      for (i = run->nt - 1; i >= 0; i--) {
        o->y[i * m->ny + j] -= o->y[j];
        for (k = 0; o->dy && k < pb->nf; k++)
          o->dy[i * m->ny * pb->nf + j + k * m->ny] -= o->dy[j + k * m->ny];
      }
done:
  if (rc && err) {
    char msg[TTB_ERROR_MAX];
    int n = snprintf(msg, sizeof msg, "run (%s) at", run->label);
    for (k = 0; k < pb->nf && n < (int)sizeof msg; k++)
      n += snprintf(msg + n, sizeof msg - (size_t)n, "%s %s = %.6g", k ? "," : "",
                    pb->par[k].name, ttb_fit_param_value(pb, k, theta[k]));
    if (n < (int)sizeof msg) snprintf(msg + n, sizeof msg - (size_t)n, ": %s", err->msg);
    snprintf(err->msg, sizeof err->msg, "%s", msg);
  }
  ttb_sens_free(s);
  free(cols);
  free(p);
  return rc;
}

typedef struct runs {
  const ttb_fit_problem *pb;
  const double *theta;
  run_out *out;
} runs;

/* Run r into its run_out (a ttb_job). */
static int run_job(void *ctx, int r, ttb_error *err) {
  runs *rs = ctx;
  return eval_run(rs->pb, r, rs->theta, &rs->out[r], err);
}

/* All runs of pb into out[], on up to pb->threads threads; the failure of the
   first failing run. */
static int eval_runs(const ttb_fit_problem *pb, const double *theta, run_out *out,
                     ttb_error *err) {
  runs rs;
  rs.pb = pb, rs.theta = theta, rs.out = out;
  return ttb_parallel(run_job, &rs, pb->nruns, pb->threads, err);
}

/* Observation o's model quantity and its derivative in p_k (grad, nf). */
static double observe(const ttb_fit_problem *pb, const ttb_fit_obs *o, const run_out *ro,
                      double *grad) {
  const ttb_fit_run *run = &pb->runs[o->run];
  const int ny = pb->m->ny, nf = pb->nf;
  const double *y = ro->y + o->output, *dy = ro->dy ? ro->dy + o->output : NULL;
  long i, best = -1, prev = -1;
  double v = 0.0, sign = 1.0;
  int k;
  for (k = 0; k < nf; k++) grad[k] = 0.0;
  if (o->stat == TTB_STAT_SAMPLE || o->stat == TTB_STAT_AT) {
    for (k = 0; dy && k < nf; k++) grad[k] = dy[o->it * ny * nf + k * ny];
    return y[o->it * ny];
  }
  for (i = 0; i < run->nt; i++) {
    double yi = y[i * ny];
    if (!run->grid[i]) continue;
    if (o->stat == TTB_STAT_RMS) {
      if (prev >= 0) {
        double h = 0.5 * (run->t[i] - run->t[prev]), yp = y[prev * ny];
        v += h * (yi * yi + yp * yp);
        for (k = 0; dy && k < nf; k++)
          grad[k] += h * 2.0 * (yi * dy[i * ny * nf + k * ny] + yp * dy[prev * ny * nf + k * ny]);
      }
      prev = i;
      continue;
    }
    if (best < 0 || (o->stat == TTB_STAT_MAX_ABS && fabs(yi) > v) ||
        (o->stat == TTB_STAT_MAX && yi > v) || (o->stat == TTB_STAT_MIN && yi < v)) {
      best = i;
      v = o->stat == TTB_STAT_MAX_ABS ? fabs(yi) : yi;
      sign = o->stat == TTB_STAT_MAX_ABS && yi < 0.0 ? -1.0 : 1.0;
    }
  }
  if (o->stat == TTB_STAT_RMS) {
    double rms = sqrt(v / run->t_end);
    for (k = 0; k < nf; k++) grad[k] = rms > 0.0 ? grad[k] / (2.0 * run->t_end * rms) : 0.0;
    return rms;
  }
  for (k = 0; dy && k < nf; k++) grad[k] = sign * dy[best * ny * nf + k * ny];
  return v;
}

int ttb_fit_eval(const ttb_fit_problem *pb, const double *theta, double *model, double *dmodel,
                 ttb_error *err) {
  const int ny = pb->m->ny, nf = pb->nf;
  run_out *out = calloc((size_t)pb->nruns, sizeof *out);
  double *grad = malloc(sizeof(double) * (size_t)(nf + 1));
  int r, k, rc = 0;
  long i;
  if (!out || !grad) rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
  for (r = 0; !rc && r < pb->nruns; r++) {
    size_t n = (size_t)pb->runs[r].nt * (size_t)ny;
    out[r].y = malloc(sizeof(double) * n);
    if (dmodel) out[r].dy = malloc(sizeof(double) * n * (size_t)nf);
    if (!out[r].y || (dmodel && !out[r].dy)) rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
  }
  if (!rc) rc = eval_runs(pb, theta, out, err);
  for (i = 0; !rc && i < pb->nobs; i++) {
    const ttb_fit_obs *o = &pb->obs[i];
    model[i] = observe(pb, o, &out[o->run], grad);
    for (k = 0; dmodel && k < nf; k++)
      dmodel[i * nf + k] =
          grad[k] * (pb->par[k].log ? ttb_fit_param_value(pb, k, theta[k]) : 1.0);
  }
  for (r = 0; out && r < pb->nruns; r++) free(out[r].y), free(out[r].dy);
  free(out);
  free(grad);
  return rc;
}

int ttb_fit_residuals(const ttb_fit_problem *pb, const double *theta, double *r, double *J,
                      ttb_error *err) {
  long i;
  int k, rc = ttb_fit_eval(pb, theta, r, J, err);
  for (i = 0; !rc && i < pb->nobs; i++) {
    const ttb_fit_obs *o = &pb->obs[i];
    r[i] = o->weight * (r[i] - o->value);
    for (k = 0; J && k < pb->nf; k++) J[i * pb->nf + k] *= o->weight;
  }
  return rc;
}

int ttb_fit_check_gradient(const ttb_fit_problem *pb, const double *theta, double rel_step,
                           double *maxrel, FILE *log, ttb_error *err) {
  const int nf = pb->nf;
  const long n = pb->nobs;
  double *J = malloc(sizeof(double) * (size_t)n * (size_t)(nf + 2));
  double *rp = J ? J + n * nf : NULL, *rm = rp ? rp + n : NULL;
  double *th = malloc(sizeof(double) * (size_t)(nf + 1));
  int k, rc;
  long i;
  if (!J || !th) {
    free(J), free(th);
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  }
  rc = ttb_fit_residuals(pb, theta, rp, J, err);
  if (log && !rc)
    fprintf(log, "gradient check: sensitivities against central differences of whole runs\n"
                 "  %-16s %14s %14s %14s\n", "parameter", "max |J|", "max |FD|", "max rel err");
  for (k = 0; k < nf && !rc; k++) {
    double h = rel_step * (theta[k] != 0.0 ? fabs(theta[k]) : 1.0), big = 0.0, bigj = 0.0,
           diff = 0.0;
    memcpy(th, theta, sizeof(double) * (size_t)nf);
    th[k] = theta[k] + h;
    if ((rc = ttb_fit_residuals(pb, th, rp, NULL, err))) break;
    th[k] = theta[k] - h;
    if ((rc = ttb_fit_residuals(pb, th, rm, NULL, err))) break;
    for (i = 0; i < n; i++) {
      double fd = (rp[i] - rm[i]) / (2.0 * h);
      big = fmax(big, fabs(fd));
      bigj = fmax(bigj, fabs(J[i * nf + k]));
      diff = fmax(diff, fabs(fd - J[i * nf + k]));
    }
    maxrel[k] = big > 0.0 ? diff / big : diff;
    if (log)
      fprintf(log, "  %-16s %14.6g %14.6g %14.3g\n", pb->par[k].name, bigj, big, maxrel[k]);
  }
  free(J);
  free(th);
  return rc;
}
