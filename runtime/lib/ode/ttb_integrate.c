/*
 * ttb_integrate.c: the integration driver: step-size control, output times,
 * blow-up detection and its messages. The steppers live in ttb_rk4.c,
 * ttb_dopri5.c and ttb_newmark.c; ttb_bdf.c brings its own driver.
 */
#include "ttb_integrate.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_stepper.h"

#define TTB_HUGE 1e100 /* larger state components count as a blow-up */
#define TTB_SPAN_MAX 1e9 /* s: the longest run */
#define TTB_OUTPUTS_MAX 1e9 /* output times of one run */

/* Step-size control constants of Hairer's DOPRI5. */
#define SAFE 0.9
#define FAC_MIN 0.2  /* largest decrease per step */
#define FAC_MAX 10.0 /* largest increase per step */
#define PI_BETA 0.04 /* Lund stabilisation exponent of the PI controller */

const char *ttb_system_label(const ttb_system *s) { return s->name ? s->name : "system"; }

const char *ttb_system_state_name(const ttb_system *s, int i, char *buf, size_t size) {
  if (s->state_name) return s->state_name(s->params, i, buf, size);
  snprintf(buf, size, "x[%d]", i);
  return buf;
}

int ttb_system_explain(const ttb_system *s, int rc, const char *context, ttb_error *err) {
  if (s->explain) return s->explain(s->params, rc, context, err);
  return ttb_fail(err, TTB_EMODEL, "%s: rhs %s: failed with code %d", ttb_system_label(s),
                  context, rc);
}

/* 1 when every |x_i| <= TTB_HUGE (no NaN, no Inf). On the bit patterns, as
   integers with the sign bit cleared, |x| is monotone in |x|, and Inf and NaN
   lie above any finite bound: integer steps without branches, which the
   compiler vectorises (a comparison per component costs a fifth of an rhs). */
TTB_STATE_LOOPS
static int all_finite(const double *x, int n) {
  const int64_t huge = 0x54b249ad2594c37dLL; /* the bits of TTB_HUGE = 1e100 */
  int64_t over = 0;
  int i;
  for (i = 0; i < n; i++) {
    int64_t b;
    memcpy(&b, &x[i], sizeof b);
    over |= huge - (b & INT64_MAX); /* negative once |x_i| > 1e100 */
  }
  return over >= 0;
}

int ttb_eval_check(ttb_eval *e, double t, const double *x) {
  int i;
  if (all_finite(x, e->nx)) return 0;
  for (i = 0; i < e->nx; i++)
    if (!(fabs(x[i]) <= TTB_HUGE)) { /* also catches NaN */
      e->bad = i;
      e->bad_value = x[i];
      e->t = t;
      return TTB_EBLOWUP;
    }
  return 0;
}

int ttb_eval_rhs(ttb_eval *e, double t, const double *x, double *xdot) {
  int rc;
  if ((rc = ttb_eval_check(e, t, x))) return rc;
  e->nrhs++;
  rc = e->sys->rhs(t, x, xdot, e->sys->params);
  if (rc) {
    e->rc = rc;
    e->t = t;
    return TTB_EMODEL;
  }
  return 0;
}

int ttb_eval_fail(const ttb_eval *e, int rc, long step, double t, const char *advice,
                  ttb_error *err) {
  char ctx[128], name[160];
  if (rc == TTB_EMODEL) {
    snprintf(ctx, sizeof ctx, "at step %ld, t = %.10g s", step, e->t);
    return ttb_system_explain(e->sys, e->rc, ctx, err);
  }
  return ttb_fail(err, TTB_EBLOWUP,
                  "%s: solution diverged at step %ld, t = %.10g s: state component %s = "
                  "%g (NaN, Inf or beyond 1e100) at stage time %.10g s; %s",
                  ttb_system_label(e->sys), step, t,
                  ttb_system_state_name(e->sys, e->bad, name, sizeof name), e->bad_value, e->t,
                  advice);
}

