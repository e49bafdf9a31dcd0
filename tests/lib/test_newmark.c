/*
 * test_newmark.c: the newmark and hht methods (ttb_newmark.c) against
 * closed forms.
 *
 * 1. Undamped oscillator q'' = -omega^2 q, newmark: the trapezoidal rule
 *    rotates (omega q, v) by theta = 2 atan(omega h / 2) a step, so from
 *    q = 1, v = 0 it gives q_n = cos(n theta), v_n = -omega sin(n theta): the
 *    period lengthened by omega h / theta, the amplitude kept to rounding.
 * 2. The same oscillator, hht: the step maps (q_n, v_n, a_n) linearly,
 *    x_{n+1} = A x_n, A built here from the scheme's three equations; the
 *    integration reproduces A^n x_0 (q and v / omega, relative), and its
 *    amplitude decays per step as A's spectral radius r, which tends to
 *    (1 + alpha) / (1 - alpha) as h omega grows.
 * 3. Damped forced oscillator (test_osc) against its closed form: the error
 *    falls by 4 per halving of the step (second order), the error estimate
 *    of Zienkiewicz and Xie by 8 (h^3, a local error).
 * 4. Stiff: a slow mode (omega 0.707 rad/s) and a fast one (1.4e5 rad/s) at
 *    h = 0.01 s, 350 times rk4's limit: rk4 blows up, newmark stays bounded
 *    and hht damps the fast mode away; the slow one matches its closed form.
 * 5. Events on the Hermite interpolant, failures and refused systems.
 */
#include <stdlib.h>
#include <string.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_integrate.h"

/* q'' = -K q - C q' + f0 cos(Om t), nq <= 2, unit masses. */
typedef struct lin {
  int nq;
  double K[2][2], C[2][2];
  double f0, Om;
  int jac_sign; /* 1: the true Jacobian; -1: a wrong one (Newton diverges) */
} lin;

static int lin_rhs(double t, const double *x, double *xdot, void *params) {
  const lin *s = params;
  int i, j, n = s->nq;
  for (i = 0; i < n; i++) {
    double a = i == 0 ? s->f0 * cos(s->Om * t) : 0.0;
    for (j = 0; j < n; j++) a -= s->K[i][j] * x[j] + s->C[i][j] * x[n + j];
    xdot[i] = x[n + i];
    xdot[n + i] = a;
  }
  return 0;
}

/* Dense lower blocks: column j < n rows n..2n-1 (-K), column n + j row j
   (1) and rows n..2n-1 (-C). */
static const int pat1_col[] = {0, 1, 3}, pat1_row[] = {1, 0, 1};
static const int pat2_col[] = {0, 2, 4, 7, 10}, pat2_row[] = {2, 3, 2, 3, 0, 2, 3, 1, 2, 3};
static const ttb_sparsity pat1 = {2, 2, pat1_col, pat1_row};
static const ttb_sparsity pat2 = {4, 4, pat2_col, pat2_row};

static int lin_jac(double t, const double *x, double *xdot, double *jac, void *params) {
  const lin *s = params;
  int i, j, n = s->nq, k = 0;
  (void)t;
  if (xdot) lin_rhs(t, x, xdot, params);
  for (j = 0; j < n; j++)
    for (i = 0; i < n; i++) jac[k++] = -s->jac_sign * s->K[i][j];
  for (j = 0; j < n; j++) {
    jac[k++] = 1.0;
    for (i = 0; i < n; i++) jac[k++] = -s->jac_sign * s->C[i][j];
  }
  return 0;
}

static ttb_system lin_system(lin *s) {
  ttb_system sys;
  memset(&sys, 0, sizeof sys);
  sys.nx = 2 * s->nq;
  sys.rhs = lin_rhs;
  sys.jac = lin_jac;
  sys.jac_sparsity = s->nq == 1 ? &pat1 : &pat2;
  sys.params = s;
  sys.second_order = 1;
  sys.name = "test system";
  if (!s->jac_sign) s->jac_sign = 1;
  return sys;
}

/* Every output kept. */
typedef struct track {
  long n, cap;
  double *t, *x; /* x: nx a row */
  int nx;
} track;

static int keep(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  track *r = ctx;
  (void)xdot, (void)err;
  if (r->n == r->cap) {
    r->cap = r->cap ? 2 * r->cap : 1024;
    r->t = realloc(r->t, sizeof(double) * (size_t)r->cap);
    r->x = realloc(r->x, sizeof(double) * (size_t)r->cap * (size_t)r->nx);
    if (!r->t || !r->x) abort();
  }
  r->t[r->n] = t;
  memcpy(r->x + r->n * r->nx, x, sizeof(double) * (size_t)r->nx);
  r->n++;
  return 0;
}

