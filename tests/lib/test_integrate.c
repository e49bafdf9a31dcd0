/*
 * test_integrate.c: the integration driver and its methods against the
 * closed-form forced damped oscillator, an exact finite-time singularity
 * (q = tan t), the RK4 amplification factor, a failing mass matrix, the
 * convergence order of bdf from its work-precision slope, and a stiff
 * oscillator that bdf crosses in a fraction of dopri5's steps.
 */
#include <stdlib.h>
#include <string.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_integrate.h"

typedef struct osc_ctx {
  const double *p, *w;
  double x0, v0;
  double max_err;   /* max over outputs of |x - x_exact| + |v - v_exact| / omega */
  double max_xdot;  /* max |xdot - F(t, x)| */
  long n;           /* outputs seen */
  double t_first, t_last, t_prev;
  double max_gap;   /* largest interval between two outputs */
  int monotone;     /* output times strictly increasing */
} osc_ctx;

static int osc_out(void *vc, double t, const double *x, const double *xdot, ttb_error *err) {
  osc_ctx *c = vc;
  double xe, ve, f[2];
  (void)err;
  test_osc_exact(c->p, c->x0, c->v0, t, &xe, &ve);
  c->max_err = fmax(c->max_err, fabs(x[0] - xe) + fabs(x[1] - ve) / c->p[OSC_OMEGA]);
  test_osc_model.rhs(t, x, c->p, c->w, f);
  c->max_xdot = fmax(c->max_xdot, fabs(xdot[0] - f[0]) + fabs(xdot[1] - f[1]));
  if (c->n == 0) c->t_first = t;
  else if (!(t > c->t_prev)) c->monotone = 0;
  if (c->n > 0) c->max_gap = fmax(c->max_gap, t - c->t_prev);
  c->t_prev = c->t_last = t;
  c->n++;
  return 0;
}

static int run_osc(const double *p, double x0, double v0, double t_end,
                   const ttb_integrate_opts *o, osc_ctx *c, ttb_integrate_stats *st,
                   ttb_error *err) {
  ttb_instance *in = test_instance(&test_osc_model, p);
  ttb_system sys = ttb_instance_system(in);
  double x[2] = {x0, v0};
  int rc;
  memset(c, 0, sizeof *c);
  c->p = p, c->w = in->w, c->x0 = x0, c->v0 = v0, c->monotone = 1;
  rc = ttb_integrate(&sys, 0.0, x, t_end, o, osc_out, c, st, err);
  ttb_instance_free(in);
  return rc;
}

/* RK4's global error falls by 2^4 = 16 per halving of the step. */
static void test_rk4_order(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  osc_ctx c;
  double e[4], h = 0.02;
  int i;
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  for (i = 0; i < 4; i++, h /= 2) {
    o.dt = h;
    o.out_every = 1;
    CHECK_INT(run_osc(p, 0.1, 0.0, 5.0, &o, &c, &st, NULL), TTB_OK);
    e[i] = c.max_err;
    CHECK_INT(st.steps, (long)(5.0 / h + 0.5));
    CHECK_INT(st.nrhs, 4 * st.steps + 1); /* FSAL reuse: 4 evaluations per step */
    CHECK(c.max_xdot == 0.0);
    CHECK_INT(c.n, st.steps + 1);
  }
  for (i = 0; i < 3; i++) CHECK_BETWEEN(e[i] / e[i + 1], 14.0, 18.0);
}

/* Output times: every n-th step or every out_dt, the end time always; a last
   short step lands exactly on t_end. */