const ttb_stepper_type *ttb_stepper_find(const char *name) {
  if (strcmp(name, ttb_rk4->name) == 0) return ttb_rk4;
  if (strcmp(name, ttb_dopri5->name) == 0) return ttb_dopri5;
  if (strcmp(name, ttb_bdf->name) == 0) return ttb_bdf;
  if (strcmp(name, ttb_newmark->name) == 0) return ttb_newmark;
  if (strcmp(name, ttb_hht->name) == 0) return ttb_hht;
  return NULL;
}

const char *ttb_stepper_names(void) { return "rk4, dopri5, bdf, newmark or hht"; }

static const char *const linear_solver_names[] = {"auto", "dense", "sparse"};

int ttb_linear_solver_find(const char *name) {
  int k;
  for (k = 0; k < 3; k++)
    if (strcmp(name, linear_solver_names[k]) == 0) return k;
  return -1;
}

const char *ttb_linear_solver_name(ttb_linear_solver ls) {
  return (unsigned)ls < 3 ? linear_solver_names[ls] : "?";
}

const char *ttb_stepper_name(const ttb_stepper_type *s) { return s->name; }
int ttb_stepper_adaptive(const ttb_stepper_type *s) { return s->adaptive; }

void ttb_integrate_defaults(ttb_integrate_opts *o) {
  memset(o, 0, sizeof *o);
  o->method = ttb_dopri5;
  o->rtol = 1e-6;
  o->atol = 1e-9;
  o->max_steps = 0;
  o->pi_control = 1;
  o->hht_alpha = TTB_HHT_ALPHA;
}

long ttb_integrate_max_steps(const ttb_integrate_opts *o) {
  if (o->max_steps > 0) return o->max_steps;
  return o->method && o->method->adaptive ? TTB_MAX_STEPS_ADAPTIVE : TTB_MAX_STEPS_FIXED;
}

/* Number of intervals of length d in span, a last shorter one included;
   a remainder below 1e-9 d is rounding, not an interval. */
static long count_intervals(double span, double d) {
  double r = span / d;
  return (long)ceil(r * (1.0 - 1e-9));
}

long ttb_output_count(double t0, double t_end, double out_dt) {
  return count_intervals(t_end - t0, out_dt);
}

double ttb_output_time(double t0, double t_end, double out_dt, long j, long n) {
  return j == n ? t_end : t0 + (double)j * out_dt;
}

double ttb_default_h_min(double t0, double t_end) {
  return fmax(1e-12 * (t_end - t0), 16.0 * DBL_EPSILON * fmax(fabs(t0), fabs(t_end)));
}

/* RMS of v_i / (atol + rtol max(|x_i|, |y_i|)); y may equal x. */
TTB_STATE_LOOPS
static double scaled_norm(int n, const double *v, const double *x, const double *y,
                          double rtol, double atol) {
  double s = 0.0;
  int i;
  for (i = 0; i < n; i++) {
    double ax = fabs(x[i]), ay = fabs(y[i]);
    double r = v[i] / (atol + rtol * (ax > ay ? ax : ay)); /* no libm call: vectorised */
    s += r * r;
  }
  return sqrt(s / n);
}

/* Index of the component with the largest scaled local error. */
static int worst_component(int n, const double *xerr, const double *x, const double *xnew,
                           double rtol, double atol) {
  int i, worst = 0;
  double big = -1.0;
  for (i = 0; i < n; i++) {
    double r = fabs(xerr[i]) / (atol + rtol * fmax(fabs(x[i]), fabs(xnew[i])));
    if (!(r <= big)) {
      big = r;
      worst = i;
      if (isnan(r)) break;
    }
  }
  return worst;
}

/* Hairer's starting step: h with h^5 max(|F'|, |F|) ~ 0.01 in the scaled norm,
   F' estimated by one explicit Euler step (x1, k2 are scratch). */