static void track_free(track *r) {
  free(r->t);
  free(r->x);
}

static int run(lin *s, const double *x0, double t_end, const ttb_integrate_opts *o, track *r,
               ttb_integrate_stats *st, ttb_error *err) {
  ttb_system sys = lin_system(s);
  memset(r, 0, sizeof *r);
  r->nx = sys.nx;
  return ttb_integrate(&sys, 0.0, x0, t_end, o, keep, r, st, err);
}

static void opts(ttb_integrate_opts *o, const ttb_stepper_type *m, double h) {
  ttb_integrate_defaults(o);
  o->method = m;
  o->dt = h;
  o->rtol = 1e-12;
  o->atol = 1e-15;
}

/* 1. The trapezoidal rule's rotation, 2000 steps at h omega = 0.5. */
static void test_newmark_period(void) {
  lin s = {1, {{4.0}}, {{0.0}}, 0, 0, 0};
  const double omega = 2.0, h = 0.25, theta = 2.0 * atan(omega * h / 2.0);
  double x0[2] = {1.0, 0.0}, err_q = 0.0, err_amp = 0.0;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  track r;
  long n;
  opts(&o, ttb_newmark, h);
  CHECK_INT(run(&s, x0, 2000 * h, &o, &r, &st, NULL), TTB_OK);
  CHECK_INT(r.n, 2001);
  for (n = 0; n < r.n; n++) {
    double q = r.x[2 * n], v = r.x[2 * n + 1];
    err_q = fmax(err_q, fabs(q - cos(n * theta)) + fabs(v / omega + sin(n * theta)));
    err_amp = fmax(err_amp, fabs(sqrt(q * q + v * v / (omega * omega)) - 1.0));
  }
  printf("newmark, h omega = 0.5, 2000 steps: period elongation %.6f (closed form %.6f); "
         "|q - cos(n theta)| + |v/omega + sin(n theta)| <= %.2e, amplitude error %.2e; "
         "%ld Jacobians, %ld rhs\n",
         omega * h / theta, omega * h / theta, err_q, err_amp, st.njac, st.nrhs);
  CHECK_NEAR(err_q, 0.0, 1e-11);
  CHECK_NEAR(err_amp, 0.0, 1e-13);
  CHECK_INT(st.njac, 1); /* linear, constant step: one factorisation */
  CHECK_INT(st.nsetup, 1);
  CHECK(st.err_est_max > 0.0);
  track_free(&r);
}

/* hht's amplification matrix A for the undamped oscillator at (h, omega),
   columns the response to q_n, v_n, a_n. */
static void hht_matrix(double alpha, double h, double omega, double A[3][3]) {
  const double beta = 0.25 * (1 - alpha) * (1 - alpha), gamma = 0.5 - alpha, w2 = omega * omega;
  const double den = 1.0 + (1.0 + alpha) * w2 * h * h * beta;
  int j;
  for (j = 0; j < 3; j++) {
    double x[3] = {0, 0, 0}, a;
    x[j] = 1.0;
    /* a_{n+1} = -(1+alpha) w2 q_{n+1} + alpha w2 q_n, q_{n+1} linear in a_{n+1} */
    a = (-(1.0 + alpha) * w2 * (x[0] + h * x[1] + h * h * (0.5 - beta) * x[2]) +
         alpha * w2 * x[0]) /
        den;
    A[0][j] = x[0] + h * x[1] + h * h * ((0.5 - beta) * x[2] + beta * a);
    A[1][j] = x[1] + h * ((1.0 - gamma) * x[2] + gamma * a);
    A[2][j] = a;
  }
}

/* A's spectral radius: the characteristic polynomial l^3 - c2 l^2 + c1 l -
   c0, a real root l by Newton from 0, the other two from l^2 - (c2 - l) l +
   c0 / l. */
static double spectral_radius(double A[3][3]) {
  const double c2 = A[0][0] + A[1][1] + A[2][2];
  const double c1 = A[0][0] * A[1][1] - A[0][1] * A[1][0] + A[0][0] * A[2][2] -
                    A[0][2] * A[2][0] + A[1][1] * A[2][2] - A[1][2] * A[2][1];
  const double c0 = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                    A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                    A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  double l = 0.0;
  int k;
  for (k = 0; k < 100; k++) {
    double p = ((l - c2) * l + c1) * l - c0, dp = (3 * l - 2 * c2) * l + c1;
    l -= p / dp;
  }
  {
    double sum = c2 - l, prod = c0 / l, disc = sum * sum - 4 * prod;
    if (disc < 0) return fmax(fabs(l), sqrt(prod));
    return fmax(fabs(l), (fabs(sum) + sqrt(disc)) / 2);
  }
}

