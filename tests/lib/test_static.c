/*
 * test_static.c: Newton equilibrium of the hanging two-mass chain against its
 * hand solution, a singular stiffness matrix, both with K dense and sparse
 * (KLU), the dense LU against a known system, and the equilibrium as a rest
 * point of the integrator.
 */
#include <stdlib.h>
#include <string.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_integrate.h"
#include "ttb_dense.h"
#include "ttb_static.h"

static void chain_params(double *p) {
  memcpy(p, test_chain_model.param_defaults, sizeof(double) * 7);
}

/* K dense (the default for 2 coordinates), or sparse with sparse = 1. */
static const ttb_static_opts *solver(int sparse) {
  static ttb_static_opts o;
  ttb_static_defaults(&o);
  if (sparse) o.sparse_min = 1;
  return &o;
}

/* Defaults: k1 y1 + k3 y1^3 = -g (m1 + m2) = -200 has the root y1 = -0.1
   (100 + 100 = 200), and y2 = y1 - g m2 / k2 = -0.1 - 0.1. */
static void test_hand_solution(int sparse) {
  const ttb_static_opts *o = solver(sparse);
  double p[7], q[2] = {0.0, 0.0};
  int iters = 0;
  ttb_error err;
  chain_params(p);
  CHECK_INT(ttb_static_solve(&test_chain_model, p, NULL, 0.0, q, o, &iters, &err), TTB_OK);
  CHECK_NEAR(q[0], -0.1, 1e-12);
  CHECK_NEAR(q[1], -0.2, 1e-12);
  CHECK_BETWEEN(iters, 3, 20); /* nonlinear: more than one Newton step */

  /* linear springs (k3 = 0): y1 = -200 / 1000, y2 = y1 - 80 / 800 */
  p[CHAIN_K3] = 0.0;
  q[0] = q[1] = 0.0;
  CHECK_INT(ttb_static_solve(&test_chain_model, p, NULL, 0.0, q, o, &iters, &err), TTB_OK);
  CHECK_NEAR(q[0], -0.2, 1e-14);
  CHECK_NEAR(q[1], -0.3, 1e-14);
  CHECK_BETWEEN(iters, 1, 2);
}

static void test_initial_state(void) {
  double p[7], x[4] = {9, 9, 9, 9};
  ttb_error err;
  chain_params(p);
  CHECK_INT(ttb_initial_state(&test_chain_model, p, NULL, 0.0, x, &err), TTB_OK);
  CHECK_NEAR(x[0], -0.1, 1e-12);
  CHECK_NEAR(x[1], -0.2, 1e-12);
  CHECK(x[2] == 0.0 && x[3] == 0.0);
}

/* The lower spring removed: nothing holds y_lower. */
static void test_singular(int sparse) {
  const ttb_static_opts *o = solver(sparse);
  double p[7], q[2] = {0.0, 0.0};
  ttb_error err;
  chain_params(p);
  p[CHAIN_K2] = 0.0;
  CHECK_INT(ttb_static_solve(&test_chain_model, p, NULL, 0.0, q, o, NULL, &err),
            TTB_ESINGULAR);
  CHECK_CONTAINS(err.msg, "coordinate y_lower");
  CHECK_CONTAINS(err.msg, "singular");
  /* the whole chain floating: the rigid-body mode shows on the last coordinate */
  chain_params(p);
  p[CHAIN_K1] = p[CHAIN_K3] = 0.0;
  q[0] = q[1] = 0.0;
  CHECK_INT(ttb_static_solve(&test_chain_model, p, NULL, 0.0, q, o, NULL, &err),
            TTB_ESINGULAR);
  CHECK_CONTAINS(err.msg, "coordinate y_lower");
}

static void test_no_convergence(void) {
  double p[7], q[2] = {0.0, 0.0};
  ttb_static_opts o;
  ttb_error err;
  chain_params(p);
  ttb_static_defaults(&o);
  o.max_iter = 2;
  CHECK_INT(ttb_static_solve(&test_chain_model, p, NULL, 0.0, q, &o, NULL, &err), TTB_ENOCONV);
  CHECK_CONTAINS(err.msg, "2 Newton iterations");
}

/* A 3 x 3 system that needs row exchanges, x = (1, 2, 3). */
static void test_lu(void) {
  double a[9] = {0, 2, 1, 1, 1, 3, 2, 0, 1}; /* columns */
  double b[3], scale[3] = {2, 3, 2};
  int piv[3], i;
  for (i = 0; i < 3; i++) b[i] = a[i] * 1 + a[i + 3] * 2 + a[i + 6] * 3;
  CHECK_INT(ttb_lu_factor(3, a, piv, scale, 1e-12), -1);
  ttb_lu_solve(3, a, piv, b);
  CHECK_NEAR(b[0], 1.0, 1e-14);
  CHECK_NEAR(b[1], 2.0, 1e-14);
  CHECK_NEAR(b[2], 3.0, 1e-14);
  {
    double s[9] = {1, 2, 3, 2, 4, 6, 0, 1, 0}; /* column 1 = 2 column 0 */
    double sc[3] = {3, 6, 1};
    CHECK_INT(ttb_lu_factor(3, s, piv, sc, 1e-12), 1);
  }
}

/* Started at the equilibrium the chain stays there (the dynamics know nothing
   of the static solver); started from rest it settles there. */
static double max_dev, last_dev;
static int deviation(void *c, double t, const double *x, const double *xdot, ttb_error *e) {
  (void)c, (void)t, (void)xdot, (void)e;
  last_dev = fmax(fabs(x[0] + 0.1), fabs(x[1] + 0.2));
  max_dev = fmax(max_dev, last_dev);
  return 0;
}

static void test_rest_point(void) {
  double p[7], x0[4] = {0, 0, 0, 0};
  ttb_instance *in;
  ttb_system sys;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  chain_params(p);
  in = test_instance(&test_chain_model, p);
  sys = ttb_instance_system(in);
  CHECK_INT(ttb_instance_equilibrium(in, 0.0, NULL), TTB_OK);
  ttb_integrate_defaults(&o);
  o.rtol = o.atol = 1e-10;
  max_dev = 0.0;
  CHECK_INT(ttb_integrate(&sys, 0.0, in->x0, 10.0, &o, deviation, NULL, &st, NULL), TTB_OK);
  CHECK_NEAR(max_dev, 0.0, 1e-9);
  p[CHAIN_C] = 50.0;
  ttb_instance_set_params(in, p);
  CHECK_INT(ttb_instance_update(in, NULL), TTB_OK);
  o.out_dt = 100.0; /* outputs at t = 0 and t_end */
  max_dev = 0.0;
  CHECK_INT(ttb_integrate(&sys, 0.0, x0, 100.0, &o, deviation, NULL, &st, NULL), TTB_OK);
  ttb_instance_free(in);
  CHECK_NEAR(max_dev, 0.2, 1e-12); /* the start, y2 = 0 */
  CHECK_NEAR(last_dev, 0.0, 1e-9);
}

int main(void) {
  test_hand_solution(0);
  test_hand_solution(1);
  test_initial_state();
  test_singular(0);
  test_singular(1);
  test_no_convergence();
  test_lu();
  test_rest_point();
  return test_report("test_static");
}