static double initial_step(ttb_eval *e, double t0, const double *x, const double *k1,
                           const ttb_integrate_opts *o, double h_max, double *x1, double *k2) {
  const int n = e->nx;
  double d0 = scaled_norm(n, x, x, x, o->rtol, o->atol);
  double d1 = scaled_norm(n, k1, x, x, o->rtol, o->atol);
  double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  double d2, der, h1;
  int i;
  h = fmin(h, h_max);
  for (i = 0; i < n; i++) x1[i] = x[i] + h * k1[i];
  if (ttb_eval_rhs(e, t0 + h, x1, k2)) return h; /* the first step meets it again */
  for (i = 0; i < n; i++) k2[i] -= k1[i];
  d2 = scaled_norm(n, k2, x, x, o->rtol, o->atol) / h;
  der = fmax(d1, d2);
  h1 = der <= 1e-15 ? fmax(1e-6, 1e-3 * h) : pow(0.01 / der, 0.2);
  return fmin(fmin(100.0 * h, h1), h_max);
}

/* Step-size control of Hairer's DOPRI5: standard (beta = 0) or PI. */
typedef struct control {
  double expo, beta, errold;
  int last_rejected;
} control;

static void control_init(control *c, int pi) {
  c->beta = pi ? PI_BETA : 0.0;
  c->expo = 0.2 - 0.75 * c->beta;
  c->errold = 1e-4;
  c->last_rejected = 0;
}

/* For a step of size *h with scaled error en (NaN or Inf for a failed one):
   accepted (en <= 1): returns 1 with the next step in *h_next; rejected:
   returns 0 with *h reduced. */
static int control_step(control *c, double en, double *h, double *h_next) {
  double fac;
  if (!(en <= 1.0)) {
    *h *= fmax(FAC_MIN, SAFE * pow(en, -c->expo));
    c->last_rejected = 1;
    return 0;
  }
  fac = pow(en, c->expo) / pow(c->errold, c->beta) / SAFE;
  *h_next = *h / fmax(1.0 / FAC_MAX, fmin(1.0 / FAC_MIN, fac));
  if (c->last_rejected) *h_next = fmin(*h_next, *h);
  c->errold = fmax(en, 1e-4);
  c->last_rejected = 0;
  return 1;
}

typedef struct driver {
  const ttb_system *sys;
  const ttb_stepper_type *s;
  const ttb_integrate_opts *o;
  ttb_eval e;
  ttb_output_fn out;
  void *ctx;
  ttb_error *err;
  double t0, t_end;
  long out_every; /* fixed step: output every n-th step */
  long nout, jout; /* dense output: number of output intervals, next output */
  double *xout, *kout;
} driver;

/* Reports a failed evaluation (ttb_eval_rhs status rc) during step `step`;
   another status is an implicit stepper's own, its message written. */
static int fail_eval(driver *d, int rc, long step, double t, double h) {
  char advice[64];
  if (rc != TTB_EMODEL && rc != TTB_EBLOWUP) return rc;
  snprintf(advice, sizeof advice, "try a smaller step, e.g. --dt %g", h / 4.0);
  return ttb_eval_fail(&d->e, rc, step, t, advice, d->err);
}

static int fail_hmin(driver *d, long step, double t, double h, double h_min, int comp,
                     double value) {
  char name[160];
  return ttb_fail(d->err, TTB_ESTEP,
                  "%s: step size %g fell below h_min = %g at step %ld, t = %.10g s; "
                  "state component %s = %g fails the error test; the solution may be "
                  "singular here, or the problem stiff: try tighter --rtol/--atol, or "
                  "--method rk4 with a smaller step --dt",
                  ttb_system_label(d->sys), h, h_min, step, t,
                  ttb_system_state_name(d->sys, comp, name, sizeof name), value);
}

/* The step limit reached at t with step h: an adaptive method's steps are
   held small by a fast mode (stiffness), for which bdf is made. */
static int fail_max_steps(driver *d, long max_steps, double t, double h) {
  if (!d->s->adaptive)
    return ttb_fail(d->err, TTB_EMAXSTEP,
                    "%s: %s: the step limit of %ld steps (--max-steps) reached at t = %.10g s "
                    "before t_end = %g s", ttb_system_label(d->sys), d->s->name, max_steps, t,
                    d->t_end);
  return ttb_fail(d->err, TTB_EMAXSTEP,
                  "%s: %s: the step limit of %ld steps (--max-steps) reached at t = %.10g s "
                  "before t_end = %g s, its steps held down to %.3g s: the model is probably "
                  "stiff (a fast mode that the motion does not need); try --method bdf, or a "
                  "larger --max-steps",
                  ttb_system_label(d->sys), d->s->name, max_steps, t, d->t_end, h);
}