/* 2. hht: A^n x_0 step by step, and the decay per step r. */
static void test_hht_damping(void) {
  const double alpha = -0.3, omega = 2.0;
  const double hw[] = {1.0, 3.0, 1000.0};
  int k;
  for (k = 0; k < 3; k++) {
    const double h = hw[k] / omega;
    lin s = {1, {{omega * omega}}, {{0.0}}, 0, 0, 0};
    double x0[2] = {1.0, 0.0}, A[3][3], y[3] = {1.0, 0.0, -omega * omega}, r, dev = 0.0;
    double amp0, amp1, decay;
    const long n0 = 20, n1 = 60;
    ttb_integrate_opts o;
    ttb_integrate_stats st;
    track tr;
    long n;
    int i, j;
    opts(&o, ttb_hht, h);
    o.hht_alpha = alpha;
    hht_matrix(alpha, h, omega, A);
    r = spectral_radius(A);
    CHECK_INT(run(&s, x0, n1 * h, &o, &tr, &st, NULL), TTB_OK);
    CHECK_INT(tr.n, n1 + 1);
    for (n = 1; n <= n1; n++) {
      double z[3];
      for (i = 0; i < 3; i++)
        for (z[i] = 0.0, j = 0; j < 3; j++) z[i] += A[i][j] * y[j];
      memcpy(y, z, sizeof y);
      dev = fmax(dev, (fabs(tr.x[2 * n] - y[0]) + fabs(tr.x[2 * n + 1] - y[1]) / omega) /
                          (fabs(y[0]) + fabs(y[1]) / omega));
    }
    /* the amplitude (omega q, v) / r^n near n0 and n1, the oscillation within
       the pair's period taken out by the largest over 20 steps */
    amp0 = amp1 = 0.0;
    for (n = n0 - 10; n <= n0 + 10; n++)
      amp0 = fmax(amp0, hypot(omega * tr.x[2 * n], tr.x[2 * n + 1]) / pow(r, (double)n));
    for (n = n1 - 20; n <= n1; n++)
      amp1 = fmax(amp1, hypot(omega * tr.x[2 * n], tr.x[2 * n + 1]) / pow(r, (double)n));
    decay = r * pow(amp1 / amp0, 1.0 / (double)(n1 - n0)); /* the measured decay a step */
    printf("hht alpha %.2f, h omega = %g: spectral radius r = %.6f (limit (1+alpha)/(1-alpha) = "
           "%.6f), |x_n - A^n x_0| / |A^n x_0| <= %.2e, amplitude decay a step from step %ld to "
           "%ld: %.6f\n",
           alpha, hw[k], r, (1 + alpha) / (1 - alpha), dev, n0, n1, decay);
    CHECK(r < 1.0);
    CHECK_NEAR(dev, 0.0, 1e-9);
    /* at h omega = 1000 the pair is nearly a double real root, whose modes
       grow like n r^n: the decay over 40 steps is r (1 + 1/n)-like */
    CHECK_NEAR(decay / r, 1.0, k < 2 ? 1e-4 : 0.02);
    if (k == 2) CHECK_NEAR(r, (1 + alpha) / (1 - alpha), 2e-3);
    track_free(&tr);
  }
}

/* 3. Second order on the damped forced oscillator (test_osc's closed form). */
static double osc_error(const ttb_stepper_type *m, double h, double *est) {
  const double *p = test_osc_model.param_defaults;
  ttb_instance *in = test_instance(&test_osc_model, p);
  ttb_system sys = ttb_instance_system(in);
  double x0[2] = {0.1, 0.0}, e = 0.0;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  track r;
  long n;
  opts(&o, m, h);
  o.atol = 1e-8; /* the estimate in absolute terms: relative ones peak where x crosses 0 */
  memset(&r, 0, sizeof r);
  r.nx = 2;
  CHECK_INT(ttb_integrate(&sys, 0.0, x0, 5.0, &o, keep, &r, &st, NULL), TTB_OK);
  for (n = 0; n < r.n; n++) {
    double xe, ve;
    test_osc_exact(p, x0[0], x0[1], r.t[n], &xe, &ve);
    e = fmax(e, fabs(r.x[2 * n] - xe) + fabs(r.x[2 * n + 1] - ve) / p[OSC_OMEGA]);
  }
  *est = st.err_est_max;
  track_free(&r);
  ttb_instance_free(in);
  return e;
}

