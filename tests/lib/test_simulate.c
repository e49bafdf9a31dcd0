/*
 * test_simulate.c: one crossing (ttb_simulate) on test_osc: the end-time rule
 * and its messages, the output schedule, the static equilibrium against the
 * closed form, the start from rest, the quasi-static response, the ready
 * hook, the output times given and the initial hook; the one "did you mean" tail (ttb_did_you_mean) and the setter by
 * index (ttb_instance_set_index).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <string.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_names.h"
#include "ttb_simulate.h"

typedef struct outputs {
  long n, ready;
  double t0, x0, t, x, v, t_ready;
} outputs;

static int sink(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  outputs *o = ctx;
  (void)xdot, (void)err;
  if (o->n++ == 0) o->t0 = t, o->x0 = x[0];
  o->t = t, o->x = x[0], o->v = x[1];
  return 0;
}

static int ready(void *ctx, const ttb_instance *in, const ttb_simulate_start *st,
                 ttb_error *err) {
  outputs *o = ctx;
  (void)in;
  o->ready++;
  o->t_ready = st->t_end;
  return o->n ? ttb_fail(err, TTB_EINVAL, "ready after an output") : 0;
}

static int refuse(void *ctx, const ttb_instance *in, const ttb_simulate_start *st,
                  ttb_error *err) {
  (void)ctx, (void)in, (void)st;
  return ttb_fail(err, TTB_EIO, "refused by the hook");
}

static void test_end_time(void) {
  double p[5], t;
  ttb_error err;
  memcpy(p, test_osc_model.param_defaults, sizeof p);
  CHECK_INT(ttb_end_time(&test_chain_model, NULL, 0.0, NULL, &t, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "model test_chain names no duration: give an end time (--t-end)");
  CHECK_INT(ttb_end_time(&test_chain_model, NULL, 0.0, "solver { t_end = ... }", &t, &err),
            TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "give an end time (solver { t_end = ... })");
  CHECK_INT(ttb_end_time(&test_chain_model, NULL, 2.5, NULL, &t, &err), 0);
  CHECK_NEAR(t, 2.5, 0.0);
  CHECK_INT(ttb_end_time(&test_osc_model, p, -1.0, NULL, &t, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "end time -1 s is not a positive finite time");
  CHECK_INT(ttb_end_time(&test_osc_model, p, INFINITY, NULL, &t, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "end time inf s is not a positive finite time");
  CHECK_INT(ttb_end_time(&test_osc_model, p, 0.0, NULL, &t, &err), 0);
  CHECK_NEAR(t, p[OSC_T], 0.0);
  p[OSC_T] = 0.0;
  CHECK_INT(ttb_end_time(&test_osc_model, p, 0.0, NULL, &t, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "end time 0 s (the model's duration at these parameters) is not a "
                 "positive finite time: is a speed or a length zero? (or give --t-end)");
}

static void test_crossing(void) {
  ttb_instance *in = ttb_instance_new(&test_osc_model, NULL);
  ttb_simulate_opts o;
  ttb_integrate_stats st;
  outputs out;
  ttb_error err;
  double x, v;
  CHECK(in != NULL);
  if (!in) return;
  CHECK_INT(ttb_instance_set(in, "T", 1.0, &err), 0);
  ttb_simulate_defaults(&o);
  o.integ.method = ttb_rk4;
  o.integ.dt = 1e-3;
  o.outputs = 10; /* every 100th step */
  o.ready = ready;
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, &st, &err), 0);
  CHECK_INT(out.n, 11);
  CHECK_INT(out.ready, 1);
  CHECK_NEAR(out.t_ready, 1.0, 0.0);
  CHECK_NEAR(in->t_end, 1.0, 0.0);
  CHECK_NEAR(out.t, 1.0, 1e-12);
  CHECK_INT(st.steps, 1000);
  /* from the static equilibrium x0 = F0 / omega^2 */
  CHECK_NEAR(out.x0, in->p[OSC_F0] / (in->p[OSC_OMEGA] * in->p[OSC_OMEGA]), 1e-12);
  test_osc_exact(in->p, out.x0, 0.0, 1.0, &x, &v);
  CHECK_NEAR(out.x, x, 1e-8);
  CHECK_NEAR(out.v, v, 1e-7);

  /* an explicit end time, from rest, every step */
  o.t_end = 0.5, o.from_rest = 1, o.outputs = 0, o.ready = NULL;
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, NULL, &err), 0);
  CHECK_INT(out.n, 501);
  CHECK_NEAR(out.x0, 0.0, 0.0);
  CHECK_NEAR(in->t_end, 0.5, 0.0);
  test_osc_exact(in->p, 0.0, 0.0, 0.5, &x, &v);
  CHECK_NEAR(out.x, x, 1e-8);

  /* quasi-static: x = F0 cos(Omega t) / omega^2 at every output time */
  o.from_rest = 0, o.quasi_static = 1, o.t_end = 0.0, o.integ.out_dt = 0.25;
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, &st, &err), 0);
  CHECK_INT(out.n, 5);
  CHECK_INT(st.steps, 5);
  CHECK_NEAR(out.x, in->p[OSC_F0] * cos(in->p[OSC_OMEGA_F]) /
             (in->p[OSC_OMEGA] * in->p[OSC_OMEGA]), 1e-10);
  CHECK_NEAR(out.v, 0.0, 0.0);
  o.from_rest = 1;
  CHECK_INT(ttb_simulate(in, &o, sink, &out, &st, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "cannot start from rest");

  /* the hook's failure, and the end-time rule's */
  o.from_rest = 0, o.quasi_static = 0, o.ready = refuse;
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, NULL, &err), TTB_EIO);
  CHECK_INT(out.n, 0);
  o.ready = NULL;
  CHECK_INT(ttb_instance_set(in, "T", 0.0, &err), 0);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, NULL, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "is not a positive finite time");
  ttb_instance_free(in);
}