/* The output at tout, t < tout < t + h, from the dense output of the step just taken. */
static int emit_dense(driver *d, long step, double t, double h, double tout, const double *x,
                      const double *xnew, const double *k1, const double *knew,
                      const double *work) {
  int rc;
  d->s->dense(d->e.nx, (tout - t) / h, h, x, xnew, k1, knew, work, d->xout);
  if ((rc = ttb_eval_rhs(&d->e, tout, d->xout, d->kout))) return fail_eval(d, rc, step, t, h);
  return d->out(d->ctx, tout, d->xout, d->kout, d->err);
}

/* Hands the outputs due in (t, tnew] of the step just taken to the callback. */
static int emit(driver *d, long step, double t, double h, double tnew, const double *x,
                const double *xnew, const double *k1, const double *knew,
                const double *work) {
  int rc;
  if (d->out_every > 0)
    return (step % d->out_every == 0 || tnew == d->t_end)
               ? d->out(d->ctx, tnew, xnew, knew, d->err)
               : 0;
  if (d->nout == 0) {
    long j, m = d->o->out_gap > 0.0 ? count_intervals(h, d->o->out_gap) : 1;
    for (j = 1; j < m; j++)
      if ((rc = emit_dense(d, step, t, h, t + h * (double)j / (double)m, x, xnew, k1, knew,
                           work)))
        return rc;
    return d->out(d->ctx, tnew, xnew, knew, d->err);
  }
  for (; d->jout <= d->nout; d->jout++) {
    double tout = ttb_output_time(d->t0, d->t_end, d->o->out_dt, d->jout, d->nout);
    if (tout > tnew) break;
    rc = tout == tnew ? d->out(d->ctx, tnew, xnew, knew, d->err)
                      : emit_dense(d, step, t, h, tout, x, xnew, k1, knew, work);
    if (rc) return rc;
  }
  return 0;
}

/* The step just taken, for locating crossings on its dense output. */
typedef struct step_view {
  driver *d;
  double t, h;
  const double *x, *xnew, *k1, *knew, *work;
} step_view;

static int events_at(void *ctx, double tau, double *g, ttb_error *err) {
  step_view *v = ctx;
  driver *d = v->d;
  int rc;
  d->s->dense(d->e.nx, (tau - v->t) / v->h, v->h, v->x, v->xnew, v->k1, v->knew, v->work, d->xout);
  if ((rc = ttb_eval_rhs(&d->e, tau, d->xout, d->kout))) return fail_eval(d, rc, 0, v->t, v->h);
  return d->o->events->eval(d->o->events->ctx, tau, d->xout, d->kout, g, err);
}

/* Crossings in the step t -> *tnew just accepted. An adaptive method ends
   the step just past the first one instead (the step redone, shorter), so
   that no step straddles a switch. */
static int step_events(driver *d, ttb_crossings *c, long step, double t, double *h,
                       double *tnew, const double *x, double *xnew, const double *k1,
                       double *knew, double *xerr, double *work) {
  step_view v = {d, t, *h, x, xnew, k1, knew, work};
  int changed, rc;
  double t_past;
  if ((rc = ttb_crossings_step(c, t, *tnew, xnew, knew, events_at, &v, &changed, &t_past,
                               d->err)))
    return rc;
  if (changed && d->s->adaptive && t_past < *tnew) {
    *h = v.h = t_past - t;
    *tnew = t_past;
    if ((rc = d->s->step(&d->e, t, *h, x, k1, xnew, knew, xerr, work)))
      return fail_eval(d, rc, step, t, *h);
    if ((rc = ttb_crossings_step(c, t, *tnew, xnew, knew, events_at, &v, &changed, &t_past,
                                 d->err)))
      return rc;
  }
  return ttb_crossings_report(c, d->err);
}

