/*
 * test_energy: with no damping, no force and nothing moving, the total
 * energy T + V of the generated pendulum on a cart (state-dependent mass
 * matrix, solved by LDL^T at every evaluation) is conserved to the
 * integrator's tolerance: the drift of Dormand–Prince falls with its
 * tolerance, and that of RK4 with the fourth power of its step.
 */
#include <math.h>
#include <stdio.h>

#include "pendulum_cart.h"
#include "simulate.h"
#include "test_util.h"

static const ttb_model *m = &pendulum_cart_model;

static double drift(const char *method, double dt, double rtol) {
  double x0[4] = {0.0, 1.2, 0.3, 0.0}; /* cart at rest, pendulum at 1.2 rad, cart pushed */
  double worst = 0;
  ttb_integrate_opts o;
  history h;
  int i;
  ttb_integrate_defaults(&o);
  o.method = ttb_stepper_find(method);
  o.dt = dt;
  o.rtol = rtol;
  o.atol = rtol * 1e-3;
  o.out_dt = 0.05;
  if (simulate(m, m->param_defaults, x0, 5.0, &o, output_index(m, "energy"), &h)) return NAN;
  for (i = 0; i < h.n; ++i) worst = fmax(worst, fabs(h.y[i] - h.y[0]));
  worst /= fabs(h.y[0]);
  history_free(&h);
  return worst;
}

int main(void) {
  double d6 = drift("dopri5", 0, 1e-6), d9 = drift("dopri5", 0, 1e-9), d12 = drift("dopri5", 0, 1e-12);
  double r1 = drift("rk4", 2e-3, 0), r2 = drift("rk4", 1e-3, 0);
  printf("relative energy drift over 5 s: dopri5 rtol 1e-6 %.2e, 1e-9 %.2e, 1e-12 %.2e; "
         "rk4 2e-3 %.2e, 1e-3 %.2e\n", d6, d9, d12, r1, r2);
  CHECK(d6 < 1e-5);
  CHECK(d9 < 1e-8);
  CHECK(d12 < 1e-11);
  CHECK(d9 < 1e-2 * d6);
  CHECK(r1 < 1e-7);
  CHECK_BETWEEN(r1 / r2, 12, 20);
  return test_report("energy");
}