static void test_order(void) {
  const ttb_stepper_type *m[2] = {ttb_newmark, ttb_hht};
  int k, i;
  for (k = 0; k < 2; k++) {
    double e[4], est[4], h = 0.01;
    for (i = 0; i < 4; i++, h /= 2) e[i] = osc_error(m[k], h, &est[i]);
    printf("%s on the forced damped oscillator, h = 0.01 .. 0.00125: errors %.3e %.3e %.3e "
           "%.3e (ratios %.3f %.3f %.3f); error estimates %.3e %.3e %.3e %.3e\n",
           ttb_stepper_name(m[k]), e[0], e[1], e[2], e[3], e[0] / e[1], e[1] / e[2],
           e[2] / e[3], est[0], est[1], est[2], est[3]);
    for (i = 0; i < 3; i++) {
      CHECK_BETWEEN(e[i] / e[i + 1], 3.6, 4.4);
      CHECK_BETWEEN(est[i] / est[i + 1], 6.5, 9.5);
    }
  }
}

/* 4. The stiff pair: k1 = 1 to ground under mass 1, ks = 1e10 between the
   masses; modes omega_s^2, omega_f^2 = (k1 + 2 ks -+ sqrt(k1^2 + 4 ks^2)) / 2. */
static void test_stiff(void) {
  const double k1 = 1.0, ks = 1e10, h = 0.01, t_end = 20.0;
  const double disc = sqrt(k1 * k1 + 4 * ks * ks);
  const double ws = sqrt((k1 + 2 * ks - disc) / 2), wf = sqrt((k1 + 2 * ks + disc) / 2);
  /* slow mode shape (1, u): (k1 + ks - ws^2) = ks u */
  const double u = (k1 + ks - ws * ws) / ks;
  lin s = {2, {{k1 + ks, -ks}, {-ks, ks}}, {{0, 0}, {0, 0}}, 0, 0, 0};
  double x0[4] = {1.0, u + 1e-4, 0.0, 0.0}, ys0 = (x0[0] + u * x0[1]) / (1 + u * u);
  const ttb_stepper_type *m[2] = {ttb_newmark, ttb_hht};
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  track r;
  int k;
  opts(&o, ttb_rk4, h);
  CHECK_INT(run(&s, x0, t_end, &o, &r, &st, &err), TTB_EBLOWUP);
  printf("stiff pair, omega %.4f and %.4g rad/s, h = %g s (rk4's limit %.3g s): rk4 %s\n", ws,
         wf, h, 2.0 * sqrt(2.0) / wf, err.msg);
  track_free(&r);
  for (k = 0; k < 2; k++) {
    double slow_err = 0.0, fast_end = 0.0, fast_max = 0.0;
    long n;
    opts(&o, m[k], h);
    o.hht_alpha = -0.1;
    o.rtol = o.atol = 1e-6; /* v rounds to gamma h ks eps |q| = 1e-8 */
    if (run(&s, x0, t_end, &o, &r, &st, &err)) TEST_FAIL_("%s", err.msg);
    for (n = 0; n < r.n; n++) {
      /* the slow mode's coordinate: the projection on (1, u), mass-orthogonal */
      const double *x = r.x + 4 * n;
      double ys = (x[0] + u * x[1]) / (1 + u * u), yf = (x[1] - u * x[0]) / (1 + u * u);
      slow_err = fmax(slow_err, fabs(ys - ys0 * cos(ws * r.t[n])));
      fast_max = fmax(fast_max, fabs(yf));
      if (n == r.n - 1) fast_end = fabs(yf);
    }
    printf("  %s: %ld steps, %ld Jacobians, %ld rhs: slow mode error %.2e (ws h)^2 = %.2e; fast "
           "mode: largest %.2e, at the end %.2e (start %.2e)\n",
           ttb_stepper_name(m[k]), st.steps, st.njac, st.nrhs, slow_err, ws * ws * h * h,
           fast_max, fast_end, 1e-4 / (1 + u * u));
    CHECK_NEAR(slow_err, 0.0, 2e-4); /* the phase error omega^3 h^2 t / 12 = 6e-5 */
    CHECK(fast_max < 2e-4);
    if (m[k] == ttb_hht) CHECK(fast_end < 1e-9);
    track_free(&r);
  }
}