int ttb_integrate_check(const ttb_integrate_opts *o, ttb_error *err) {
  if (!o->method) return ttb_fail(err, TTB_EINVAL, "no integration method given");
  if (!(o->out_dt >= 0.0) || !isfinite(o->out_dt))
    return ttb_fail(err, TTB_EINVAL, "output interval --out-dt %g s must be a finite number >= 0",
                    o->out_dt);
  if (!(o->out_gap >= 0.0) || !isfinite(o->out_gap))
    return ttb_fail(err, TTB_EINVAL, "output gap %g s must be a finite number >= 0", o->out_gap);
  if (!(o->dt >= 0.0) || !isfinite(o->dt))
    return ttb_fail(err, TTB_EINVAL, "step --dt %g s must be a finite positive number", o->dt);
  if (!o->method->adaptive && !(o->dt > 0.0))
    return ttb_fail(err, TTB_EINVAL, "method %s needs a step size dt > 0 (--dt)",
                    o->method->name);
  if (o->linear_solver < TTB_LINEAR_AUTO || o->linear_solver > TTB_LINEAR_SPARSE)
    return ttb_fail(err, TTB_EINVAL, "unknown linear solver %d", (int)o->linear_solver);
  if (o->max_order < 0 || o->max_order > 5)
    return ttb_fail(err, TTB_EINVAL, "method bdf: order %d is not 1 to 5 (--max-order)",
                    o->max_order);
  if ((o->method == ttb_newmark || o->method == ttb_hht) && o->linear_solver == TTB_LINEAR_DENSE)
    return ttb_fail(err, TTB_EINVAL,
                    "method %s solves by KLU: --linear-solver auto (a kept factorisation and "
                    "low-rank changes from 200 coordinates) or sparse (refactorised), not dense",
                    o->method->name);
  if (o->method == ttb_hht && !(o->hht_alpha >= TTB_HHT_ALPHA_MIN && o->hht_alpha <= 0.0))
    return ttb_fail(err, TTB_EINVAL,
                    "method hht: alpha %g is not in [-1/3, 0] (--hht-alpha; -1/3 damps most, 0 "
                    "is newmark)", o->hht_alpha);
  if ((o->method->adaptive || o->method->begin) &&
      !((o->rtol == 0.0 || (o->rtol >= TTB_TOL_MIN && o->rtol < 1.0)) && o->atol > 0.0 &&
        isfinite(o->atol)))
    return ttb_fail(err, TTB_EINVAL,
                    "method %s needs --rtol 0 or in [%g, 1) and a finite --atol > 0 (got rtol %g, "
                    "atol %g)",
                    o->method->name, TTB_TOL_MIN, o->rtol, o->atol);
  if (o->max_steps < 0)
    return ttb_fail(err, TTB_EINVAL, "the step limit --max-steps %ld must be at least 1",
                    o->max_steps);
  return 0;
}

double ttb_stepper_stable_dt(const ttb_stepper_type *s, double omega_max) {
  return s->imag_stability > 0.0 && omega_max > 0.0 ? s->imag_stability / omega_max : 0.0;
}

/* A round step just within limit: its leading digit, rounded down. */
static double round_down(double limit) {
  double decade = pow(10.0, floor(log10(limit)));
  return floor(limit / decade) * decade;
}

int ttb_integrate_check_omega(const ttb_integrate_opts *o, double omega_max, const char *label,
                              ttb_error *err) {
  double limit = ttb_stepper_stable_dt(o->method, omega_max);
  if (!(limit > 0.0) || o->dt <= limit) return 0;
  return ttb_fail(err, TTB_EINVAL,
                  "%s: --method %s --dt %g s is beyond the method's stability limit %.4g s "
                  "(dt omega <= %.4g) for the fastest mode at the initial state, omega_max = "
                  "%.6g rad/s (%.6g Hz): the run would blow up; use --dt %g or less, or "
                  "--method dopri5, bdf, newmark or hht",
                  label, o->method->name, o->dt, limit, o->method->imag_stability, omega_max,
                  omega_max / (2.0 * 3.14159265358979323846), round_down(limit));
}

