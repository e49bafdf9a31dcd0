/*
 * Residual Jacobians from forward sensitivities against central finite
 * differences of whole runs (ttb_fit_check_gradient), on the two-mass chain
 * (two dampers, one in log space; time histories of a relative output and of
 * a force, features max |y2| and RMS y1 at another forcing frequency) and the
 * three-mass vehicle (damping c; the body acceleration, which uses q'', a
 * relative displacement and the wheel load at another speed; features).
 * Fixed-step RK4: the sensitivities are then the exact derivatives of the
 * discrete solution, so agreement to 1e-5 is expected (differences 1e-9).
 */
#include <stdlib.h>

#include "fit_test.h"
#include "test_util.h"
#include "ttb_fit_eval.h"

static void check(const char *name, const char *fit, double tol) {
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_error err;
  double theta[8], rel[8];
  int k;
  if (fit_test_load(name, fit, &pb, &h, &err)) {
    TEST_FAIL_("%s: %s", name, err.msg);
    return;
  }
  ttb_fit_theta_start(&pb, theta);
  if (ttb_fit_check_gradient(&pb, theta, 1e-5, rel, stderr, &err)) {
    TEST_FAIL_("%s: %s", name, err.msg);
  } else {
    for (k = 0; k < pb.nf; k++) CHECK_BETWEEN(rel[k], 0.0, tol);
  }
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);
}

int main(void) {
  fit_test_grid("sens_grid.csv", 0.01, 300);
  fit_test_write("sens_features.csv", "quantity,value,W\ny2_max,0,15\ny1_rms,0,12\n");
  check("sens_two_mass.lua",
        "model \"two_mass_chain\"\n"
        "fit { \"c1\", start = 0.8, lower = 0.01, upper = 10 }\n"
        "fit { \"c2\", start = 0.3, lower = 0.01, upper = 10, log = true }\n"
        "data { \"sens_grid.csv\", output = \"y1\" }\n"
        "data { \"sens_grid.csv\", output = \"spring2_force\", set = { F0 = 2 } }\n"
        "features { \"sens_features.csv\" }\n"
        "solver { method = \"rk4\", dt = 1e-3, t_end = 3, feature_outputs = 300 }\n",
        1e-5);
  check("sens_two_mass_dopri5.lua",
        "model \"two_mass_chain\"\n"
        "fit { \"c1\", start = 0.8 }\n"
        "fit { \"c2\", start = 0.3 }\n"
        "data { \"sens_grid.csv\", output = \"y2\" }\n"
        "solver { rtol = 1e-12, atol = 1e-15, t_end = 3 }\n",
        1e-4);
  fit_test_grid("sens3_grid.csv", 0.01, 400);
  fit_test_write("sens3_features.csv", "quantity,value\nbody_acc_max,0\nmidspan_rms,0\n");
  check("sens_three_mass.lua",
        "model \"three_mass\"\n"
        "fit { \"c\", start = 3000, lower = 1, upper = 1e5, log = true }\n"
        "data { \"sens3_grid.csv\", output = \"body_acc\" }\n"
        "data { \"sens3_grid.csv\", output = \"body_disp\" }\n"
        "data { \"sens3_grid.csv\", output = \"front_wheel_load\", set = { v = 8 } }\n"
        "features { \"sens3_features.csv\" }\n"
        "solver { method = \"rk4\", dt = 1e-3, t_end = 4 }\n",
        1e-5);
  return test_report("fit_sensitivities");
}
