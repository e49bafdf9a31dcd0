/*
 * Residual Jacobians from forward sensitivities against central finite
 * differences of whole runs (ttb_fit_check_gradient), on the two-mass chain
 * (two dampers, one in log space; time histories of a relative output and of
 * a force, features max |y2| and RMS y1 at another forcing frequency), the
 * three-mass vehicle (damping c; the body acceleration, which uses q'', a
 * relative displacement and the wheel load at another speed; features) and
 * the paper model ttbi over a full crossing at v = 0.5 v_cr, H_m = 10 (xi_b,
 * c_by, h_mag; the midspan time history, and max |car_disp|, RMS car_acc,
 * max |daf_signed_right| each for one parameter alone, so that the figure is
 * that derivative's own relative error).
 * Fixed-step RK4: the sensitivities are then the exact derivatives of the
 * discrete solution, so agreement to 1e-5 is expected (differences 1e-10 ..
 * 6e-7, the larger ones the differences' rounding: step 1e-4 instead of
 * 1e-5 brings the ttbi ones to 1.2e-7 and below). The adaptive methods,
 * dopri5 and bdf (whose Newton matrix takes the sensitivity system's block
 * diagonal, ttb_sens.h), agree to the accuracy of their error control.
 */
#include <stdio.h>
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

/* The paper model over a full crossing at v = 0.5 v_cr, H_m = 10, fitting
   `fit` and observing `obs`. */
#define TTBI_XI "fit { \"xi_b\", start = 0.02, lower = 1e-3, upper = 0.3, log = true }\n"
#define TTBI_C "fit { \"c_by\", start = 6e4, lower = 1e3, upper = 1e6, log = true }\n"
#define TTBI_H "fit { \"h_mag\", start = 0.9, lower = 0.1, upper = 3 }\n"
static void check_ttbi(const char *fit, const char *obs) {
  char text[1024];
  snprintf(text, sizeof text,
           "model \"ttbi\"\n%sfix { v = 36.16, H_m = 10 }\n%s"
           "solver { method = \"rk4\", dt = 1e-4 }\n",
           fit, obs);
  check("sens_ttbi.lua", text, 1e-5);
}

int main(void) {
  int i, j;
  fit_test_grid("sens_grid.csv", "m", 0.01, 300);
  fit_test_grid("sens_force_grid.csv", "N", 0.01, 300);
  fit_test_write("sens_features.csv", "quantity,value,W\ny2_max,0,15\ny1_rms,0,12\n");
  check("sens_two_mass.lua",
        "model \"two_mass_chain\"\n"
        "fit { \"c1\", start = 0.8, lower = 0.01, upper = 10 }\n"
        "fit { \"c2\", start = 0.3, lower = 0.01, upper = 10, log = true }\n"
        "data { \"sens_grid.csv\", output = \"y1\" }\n"
        "data { \"sens_force_grid.csv\", output = \"spring2_force\", set = { F0 = 2 } }\n"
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
  check("sens_two_mass_bdf.lua",
        "model \"two_mass_chain\"\n"
        "fit { \"c1\", start = 0.8 }\n"
        "fit { \"c2\", start = 0.3 }\n"
        "data { \"sens_grid.csv\", output = \"y2\" }\n"
        "solver { method = \"bdf\", linear_solver = \"sparse\", max_order = 5, rtol = 1e-12,\n"
        "         atol = 1e-15, t_end = 3 }\n",
        1e-4);
  fit_test_grid("sens3_grid.csv", "m", 0.01, 400);
  fit_test_grid("sens3_acc_grid.csv", "m/s^2", 0.01, 400);
  fit_test_grid("sens3_force_grid.csv", "N", 0.01, 400);
  fit_test_write("sens3_features.csv", "quantity,value\nbody_acc_max,0\nmidspan_rms,0\n");
  check("sens_three_mass.lua",
        "model \"three_mass\"\n"
        "fit { \"c\", start = 3000, lower = 1, upper = 1e5, log = true }\n"
        "data { \"sens3_acc_grid.csv\", output = \"body_acc\" }\n"
        "data { \"sens3_grid.csv\", output = \"body_disp\" }\n"
        "data { \"sens3_force_grid.csv\", output = \"front_wheel_load\", set = { v = 8 } }\n"
        "features { \"sens3_features.csv\" }\n"
        "solver { method = \"rk4\", dt = 1e-3, t_end = 4 }\n",
        1e-5);
  fit_test_grid("sensi_grid.csv", "m", 0.01, 276);
  fit_test_write("sensi_features.csv", "quantity,value\ncar_disp_max,0\ncar_acc_rms,0\n"
                                       "daf_max,0\n");
  check_ttbi(TTBI_XI TTBI_C TTBI_H, "data { \"sensi_grid.csv\", output = \"midspan_right\" }\n");
  for (i = 0; i < 3; i++) /* one feature, one parameter: the figure is its relative error */
    for (j = 0; j < 3; j++) {
      static const char *const fit[] = {TTBI_XI, TTBI_C, TTBI_H};
      static const char *const feature[] = {
          "car_disp_max = { \"car_disp\", \"max_abs\" }", "car_acc_rms = { \"car_acc\", \"rms\" }",
          "daf_max = { \"daf_signed_right\", \"max_abs\" }"};
      char obs[256];
      snprintf(obs, sizeof obs, "features { \"sensi_features.csv\", quantities = { %s } }\n",
               feature[i]);
      check_ttbi(fit[j], obs);
    }
  return test_report("fit_sensitivities");
}