/* The span must be finite, and the steps and outputs it asks for countable. */
static int check_span(const ttb_system *sys, double t0, double t_end, const ttb_integrate_opts *o,
                      ttb_error *err) {
  double span = t_end - t0;
  if (!(t_end > t0) || !isfinite(t0))
    return ttb_fail(err, TTB_EINVAL, "%s: end time %g s is not after the start time %g s",
                    ttb_system_label(sys), t_end, t0);
  if (!(span <= TTB_SPAN_MAX))
    return ttb_fail(err, TTB_EINVAL, "%s: end time %g s: a run longer than %g s is not possible "
                    "(is a speed or a length zero?)", ttb_system_label(sys), t_end, TTB_SPAN_MAX);
  if (!o->method->adaptive && !(span / o->dt <= (double)ttb_integrate_max_steps(o)))
    return ttb_fail(err, TTB_EINVAL,
                    "%s: step --dt %g s over %g s is %.3g steps, more than the limit of %ld "
                    "(--max-steps)",
                    ttb_system_label(sys), o->dt, span, span / o->dt, ttb_integrate_max_steps(o));
  if (o->method->adaptive && o->dt > 0.0 && !(o->dt >= 1e-12 * span))
    return ttb_fail(err, TTB_EINVAL, "%s: first step --dt %g s is below 1e-12 of the run (%g s)",
                    ttb_system_label(sys), o->dt, span);
  if (o->out_dt > 0.0 && !(span / o->out_dt <= TTB_OUTPUTS_MAX))
    return ttb_fail(err, TTB_EINVAL,
                    "%s: output interval --out-dt %g s over %g s is %.3g outputs, more than %g",
                    ttb_system_label(sys), o->out_dt, span, span / o->out_dt, TTB_OUTPUTS_MAX);
  return 0;
}

/* Output schedule: every n-th fixed step, or n output intervals of out_dt. */
static int schedule_outputs(driver *d, ttb_error *err) {
  const ttb_integrate_opts *o = d->o;
  d->out_every = d->s->adaptive ? 0 : o->out_every > 0 ? o->out_every : 1;
  d->nout = 0;
  d->jout = 1;
  if (o->out_dt == 0.0) return 0;
  if (d->s->adaptive) {
    d->nout = ttb_output_count(d->t0, d->t_end, o->out_dt);
    return 0;
  }
  /* steps per output: at most the steps of the run, which the checks bound */
  d->out_every =
      (long)fmin(floor(o->out_dt / o->dt + 0.5), (double)ttb_integrate_max_steps(o) + 1);
  if (d->out_every < 1 || fabs(d->out_every * o->dt - o->out_dt) > 1e-9 * o->out_dt) {
    d->out_every = 0; /* not on the step grid: interpolated (the stepper's dense output) */
    d->nout = count_intervals(d->t_end - d->t0, o->out_dt);
  }
  (void)err;
  return 0;
}