/* 5a. A crossing of q = 0 is found on the Hermite interpolant: newmark's
   first zero is at pi / (2 omega_h), omega_h = theta / h. */
typedef struct zero {
  double t;
  int n;
} zero;

static int zero_eval(void *ctx, double t, const double *x, const double *xdot, double *g,
                     ttb_error *err) {
  (void)ctx, (void)t, (void)xdot, (void)err;
  g[0] = x[0];
  return 0;
}

static int zero_crossed(void *ctx, int i, double t, int direction, ttb_error *err) {
  zero *z = ctx;
  (void)i, (void)direction, (void)err;
  if (z->n++ == 0) z->t = t;
  return 0;
}

static void test_events(void) {
  lin s = {1, {{4.0}}, {{0.0}}, 0, 0, 0};
  const double h = 0.01, theta = 2.0 * atan(2.0 * h / 2.0);
  double x0[2] = {1.0, 0.0};
  zero z = {0, 0};
  ttb_events ev = {1, zero_eval, zero_crossed, &z, 1e-12};
  ttb_integrate_opts o;
  track r;
  opts(&o, ttb_newmark, h);
  o.events = &ev;
  o.out_dt = 0.0137; /* off the step grid: Hermite */
  CHECK_INT(run(&s, x0, 1.0, &o, &r, NULL, NULL), TTB_OK);
  printf("newmark event: first zero of q at %.9f s, pi / (2 omega_h) = %.9f s\n", z.t,
         TEST_PI / 2 * h / theta);
  CHECK_INT(z.n, 1);
  CHECK_NEAR(z.t, TEST_PI / 2 * h / theta, 1e-7);
  CHECK_INT(r.n, (long)(1.0 / 0.0137) + 2);
  CHECK(r.t[r.n - 1] == 1.0);
  track_free(&r);
}

/* 5b. Refused systems, a bad alpha, a Newton iteration that diverges. */
static void test_refusals(void) {
  lin s = {1, {{4e6}}, {{0.0}}, 0, 0, 0};
  ttb_system sys = lin_system(&s);
  double x0[2] = {1.0, 0.0};
  ttb_integrate_opts o;
  ttb_error err;
  track r;
  memset(&r, 0, sizeof r);
  r.nx = 2;
  opts(&o, ttb_hht, 0.01);
  sys.second_order = 0;
  CHECK_INT(ttb_integrate(&sys, 0.0, x0, 1.0, &o, keep, &r, NULL, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "test system: method hht integrates a system in second-order form");
  sys.second_order = 1;
  sys.jac = NULL;
  CHECK_INT(ttb_integrate(&sys, 0.0, x0, 1.0, &o, keep, &r, NULL, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "has no Jacobian");
  o.hht_alpha = -0.5;
  CHECK_INT(ttb_integrate_check(&o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "alpha -0.5 is not in [-1/3, 0]");
  o.hht_alpha = 0.01;
  CHECK_INT(ttb_integrate_check(&o, &err), TTB_EINVAL);
  o.method = ttb_newmark; /* newmark has no alpha */
  CHECK_INT(ttb_integrate_check(&o, &err), TTB_OK);
  o.rtol = 2.0;
  CHECK_INT(ttb_integrate_check(&o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "method newmark needs --rtol");
  opts(&o, ttb_hht, 0.01);
  o.linear_solver = TTB_LINEAR_DENSE; /* bdf's only */
  CHECK_INT(ttb_integrate_check(&o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "method hht solves by KLU: --linear-solver auto");
  o.linear_solver = TTB_LINEAR_SPARSE;
  CHECK_INT(ttb_integrate_check(&o, &err), TTB_OK);
  opts(&o, ttb_newmark, 0.01);
  s.jac_sign = -1; /* J = I + beta h^2 K: the iteration's factor is about -1 */
  CHECK_INT(run(&s, x0, 1.0, &o, &r, NULL, &err), TTB_ENOCONV);
  CHECK_CONTAINS(err.msg, "test system: newmark: the Newton iteration failed to converge at step "
                          "1, t = 0 s");
  track_free(&r);
  CHECK(ttb_stepper_find("newmark") == ttb_newmark && ttb_stepper_find("hht") == ttb_hht);
  CHECK_CONTAINS(ttb_stepper_names(), "newmark or hht");
}

int main(void) {
  test_newmark_period();
  test_hht_damping();
  test_order();
  test_stiff();
  test_events();
  test_refusals();
  return test_report("test_newmark");
}
