/*
 * A parameter with no effect on the data is reported as not identifiable:
 * two uncoupled oscillators (decoupled.lua), a record of a alone, both
 * dampers fitted. c_a must be recovered (noise-free, to 1e-6) and c_b named
 * in a warning, with no standard error.
 */
#include <math.h>
#include <stdio.h>

#include "fit_test.h"
#include "test_util.h"
#include "ttb_fit.h"

int main(int argc, char **argv) {
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_fit_result res;
  ttb_error err;
  char fit[2048];
  double theta[2] = {0.5, 0.3};
  if (argc < 2) return 2;
  snprintf(fit, sizeof fit,
           "model \"%s/decoupled.lua\"\n"
           "fit { \"c_a\", start = 1.0, lower = 1e-3, upper = 10 }\n"
           "fit { \"c_b\", start = 1.0, lower = 1e-3, upper = 10 }\n"
           "data { \"id_grid.csv\", output = \"ya\" }\n"
           "solver { method = \"rk4\", dt = 1e-3, tolerance = 1e-14 }\n",
           argv[1]);
  fit_test_grid("id_grid.csv", "m", 0.01, 500);
  if (fit_test_load("id_fit.lua", fit, &pb, &h, &err)) {
    TEST_FAIL_("%s", err.msg);
    return test_report("fit_identify");
  }
  if (fit_test_synthesise(&pb, theta, 0.0, 1) == 0 && ttb_fit_solve(&pb, NULL, &res, &err) == 0) {
    fprintf(stderr, "%s", res.warnings);
    CHECK_NEAR(res.value[0], 0.5, 0.5e-6);
    CHECK(res.identifiable[0]);
    CHECK(!res.identifiable[1]);
    CHECK(isnan(res.se[1]));
    CHECK_CONTAINS(res.warnings, "c_b is not identifiable");
    CHECK(strstr(res.warnings, "c_a") == NULL);
    ttb_fit_result_free(&res);
  } else {
    TEST_FAIL_("%s", err.msg);
  }
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);
  return test_report("fit_identify");
}