static int start_at_rest(void *ctx, ttb_instance *in, double t0, int from_rest, double *x0,
                         ttb_error *err) {
  outputs *o = ctx;
  (void)in, (void)t0, (void)from_rest, (void)err;
  o->ready++;
  x0[0] = x0[1] = 0.0;
  return 0;
}

/* Output times given: in segments between them, or one integration on a
   uniform grid; the initial hook's state integrated. */
static void test_times(void) {
  static const double times[] = {0.0, 0.1, 0.25, 0.7};
  ttb_instance *in = ttb_instance_new(&test_osc_model, NULL);
  ttb_simulate_opts o;
  ttb_integrate_stats st;
  outputs out;
  ttb_error err;
  double x, v;
  CHECK(in != NULL);
  if (!in) return;
  ttb_simulate_defaults(&o);
  o.integ.method = ttb_rk4;
  o.integ.dt = 1e-3;
  o.t_end = 1.0;
  o.times = times, o.ntimes = 4;
  o.initial = start_at_rest;
  o.inputs_checked = 1;
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, &st, &err), 0);
  CHECK_INT(out.ready, 1);
  CHECK_NEAR(out.x0, 0.0, 0.0);
  CHECK_NEAR(out.t, 0.7, 1e-12);
  CHECK_INT(st.steps, 700);
  test_osc_exact(in->p, 0.0, 0.0, 0.7, &x, &v);
  CHECK_NEAR(out.x, x, 1e-8);
  o.integ.out_dt = 0.35, o.ntimes = 1; /* a single time: to the end time */
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, &st, &err), 0);
  CHECK_INT(out.n, 2);
  CHECK_NEAR(out.t, 1.0, 1e-12);
  o.integ.out_dt = 0.05, o.ntimes = 2, o.initial = NULL; /* uniform: to the last time */
  memset(&out, 0, sizeof out);
  CHECK_INT(ttb_simulate(in, &o, sink, &out, &st, &err), 0);
  CHECK_INT(out.n, 3);
  CHECK_NEAR(out.x0, in->x0[0], 0.0);
  CHECK_NEAR(out.t, 0.1, 1e-12);
  ttb_instance_free(in);
}

static void test_names(void) {
  static const char *const names[] = {"omega", "zeta"};
  ttb_instance *in = ttb_instance_new(&test_osc_model, NULL);
  ttb_error err;
  char buf[TTB_DID_YOU_MEAN_MAX];
  CHECK(strcmp(ttb_did_you_mean("omgea", names, 2, NULL, buf, sizeof buf),
               "; did you mean 'omega'?") == 0);
  CHECK(strcmp(ttb_did_you_mean("x", names, 0, " (it has none)", buf, sizeof buf),
               " (it has none)") == 0);
  CHECK(strcmp(ttb_did_you_mean("x", names, 0, NULL, buf, sizeof buf), "") == 0);
  if (!in) return;
  CHECK_INT(ttb_instance_set_index(in, OSC_OMEGA, NAN, &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "parameter omega: value nan is not a finite number");
  CHECK_INT(ttb_instance_set_index(in, 5, 1.0, &err), TTB_EPARAM);
  CHECK_INT(ttb_instance_set_index(in, OSC_OMEGA, 3.0, &err), 0);
  CHECK_NEAR(in->p[OSC_OMEGA], 3.0, 0.0);
  ttb_instance_free(in);
}

int main(void) {
  test_end_time();
  test_crossing();
  test_times();
  test_names();
  return test_report("test_simulate");
}