static void test_rk4_outputs(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  osc_ctx c;
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.dt = 0.01;
  o.out_every = 10;
  CHECK_INT(run_osc(p, 0.1, 0.0, 1.0, &o, &c, &st, NULL), TTB_OK);
  CHECK_INT(c.n, 11);
  CHECK(c.t_first == 0.0 && c.t_last == 1.0 && c.monotone);
  o.out_every = 0;
  o.out_dt = 0.05;
  CHECK_INT(run_osc(p, 0.1, 0.0, 1.005, &o, &c, &st, NULL), TTB_OK);
  CHECK_INT(st.steps, 101);
  CHECK_INT(c.n, 22); /* 0, 0.05, ..., 1.0 and 1.005 */
  CHECK(c.t_last == 1.005);
  o.dt = 0.0;
  CHECK_INT(run_osc(p, 0.1, 0.0, 1.0, &o, &c, &st, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "--dt");
}

/* Output times off the step grid come from the cubic Hermite interpolant of
   the steps, whose error falls like h^4 as RK4's own: 16 per halving. */
static void test_rk4_dense(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  osc_ctx c;
  double e[3], h = 0.02;
  int i;
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.out_dt = 0.0137; /* never a multiple of h */
  for (i = 0; i < 3; i++, h /= 2) {
    o.dt = h;
    CHECK_INT(run_osc(p, 0.1, 0.3, 5.0, &o, &c, &st, NULL), TTB_OK);
    CHECK_INT(c.n, (long)(5.0 / 0.0137) + 2);
    CHECK(c.t_last == 5.0 && c.monotone);
    CHECK_NEAR(c.max_xdot, 0.0, 1e-12);
    e[i] = c.max_err;
  }
  for (i = 0; i < 2; i++) CHECK_BETWEEN(e[i] / e[i + 1], 12.0, 20.0);
}

/* One tolerance run of an adaptive method on the oscillator against the
   closed form: outputs at every step, then every 0.0037 s (incommensurate
   with the steps, mostly inside them), both ending at t_end = 5 s. */
typedef struct tol_run {
  double err_steps, err_dense, max_xdot; /* max_xdot: of the dense run */
  long steps, outputs;                   /* of the dense run */
  ttb_integrate_stats st;
} tol_run;

static void tolerance_run(ttb_integrate_opts o, double tol, tol_run *r) {
  const double *p = test_osc_model.param_defaults;
  osc_ctx c;
  o.rtol = o.atol = tol;
  o.out_dt = 0.0;
  CHECK_INT(run_osc(p, 0.1, 0.3, 5.0, &o, &c, &r->st, NULL), TTB_OK);
  r->err_steps = c.max_err;
  CHECK_INT(c.n, r->st.steps + 1);
  CHECK(c.t_last == 5.0 && c.monotone);
  o.out_dt = 0.0037;
  CHECK_INT(run_osc(p, 0.1, 0.3, 5.0, &o, &c, &r->st, NULL), TTB_OK);
  r->err_dense = c.max_err;
  r->max_xdot = c.max_xdot;
  r->steps = r->st.steps;
  r->outputs = c.n;
  CHECK_INT(c.n, (long)(5.0 / 0.0037) + 2);
  CHECK(c.t_last == 5.0 && c.monotone);
}

/* DOPRI5 with standard and PI control: the global error against the closed
   form stays within 10 tol, at the step points and at dense-output times, and
   falls with the tolerance. */
static void test_dopri5_tolerance(void) {
  const double tol[3] = {1e-6, 1e-8, 1e-10};
  ttb_integrate_opts o;
  tol_run r[3];
  int i, pi;
  for (pi = 0; pi < 2; pi++) {
    for (i = 0; i < 3; i++) {
      ttb_integrate_defaults(&o);
      o.pi_control = pi;
      tolerance_run(o, tol[i], &r[i]);
      CHECK_NEAR(r[i].err_steps, 0.0, 10.0 * tol[i]);
      CHECK_NEAR(r[i].err_dense, 0.0, 10.0 * tol[i]);
      CHECK(r[i].outputs > 2 * r[i].steps); /* at most steps + 1 outputs fall on step ends */
      CHECK_NEAR(r[i].max_xdot, 0.0, 1e-12);
    }
    CHECK(r[2].err_dense < 1e-2 * r[0].err_dense);
  }
}

/* out_gap: every accepted step is an output, and dense outputs inside the
   longer steps keep any two within out_gap, as accurate as the steps'. */
static void test_dopri5_out_gap(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st, plain;
  osc_ctx c;
  ttb_integrate_defaults(&o);
  o.rtol = o.atol = 1e-8;
  CHECK_INT(run_osc(p, 0.1, 0.3, 5.0, &o, &c, &plain, NULL), TTB_OK);
  CHECK(c.max_gap > 0.02);
  o.out_gap = 0.01;
  CHECK_INT(run_osc(p, 0.1, 0.3, 5.0, &o, &c, &st, NULL), TTB_OK);
  CHECK_INT(st.steps, plain.steps); /* the same steps */
  CHECK(c.n > st.steps + 1 && c.max_gap <= 0.01 * (1 + 1e-12));
  CHECK_NEAR(c.max_err, 0.0, 1e-7);
  CHECK_NEAR(c.max_xdot, 0.0, 1e-12);
  CHECK(c.monotone && c.t_last == 5.0);
}

/* The 4th-order continuous extension: interpolating one step of length h
   from the exact start state, its error at theta = 1/2 falls like h^5 (32 per
   halving), while linear interpolation would fall like h^2. */
static void test_dopri5_dense_order(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  osc_ctx c;
  double e[3], h = 0.1;
  int i;
  for (i = 0; i < 3; i++, h /= 2) {
    ttb_integrate_defaults(&o);
    o.dt = h;         /* first trial step */
    o.h_max = h;      /* and every step: the error test passes at these tolerances */
    o.rtol = o.atol = 1e-2;
    o.out_dt = h / 2; /* outputs at mid-step and at the step end */
    CHECK_INT(run_osc(p, 0.1, 0.3, h, &o, &c, &st, NULL), TTB_OK);
    CHECK_INT(st.steps, 1);
    CHECK_INT(c.n, 3);
    e[i] = c.max_err;
  }
  for (i = 0; i < 2; i++) CHECK_BETWEEN(e[i] / e[i + 1], 24.0, 40.0);
}

/* RK4 on an undamped oscillator with h omega = 5 grows by |R(5i)| per step
   (R the RK4 stability polynomial); the velocity passes 1e100 after about
   log(1e100 / omega) / log|R| steps. With h omega = 1 it stays bounded. */
static void test_blowup(void) {
  double p[5], x[2] = {1.0, 0.0};
  const double omega = 100.0, z = 5.0;
  ttb_instance *in;
  ttb_system sys;
  double re = 1.0 - z * z / 2.0 + z * z * z * z / 24.0, im = z - z * z * z / 6.0;
  double predicted = (100.0 - log10(omega)) / log10(sqrt(re * re + im * im));
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  osc_ctx c;
  long step = -1;
  const char *s;
  memcpy(p, test_osc_model.param_defaults, sizeof p);
  p[OSC_OMEGA] = omega, p[OSC_ZETA] = 0.0, p[OSC_F0] = 0.0;
  in = test_instance(&test_osc_model, p);
  sys = ttb_instance_system(in);
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.dt = z / omega;
  memset(&c, 0, sizeof c);
  c.p = p, c.w = in->w, c.x0 = 1.0;
  CHECK_INT(ttb_integrate(&sys, 0.0, x, 10.0, &o, osc_out, &c, &st, &err), TTB_EBLOWUP);
  ttb_instance_free(in);
  CHECK_CONTAINS(err.msg, "x d/dt");
  CHECK_CONTAINS(err.msg, "--dt");
  CHECK_CONTAINS(err.msg, "t = ");
  s = strstr(err.msg, "at step ");
  CHECK(s && sscanf(s, "at step %ld", &step) == 1);
  CHECK_BETWEEN((double)step, predicted - 3.0, predicted + 3.0);
  CHECK_INT(st.steps, step - 1);
  CHECK_NEAR(st.t, (step - 1) * o.dt, 1e-12);

  o.dt = 1.0 / omega;
  CHECK_INT(run_osc(p, 1.0, 0.0, 10.0, &o, &c, &st, NULL), TTB_OK);
  CHECK(c.max_err < 2.0);
}

/* rhs returning 1 + k is reported as a mass matrix failing at coordinate k,
   with both methods, where q = t reaches 1: within the last rk4 step, and to
   within h_min for dopri5, which retries smaller steps (a recoverable failure). */
static int ignore_out(void *c, double t, const double *x, const double *xdot, ttb_error *e) {
  (void)c, (void)t, (void)x, (void)xdot, (void)e;
  return 0;
}

static void test_model_failure(void) {
  const ttb_stepper_type *methods[2];
  double x[2] = {0.0, 1.0};
  ttb_instance *in = test_instance(&test_pivot_model, NULL);
  ttb_system sys = ttb_instance_system(in);
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  int i;
  methods[0] = ttb_rk4, methods[1] = ttb_dopri5;
  for (i = 0; i < 2; i++) {
    ttb_integrate_defaults(&o);
    o.method = methods[i];
    o.dt = 0.1;
    CHECK_INT(ttb_integrate(&sys, 0.0, x, 2.0, &o, ignore_out, NULL, &st, &err), TTB_EMODEL);
    CHECK_CONTAINS(err.msg, "mass matrix not positive definite at coordinate swing");
    CHECK_CONTAINS(err.msg, "step");
    CHECK_BETWEEN(st.t, i == 0 ? 0.8 : 1.0 - 1e-9, 1.0);
  }
  ttb_instance_free(in);
}

/* q = tan t: dopri5 follows it, then its step falls below h_min at pi/2. */
typedef struct tan_ctx {
  double max_rel;
} tan_ctx;

static int tan_out(void *vc, double t, const double *x, const double *xdot, ttb_error *err) {
  tan_ctx *c = vc;
  (void)xdot, (void)err;
  if (t < 1.4) c->max_rel = fmax(c->max_rel, fabs(x[0] - tan(t)) / (1.0 + tan(t)));
  return 0;
}

static void test_step_underflow(void) {
  double x[2] = {0.0, 1.0};
  ttb_instance *in = test_instance(&test_tan_model, NULL);
  ttb_system sys = ttb_instance_system(in);
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  tan_ctx c = {0.0};
  ttb_integrate_defaults(&o);
  o.rtol = o.atol = 1e-9;
  o.out_dt = 0.01;
  CHECK_INT(ttb_integrate(&sys, 0.0, x, 2.0, &o, tan_out, &c, &st, &err), TTB_ESTEP);
  ttb_instance_free(in);
  CHECK_NEAR(st.t, TEST_PI / 2.0, 1e-3);
  CHECK_CONTAINS(err.msg, "h_min");
  CHECK_CONTAINS(err.msg, "tanq");
  CHECK_CONTAINS(err.msg, "step");
  CHECK_NEAR(c.max_rel, 0.0, 1e-6);
}


/* bdf (CVODE) against the closed form, at its default order 2 and at order
   5: the global error is at most the sum of the local errors, steps x tol on
   this damped oscillator, at the steps and at the dense outputs, and falls
   with the tolerance; xdot is the rhs at each output. */
static void test_bdf_tolerance(void) {
  const double tol[3] = {1e-5, 1e-7, 1e-9};
  ttb_integrate_opts o;
  tol_run r[3];
  int i, q;
  for (q = 2; q <= 5; q += 3) {
    for (i = 0; i < 3; i++) {
      ttb_integrate_defaults(&o);
      o.method = ttb_bdf;
      o.max_order = q;
      tolerance_run(o, tol[i], &r[i]);
      CHECK_NEAR(r[i].err_steps, 0.0, (double)r[i].steps * tol[i]);
      CHECK_NEAR(r[i].err_dense, 0.0, (double)r[i].steps * tol[i]);
      CHECK(r[i].max_xdot == 0.0);
      CHECK(r[i].st.njac > 0 && r[i].st.nsetup >= r[i].st.njac &&
            r[i].st.nrhs > r[i].st.steps);
    }
    printf("bdf order <= %d: global error %.2g, %.2g, %.2g at tol 1e-5, 1e-7, 1e-9\n", q,
           r[0].err_dense, r[1].err_dense, r[2].err_dense);
    CHECK(r[2].err_dense < 1e-2 * r[0].err_dense);
  }
}

/* The convergence order of bdf with its order capped at q: a method of order
   q reaches a global error E in N ~ E^(-1/q) steps whatever the step
   sequence, so over a decade of tolerances log E / log N has slope -q. */
static void test_bdf_order(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  osc_ctx c;
  double le[2], ln[2], slope;
  int q, i;
  for (q = 1; q <= 3; q++) {
    for (i = 0; i < 2; i++) {
      ttb_integrate_defaults(&o);
      o.method = ttb_bdf;
      o.max_order = q;
      o.rtol = o.atol = i == 0 ? 1e-5 : 1e-8;
      o.out_dt = 0.01;
      CHECK_INT(run_osc(p, 0.1, 0.3, 5.0, &o, &c, &st, NULL), TTB_OK);
      le[i] = log(c.max_err);
      ln[i] = log((double)st.steps);
    }
    slope = (le[1] - le[0]) / (ln[1] - ln[0]);
    printf("bdf order %d: global error ~ steps^%.2f\n", q, slope);
    CHECK_BETWEEN(slope, -q - 0.35 * q, -q + 0.35 * q);
  }
}

/* Stiff: x'' + 2 zeta omega x' + omega^2 x = omega^2 cos(Omega t), omega =
   2 pi 1000 rad/s, zeta = 0.5, Omega = 3 rad/s, started on the forced
   motion, which is slow. dopri5's step is bound by stability (about
   3.3 / omega), bdf's by the slow motion: both meet the closed form (within
   steps x tol), bdf in less than a fifth of the steps (here about a tenth);
   the sparse and the dense linear solver agree. */
static void test_bdf_stiff(void) {
  double p[5], w, W, D, x0, v0;
  ttb_integrate_opts o;
  ttb_integrate_stats sd, sb, ss;
  osc_ctx c;
  memcpy(p, test_osc_model.param_defaults, sizeof p);
  w = p[OSC_OMEGA] = 2.0 * TEST_PI * 1000.0, W = p[OSC_OMEGA_F];
  p[OSC_ZETA] = 0.5, p[OSC_F0] = w * w;
  D = (w * w - W * W) * (w * w - W * W) + w * w * W * W;
  x0 = w * w * (w * w - W * W) / D, v0 = w * w * w * W * W / D;
  ttb_integrate_defaults(&o);
  o.rtol = 1e-4;
  o.atol = 1e-7;
  CHECK_INT(run_osc(p, x0, v0, 5.0, &o, &c, &sd, NULL), TTB_OK);
  CHECK_NEAR(c.max_err, 0.0, (double)sd.steps * o.rtol);
  o.method = ttb_bdf;
  o.linear_solver = TTB_LINEAR_DENSE;
  CHECK_INT(run_osc(p, x0, v0, 5.0, &o, &c, &sb, NULL), TTB_OK);
  CHECK_NEAR(c.max_err, 0.0, (double)sb.steps * o.rtol);
  printf("stiff oscillator: dopri5 %ld steps, bdf %ld steps (%ld Jacobians), error %.2g\n",
         sd.steps, sb.steps, sb.njac, c.max_err);
  o.linear_solver = TTB_LINEAR_SPARSE;
  CHECK_INT(run_osc(p, x0, v0, 5.0, &o, &c, &ss, NULL), TTB_OK);
  CHECK_NEAR(c.max_err, 0.0, (double)ss.steps * o.rtol);
  CHECK(sd.steps > 5.0 * w / 3.3 * 0.9);
  CHECK(5 * sb.steps < sd.steps && 5 * ss.steps < sd.steps);
}

/* A system of no model: rhs fails fatally (< 0) after t = 0.5, or returns a
   NaN after t = 0.5 (a blow-up); no Jacobian, so bdf differences one. */
typedef struct fail_sys {
  int code; /* rhs's return after t = 0.5; 0: a NaN instead */
} fail_sys;

static int fail_rhs(double t, const double *x, double *xdot, void *params) {
  const fail_sys *f = params;
  xdot[0] = -x[0];
  if (t > 0.5 && f->code) return f->code;
  if (t > 0.5) xdot[0] = NAN;
  return 0;
}

static void test_bdf_failures(void) {
  double x[2] = {0.0, 1.0};
  ttb_instance *in = test_instance(&test_pivot_model, NULL), *tn;
  ttb_system sys = ttb_instance_system(in), fs;
  fail_sys f = {-3};
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  tan_ctx c = {0.0};
  ttb_integrate_defaults(&o);
  o.method = ttb_bdf;
  /* recoverable (> 0): retried with smaller steps up to the singular point */
  CHECK_INT(ttb_integrate(&sys, 0.0, x, 2.0, &o, ignore_out, NULL, &st, &err), TTB_EMODEL);
  CHECK_CONTAINS(err.msg, "mass matrix not positive definite at coordinate swing");
  CHECK_CONTAINS(err.msg, "at step ");
  CHECK_BETWEEN(st.t, 0.99, 1.0);
  ttb_instance_free(in);
  /* q = tan t: followed (order 5, as dopri5 in test_step_underflow), then the
     error test fails at pi/2 */
  tn = test_instance(&test_tan_model, NULL);
  sys = ttb_instance_system(tn);
  o.max_order = 5;
  o.rtol = o.atol = 1e-9;
  o.out_dt = 0.01;
  CHECK(ttb_integrate(&sys, 0.0, x, 2.0, &o, tan_out, &c, &st, &err) < 0);
  printf("bdf at the singularity of tan t: %s\n", err.msg);
  CHECK_CONTAINS(err.msg, "tanq");
  CHECK_CONTAINS(err.msg, "step");
  CHECK_NEAR(st.t, TEST_PI / 2.0, 1e-3);
  CHECK_NEAR(c.max_rel, 0.0, 1e-6);
  ttb_instance_free(tn);
  /* fatal (< 0) at once, and a NaN */
  memset(&fs, 0, sizeof fs);
  fs.nx = 1;
  fs.rhs = fail_rhs;
  fs.params = &f;
  ttb_integrate_defaults(&o);
  o.method = ttb_bdf;
  CHECK_INT(ttb_integrate(&fs, 0.0, x + 1, 1.0, &o, ignore_out, NULL, &st, &err), TTB_EMODEL);
  CHECK_CONTAINS(err.msg, "failed with code -3");
  CHECK_BETWEEN(st.t, 0.4, 0.5); /* the last step reached; the failure in the next */
  f.code = 0;
  CHECK_INT(ttb_integrate(&fs, 0.0, x + 1, 1.0, &o, ignore_out, NULL, &st, &err), TTB_EBLOWUP);
  CHECK_CONTAINS(err.msg, "state component x[0] = nan");
  o.linear_solver = TTB_LINEAR_SPARSE;
  CHECK_INT(ttb_integrate(&fs, 0.0, x + 1, 1.0, &o, ignore_out, NULL, &st, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "has no Jacobian");
}

static void test_bad_options(void) {
  const double *p = test_osc_model.param_defaults;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  osc_ctx c;
  ttb_integrate_defaults(&o);
  CHECK_INT(run_osc(p, 0.0, 0.0, 0.0, &o, &c, &st, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "end time");
  o.atol = 0.0;
  CHECK_INT(run_osc(p, 0.0, 0.0, 1.0, &o, &c, &st, &err), TTB_EINVAL);
  CHECK(ttb_stepper_find("rk4") == ttb_rk4 && ttb_stepper_find("dopri5") == ttb_dopri5);
  CHECK(ttb_stepper_find("bdf") == ttb_bdf && ttb_stepper_find("euler") == NULL);
  ttb_integrate_defaults(&o);
  o.method = ttb_bdf;
  o.max_order = 6;
  CHECK_INT(run_osc(p, 0.0, 0.0, 1.0, &o, &c, &st, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "--max-order");
  CHECK_INT(ttb_linear_solver_find("sparse"), TTB_LINEAR_SPARSE);
  CHECK_INT(ttb_linear_solver_find("klu"), -1);
}

int main(void) {
  test_rk4_order();
  test_rk4_outputs();
  test_rk4_dense();
  test_dopri5_tolerance();
  test_dopri5_dense_order();
  test_dopri5_out_gap();
  test_blowup();
  test_model_failure();
  test_step_underflow();
  test_bdf_tolerance();
  test_bdf_order();
  test_bdf_stiff();
  test_bdf_failures();
  test_bad_options();
  return test_report("test_integrate");
}