int ttb_integrate(const ttb_system *sys, double t0, const double *x0, double t_end,
                  const ttb_integrate_opts *o, ttb_output_fn out, void *ctx,
                  ttb_integrate_stats *stats, ttb_error *err) {
  const ttb_stepper_type *s = o->method;
  const int n = sys->nx;
  const double span = t_end - t0;
  driver d;
  double *buf = NULL, *x, *xnew, *k1, *knew, *xerr, *work, *tmp;
  double t = t0, h, tnew, h_min, h_max;
  long steps = 0, attempts = 0, rejected = 0, nsteps = 0, max_steps = ttb_integrate_max_steps(o);
  control ctl;
  ttb_crossings cross;
  int rc;

  memset(&cross, 0, sizeof cross);
  if ((rc = ttb_integrate_check(o, err)) || (rc = check_span(sys, t0, t_end, o, err))) return rc;
  if (s->integrate) return s->integrate(sys, t0, x0, t_end, o, out, ctx, stats, err);
  memset(&d, 0, sizeof d);
  d.sys = sys;
  d.s = s;
  d.o = o;
  d.e.sys = sys;
  d.e.nx = n;
  if (s->begin && (rc = s->begin(&d.e, o, err))) return rc;
  d.out = out;
  d.ctx = ctx;
  d.err = err;
  d.t0 = t0;
  d.t_end = t_end;
  if ((rc = schedule_outputs(&d, err))) goto done;
  control_init(&ctl, o->pi_control);

  buf = malloc(sizeof(double) * (size_t)n * (size_t)(7 + s->nwork));
  if (!buf) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory for %d state components", n);
    goto done;
  }
  x = buf;
  xnew = x + n;
  k1 = xnew + n;
  knew = k1 + n;
  xerr = knew + n;
  d.xout = xerr + n;
  d.kout = d.xout + n;
  work = d.kout + n;
  memcpy(x, x0, sizeof(double) * (size_t)n);

  h_max = o->h_max > 0.0 ? o->h_max : span;
  h_min = o->h_min > 0.0 ? o->h_min : ttb_default_h_min(t0, t_end);
  if ((rc = ttb_eval_rhs(&d.e, t0, x, k1))) {
    rc = fail_eval(&d, rc, 0, t0, o->dt > 0.0 ? o->dt : span);
    goto done;
  }
  if ((rc = out(ctx, t0, x, k1, err))) goto done;
  if ((rc = ttb_crossings_init(&cross, o->events, t0, t_end, x, k1, err))) goto done;
  if (s->adaptive)
    h = o->dt > 0.0 ? fmin(o->dt, h_max) : initial_step(&d.e, t0, x, k1, o, h_max, d.xout, d.kout);
  else
    h = o->dt, nsteps = count_intervals(span, o->dt);

  while (t < t_end) {
    double h_next = h;
    if (attempts++ >= max_steps) {
      rc = fail_max_steps(&d, max_steps, t, h);
      goto done;
    }
    if (!s->adaptive) {
      tnew = steps + 1 == nsteps ? t_end : t0 + (double)(steps + 1) * o->dt;
      h = tnew - t;
    } else {
      int last = t + 1.01 * fmin(h, h_max) >= t_end; /* no sliver of a step left over */
      h = last ? t_end - t : fmin(h, h_max);
      tnew = last ? t_end : t + h;
    }
    rc = s->step(&d.e, t, h, x, k1, xnew, knew, xerr, work);
    if (rc && (!s->adaptive || (rc == TTB_EMODEL && d.e.rc < 0))) {
      rc = fail_eval(&d, rc, steps + 1, t, h);
      goto done;
    }
    if (s->adaptive) {
      /* a blow-up or a recoverable model failure in a stage rejects the step */
      double en = rc ? HUGE_VAL : scaled_norm(n, xerr, x, xnew, o->rtol, o->atol);
      if (!control_step(&ctl, en, &h, &h_next)) {
        rejected++;
        if (h < h_min) {
          if (rc == TTB_EMODEL) {
            rc = fail_eval(&d, rc, steps + 1, t, h);
          } else {
            int comp = rc ? d.e.bad : worst_component(n, xerr, x, xnew, o->rtol, o->atol);
            rc = fail_hmin(&d, steps + 1, t, h, h_min, comp, rc ? d.e.bad_value : xnew[comp]);
          }
          goto done;
        }
        continue;
      }
    }
    steps++;
    if (cross.ev &&
        (rc = step_events(&d, &cross, steps, t, &h, &tnew, x, xnew, k1, knew, xerr, work)))
      goto done;
    if ((rc = emit(&d, steps, t, h, tnew, x, xnew, k1, knew, work))) goto done;
    t = tnew;
    tmp = x, x = xnew, xnew = tmp;
    tmp = k1, k1 = knew, knew = tmp;
    h = h_next;
  }
done:
  if (stats) {
    stats->steps = steps;
    stats->rejected = rejected;
    stats->nrhs = d.e.nrhs;
    stats->njac = d.e.njac;
    stats->nsetup = d.e.nsetup;
    stats->err_est_max = d.e.err_est_max;
    stats->t = t;
  }
  if (s->end) s->end(&d.e);
  ttb_crossings_free(&cross);
  free(buf);
  return rc;
}
