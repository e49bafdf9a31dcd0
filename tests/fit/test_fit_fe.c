/*
 * ttb fit on a model with a finite-element substructure (fe_vehicle.lua: a
 * quarter car over a beam of 6 Hermite elements), its fitted parameters the
 * vehicle's body mass m_b, suspension stiffness k_s and damping c_s:
 *  - the residual Jacobian from forward sensitivities (ttb_subsys_sens.c's
 *    dF/dp, dg/dp and output derivatives spread over the beam's DOFs)
 *    against central differences of whole runs (ttb_fit_check_gradient):
 *    with fixed-step RK4 the sensitivities are the exact derivatives of the
 *    discrete solution (to 1e-5, as test_fit_sens: measured 3e-8); with
 *    bdf on KLU (k_s alone, to keep the test short) to its error control
 *    (measured with all three: 1.5e-3 at rtol 1e-10, 7e-5 at 1e-12). The data read the body's acceleration (q''), the
 *    contact force (a moving field point), the beam's midspan deflection
 *    and acceleration (a fixed point of u and of u''), and a feature; the
 *    start is the static equilibrium, whose sensitivity to m_b is the
 *    weight's through the beam (dq0/dp = -K^-1 dg/dp, K sparse);
 *  - recovery: noise-free records made at m_b = 4000 kg, k_s = 4e5 N/m,
 *    c_s = 1.5e4 N s/m, fitted in log space from 30-50 % away, give them
 *    back to 1e-6 relative.
 */
#include <math.h>
#include <stdio.h>

#include "fit_test.h"
#include "test_util.h"
#include "ttb_fit.h"
#include "ttb_fit_eval.h"

static const char *dir;

#define FIT_PARAMS                                                         \
  "fit { \"m_b\", start = %g, lower = 500, upper = 2e4, log = true }\n"   \
  "fit { \"k_s\", start = %g, lower = 1e4, upper = 1e7, log = true }\n"   \
  "fit { \"c_s\", start = %g, lower = 1e2, upper = 1e6, log = true }\n"
#define DATA                                                                \
  "data { \"fe_acc.csv\", output = \"body_acc\" }\n"                        \
  "data { \"fe_force.csv\", output = \"contact\" }\n"                       \
  "data { \"fe_disp.csv\", output = \"mid\" }\n"                            \
  "data { \"fe_acc.csv\", output = \"mid_acc\" }\n"

/* The fit file: the three parameters fitted from start, or (start NULL)
   k_s alone from 5e5. */
static int load(const char *name, const double *start, const char *extra, const char *solver,
                ttb_fit_problem *pb, ttb_model_handle *h) {
  char text[2048], fit[512];
  ttb_error err;
  if (start) snprintf(fit, sizeof fit, FIT_PARAMS, start[0], start[1], start[2]);
  else snprintf(fit, sizeof fit, "fit { \"k_s\", start = 5e5, lower = 1e4, upper = 1e7, log = true }\n");
  snprintf(text, sizeof text, "model \"%s/fe_vehicle.lua\"\n%s" DATA "%s%s", dir, fit, extra,
           solver);
  if (fit_test_load(name, text, pb, h, &err)) {
    TEST_FAIL_("%s: %s", name, err.msg);
    return -1;
  }
  return 0;
}

static void check_gradient(const char *name, const double *start, const char *solver, double tol) {
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_error err;
  double theta[3], rel[3];
  if (load(name, start, "features { \"fe_features.csv\" }\n", solver, &pb, &h)) return;
  ttb_fit_theta_start(&pb, theta);
  if (ttb_fit_check_gradient(&pb, theta, 1e-5, rel, stderr, &err)) TEST_FAIL_("%s: %s", name, err.msg);
  else
    for (int k = 0; k < pb.nf; k++) CHECK_BETWEEN(rel[k], 0.0, tol);
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);
}

static void recover(void) {
  static const double start[3] = {2800, 6e5, 1e4}, truth[3] = {4000, 4e5, 1.5e4};
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_fit_result res;
  ttb_error err;
  double theta[3];
  if (load("fe_recover.lua", start, "", "solver { method = \"rk4\", dt = 2e-4, tolerance = 1e-14 }\n",
           &pb, &h))
    return;
  for (int k = 0; k < 3; k++) theta[k] = log(truth[k]); /* all fitted in log space */
  if (fit_test_synthesise(&pb, theta, 0.0, 1)) {
    TEST_FAIL_("synthesising the records failed");
  } else if (ttb_fit_solve(&pb, NULL, &res, &err)) {
    TEST_FAIL_("fit failed: %s", err.msg);
  } else {
    for (int k = 0; k < 3; k++) {
      fprintf(stderr, "%s = %.9g (truth %g)\n", pb.par[k].name, res.value[k], truth[k]);
      CHECK_NEAR(res.value[k], truth[k], 1e-6 * truth[k]);
    }
    ttb_fit_result_free(&res);
  }
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);
}

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: test_fit_fe TESTS/FIT\n");
    return 2;
  }
  dir = argv[1];
  fit_test_grid("fe_acc.csv", "m/s^2", 0.01, 64);
  fit_test_grid("fe_force.csv", "N", 0.01, 64);
  fit_test_grid("fe_disp.csv", "m", 0.01, 64);
  fit_test_write("fe_features.csv", "quantity,value\nmid_max,0\nbody_acc_rms,0\n");
  static const double start[3] = {3000, 5e5, 1e4};
  check_gradient("fe_sens_rk4.lua", start, "solver { method = \"rk4\", dt = 2e-4 }\n", 1e-5);
  check_gradient("fe_sens_bdf.lua", NULL,
                 "solver { method = \"bdf\", linear_solver = \"sparse\", rtol = 1e-12, "
                 "atol = 1e-15 }\n",
                 1e-3);
  recover();
  return test_report("fit_fe");
}
