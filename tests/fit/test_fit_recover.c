/*
 * Known parameters recovered from synthetic records made with the model:
 *  - noise-free: the two-mass chain's dampers c1 = 0.5, c2 = 0.2 N s/m (log
 *    space, from 1.5 and 0.05) and the three-mass vehicle's c = 2000 N s/m
 *    (from 8000) to 1e-6 relative;
 *  - Gaussian noise (sigma = 2e-4 m on y1 and y2, 10 seeds): the reported
 *    standard error must cover the truth like a standard error: at least
 *    5 of 10 fits within 1 sigma (nominal 6.8), at least 9 within 2 sigma.
 */
#include <math.h>
#include <stdio.h>

#include "fit_test.h"
#include "test_util.h"
#include "ttb_fit.h"

#define SEEDS 10

static const char two_mass[] =
    "model \"two_mass_chain\"\n"
    "fit { \"c1\", start = 1.5, lower = 1e-3, upper = 100, log = true }\n"
    "fit { \"c2\", start = 0.05, lower = 1e-3, upper = 100, log = true }\n"
    "data { \"rec_grid.csv\", output = \"y1\" }\n"
    "data { \"rec_grid.csv\", output = \"y2\" }\n"
    "solver { method = \"rk4\", dt = 2e-3, t_end = 6, tolerance = 1e-14 }\n";

/* Fits pb with data made at truth (variables theta_true); 0 on success. */
static int fit(ttb_fit_problem *pb, const double *theta_true, double sigma, uint64_t seed,
               ttb_fit_result *res) {
  ttb_error err;
  if (fit_test_synthesise(pb, theta_true, sigma, seed)) return -1;
  if (ttb_fit_solve(pb, NULL, res, &err)) {
    TEST_FAIL_("fit failed: %s", err.msg);
    return -1;
  }
  return 0;
}

int main(void) {
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_fit_result res;
  ttb_error err;
  const double truth[2] = {0.5, 0.2};
  double theta[2] = {log(0.5), log(0.2)};
  int within1[2] = {0, 0}, within2[2] = {0, 0}, s, k;

  fit_test_grid("rec_grid.csv", "m", 0.02, 300);
  if (fit_test_load("rec_two_mass.lua", two_mass, &pb, &h, &err)) {
    TEST_FAIL_("%s", err.msg);
    return test_report("fit_recover");
  }
  if (fit(&pb, theta, 0.0, 1, &res) == 0) {
    for (k = 0; k < 2; k++) CHECK_NEAR(res.value[k], truth[k], 1e-6 * truth[k]);
    CHECK(res.identifiable[0] && res.identifiable[1]);
    ttb_fit_result_free(&res);
  }
  for (s = 0; s < SEEDS; s++) {
    if (fit(&pb, theta, 2e-4, 1000 + (uint64_t)s, &res)) continue;
    for (k = 0; k < 2; k++) {
      double z = fabs(res.value[k] - truth[k]) / res.se[k];
      fprintf(stderr, "seed %d: %s = %.6g +- %.3g (truth %g, %.2f sigma)\n", s,
              pb.par[k].name, res.value[k], res.se[k], truth[k], z);
      within1[k] += z <= 1.0;
      within2[k] += z <= 2.0;
    }
    ttb_fit_result_free(&res);
  }
  for (k = 0; k < 2; k++) {
    CHECK_BETWEEN(within1[k], 5, SEEDS);
    CHECK_BETWEEN(within2[k], 9, SEEDS);
  }
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);

  fit_test_grid("rec3_grid.csv", "m", 0.02, 200);
  fit_test_grid("rec3_acc_grid.csv", "m/s^2", 0.02, 200);
  if (fit_test_load("rec_three_mass.lua",
                    "model \"three_mass\"\n"
                    "fit { \"c\", start = 8000, lower = 10, upper = 1e6, log = true }\n"
                    "data { \"rec3_acc_grid.csv\", output = \"body_acc\" }\n"
                    "data { \"rec3_grid.csv\", output = \"midspan\" }\n"
                    "solver { method = \"rk4\", dt = 1e-3, t_end = 4, tolerance = 1e-14 }\n",
                    &pb, &h, &err)) {
    TEST_FAIL_("%s", err.msg);
  } else {
    double th = log(2000.0);
    if (fit(&pb, &th, 0.0, 1, &res) == 0) {
      CHECK_NEAR(res.value[0], 2000.0, 1e-6 * 2000.0);
      ttb_fit_result_free(&res);
    }
    ttb_fit_problem_free(&pb);
    ttb_model_close(&h);
  }
  return test_report("fit_recover");
}
