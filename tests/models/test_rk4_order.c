/*
 * test_rk4_order: the observed order of classical RK4 on a generated smooth
 * model (the two-mass chain under a harmonic force) is 4: halving the step
 * divides the error at t = 2 s by about 2^4 = 16. The reference is adaptive
 * Dormand–Prince at rtol 1e-12, an independent method.
 */
#include <math.h>
#include <stdio.h>

#include "simulate.h"
#include "test_util.h"
#include "two_mass_chain.h"

static const ttb_model *m = &two_mass_chain_model;

static double final_value(const char *method, double dt) {
  ttb_integrate_opts o;
  history h;
  double y;
  ttb_integrate_defaults(&o);
  o.method = ttb_stepper_find(method);
  o.dt = dt;
  o.rtol = 1e-12;
  o.atol = 1e-15;
  o.out_dt = 2.0;
  if (simulate(m, m->param_defaults, NULL, 2.0, &o, output_index(m, "y2"), &h)) return NAN;
  y = h.y[h.n - 1];
  history_free(&h);
  return y;
}

int main(void) {
  double ref = final_value("dopri5", 0), err[4];
  int k;
  for (k = 0; k < 4; ++k) err[k] = fabs(final_value("rk4", 0.01 / (1 << k)) - ref);
  for (k = 0; k < 3; ++k) {
    printf("rk4 dt %.5f error %.3e, ratio to dt/2: %.2f\n", 0.01 / (1 << k), err[k], err[k] / err[k + 1]);
    CHECK_BETWEEN(err[k] / err[k + 1], 14.5, 17.5);
  }
  return test_report("rk4_order");
}
