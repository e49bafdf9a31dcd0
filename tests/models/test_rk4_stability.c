/*
 * test_rk4_stability: the step limit ttb refuses rk4 beyond, on the
 * undamped two-mass chain, against the closed form of its modes: omega^2
 * are the roots of m1 m2 w^2 - (m1 k2 + m2 (k1 + k2)) w + k1 k2 = 0, so
 * the limit is 2 sqrt(2) / omega_max. The constant itself is checked by
 * integrating: just within the limit the motion stays bounded, just beyond
 * it grows. An indefinite stiffness (k1 < 0) is counted as one unstable
 * mode with the root below zero.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "simulate.h"
#include "test_util.h"
#include "two_mass_chain.h"

static const ttb_model *m = &two_mass_chain_model;

/* The parameters: undamped, unforced, no gravity, ground spring k1. */
static void chain(double *p, double k1) {
  memcpy(p, m->param_defaults, sizeof(double) * (size_t)m->np);
  p[param_index(m, "c1")] = p[param_index(m, "c2")] = 0.0;
  p[param_index(m, "F0")] = p[param_index(m, "g")] = 0.0;
  p[param_index(m, "k1")] = k1;
}

/* The roots omega^2 of the chain's characteristic equation, lower first. */
static void closed_form(const double *p, double *lo, double *hi) {
  double m1 = p[param_index(m, "m1")], m2 = p[param_index(m, "m2")];
  double k1 = p[param_index(m, "k1")], k2 = p[param_index(m, "k2")];
  double a = m1 * m2, b = m1 * k2 + m2 * (k1 + k2), c = k1 * k2;
  double d = sqrt(b * b - 4 * a * c);
  *lo = (b - d) / (2 * a);
  *hi = (b + d) / (2 * a);
}

static ttb_integrate_opts rk4_at(double dt) {
  ttb_integrate_opts o;
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.dt = dt;
  return o;
}

/* The largest |y2| over 300 steps of dt from y2 = 1 mm, at rest. */
static double amplitude(const double *p, double dt) {
  double x0[4] = {0.0, 1e-3, 0.0, 0.0};
  ttb_integrate_opts o = rk4_at(dt);
  history h;
  double a;
  if (simulate(m, p, x0, 300 * dt, &o, output_index(m, "y2"), &h)) return NAN;
  a = history_max_abs(&h);
  history_free(&h);
  return a + 1e-3; /* the output is relative to t = 0 */
}

int main(void) {
  double p[16], lo, hi, limit, omega2_min;
  ttb_instance *in;
  ttb_integrate_opts o;
  ttb_error err;
  int unstable;

  chain(p, 400.0);
  closed_form(p, &lo, &hi);
  limit = 2.0 * sqrt(2.0) / sqrt(hi);
  CHECK_NEAR(ttb_stepper_stable_dt(ttb_rk4, sqrt(hi)), limit, 1e-15);
  CHECK(ttb_stepper_stable_dt(ttb_dopri5, sqrt(hi)) == 0.0);
  in = instance_at(m, p);
  CHECK_INT(ttb_instance_equilibrium(in, 0.0, &err), TTB_OK);
  o = rk4_at(0.999 * limit);
  CHECK_INT(ttb_instance_check_modes(in, 0.0, &o, &unstable, &omega2_min, &err), TTB_OK);
  CHECK_INT(unstable, 0);
  CHECK_NEAR(omega2_min, lo, 1e-9 * hi);
  o = rk4_at(1.001 * limit);
  CHECK_INT(ttb_instance_check_modes(in, 0.0, &o, &unstable, &omega2_min, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "stability limit");
  printf("limit %.6g s (closed form %.6g s): %s\n", ttb_stepper_stable_dt(ttb_rk4, sqrt(hi)),
         limit, err.msg);
  ttb_instance_free(in);

  /* 2 sqrt(2) itself: bounded at 0.99 of the limit, growing at 1.01 */
  CHECK_BETWEEN(amplitude(p, 0.99 * limit), 1e-3, 3e-3);
  CHECK(amplitude(p, 1.01 * limit) > 1.0);

  chain(p, -100.0);
  closed_form(p, &lo, &hi);
  in = instance_at(m, p);
  o = rk4_at(0.5 * 2.0 * sqrt(2.0) / sqrt(hi));
  CHECK_INT(ttb_instance_check_modes(in, 0.0, &o, &unstable, &omega2_min, &err), TTB_OK);
  CHECK_INT(unstable, 1);
  CHECK(lo < 0.0);
  CHECK_NEAR(omega2_min, lo, 1e-9 * hi);
  ttb_instance_free(in);
  return test_report("rk4_stability");
}
