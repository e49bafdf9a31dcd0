/*
 * A fit whose model is driven by an input profile (the fit file's input key):
 * a mass on a spring-damper whose foot follows a sinusoidal rail,
 *   m y'' + c (y' - v zeta'(v t)) + k (y - zeta(v t)) = 0,  zeta = A sin(2 pi x / lambda),
 * fitted (c from 800) to the closed-form steady state
 *   y(t) = A |H| sin(W t + arg H),  H = (k + i c W) / (k - m W^2 + i c W),  W = 2 pi v / lambda,
 * at c = 2000 N s/m for t in [6, 10] s (the transient, e^(-c t / 2m), is
 * e^-24 by then). The recovered c is the closed form's to the accuracy of
 * the integration and the spline of the profile (sampled unevenly, 5 cm).
 * And the input key's mistakes: an input the model lacks, a profile too
 * short for the run, each named with the fit file's line.
 *
 * Random rails of a data set (its irregularity = "SPEC" key, ttb_rails.h)
 * against the same rails from a file: the RMS and peak of y over rails of
 * eq. 10 (seed 5, sampled from x = -1 m) are computed at c = 2000 through
 * input { } and a file written by ttb_irregularity_generate, then c is fitted
 * from 800 to them through irregularity = "paper,seed=5,from=-1,..." beside a
 * second data set without it, whose runs see smooth rails (y = 0): c is
 * recovered to 1e-6, so both routes feed the model the same profile, and
 * only to the runs of their own set.
 *
 * Coverage at a fit's result (ttb_fit_problem_check_result): fitting v, the
 * run reads the profile (to 210 m) up to v 10 s: at v = 20 m/s within it, at
 * v = 22 m/s up to 220 m, beyond it, which is refused naming the input.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fit_test.h"
#include "test_util.h"
#include "ttb_fit.h"
#include "ttb_irregularity.h"
#include "ttb_rails.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double m = 250, k = 1e5, c_true = 2000, v = 20, A = 0.002, lambda = 12;

static const char model[] =
    "-- profile_follower with its damper fitted\n"
    "local p = params {\n"
    "  m = { 250, \"kg\", \"mass\" }, k = { 1e5, \"N/m\", \"spring\" },\n"
    "  c = { 2000, \"N s/m\", \"damper\", fit = true },\n"
    "  v = { 20, \"m/s\", \"speed\", fit = true },\n"
    "}\n"
    "local zeta = input(\"zeta\", \"m\", \"profile under the spring's foot\")\n"
    "local y = coord(\"y\", \"m\", \"mass displacement\")\n"
    "kinetic(p.m * dot(y) ^ 2 / 2)\n"
    "spring(p.k, p.c, y - zeta(p.v * t))\n"
    "duration(10)\n"
    "output(\"y\", y, \"m\")\n";

/* The rail from x = -10 to `to` m, spacing 5 cm +- 40 %. */
static void write_profile(const char *path, double to) {
  FILE *fp = fopen(path, "w");
  double x = -10;
  int j = 0;
  if (!fp) exit(2);
  fputs("x [m],zeta [m]\n", fp);
  for (; x <= to; x += 0.05 * (1 + 0.4 * sin(1.3 * j++)))
    fprintf(fp, "%.17g,%.17g\n", x, A * sin(2 * M_PI * x / lambda));
  fclose(fp);
}

static void write_data(const char *path) {
  const double W = 2 * M_PI * v / lambda;
  double complex H = (k + I * c_true * W) / (k - m * W * W + I * c_true * W);
  FILE *fp = fopen(path, "w");
  int j;
  if (!fp) exit(2);
  fputs("t [s],y [m]\n", fp);
  for (j = 0; j <= 200; j++) {
    double t = 6 + 0.02 * j;
    fprintf(fp, "%.17g,%.17g\n", t, A * cabs(H) * sin(W * t + carg(H)));
  }
  fclose(fp);
}

static const char fit_file[] =
    "model \"profile_fit.lua\"\n"
    "fit { \"c\", start = 800, lower = 10, upper = 1e5, log = true }\n"
    "input { zeta = \"%s\" }\n"
    "data { \"steady.csv\", output = \"y\" }\n"
    "solver { method = \"dopri5\", rtol = 1e-10, atol = 1e-14, tolerance = 1e-14 }\n";

static int load(const char *profile, const char *input, ttb_fit_problem *pb,
                ttb_model_handle *h, ttb_error *err) {
  char text[1024];
  snprintf(text, sizeof text, fit_file, profile);
  if (input) {
    char *at = strstr(text, "zeta =");
    memcpy(at, input, 4);
  }
  return fit_test_load("fit_input.lua", text, pb, h, err);
}

static const char rails_spec[] = "paper,seed=5,from=-1,length=202,names=zeta";

/* The rails of rails_spec as a profile file. */
static void write_rails(const char *path) {
  ttb_rails r;
  ttb_irregularity p;
  ttb_error err;
  const char *names[1] = {"zeta"};
  if (ttb_rails_parse(&r, rails_spec, &err) || ttb_irregularity_generate(&r.g, &p, &err) ||
      ttb_irregularity_write(path, &r.g, &p, names, 1, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    exit(2);
  }
  ttb_irregularity_free(&p);
}

static const char rails_fit_file[] =
    "model \"profile_fit.lua\"\n"
    "fit { \"c\", start = %g, lower = 10, upper = 1e5, log = true }\n"
    "%s\n"
    "features { \"%s\", quantities = { y_rms = { \"y\", \"rms\" }, y_max = { \"y\", \"max_abs\" } }"
    "%s%s%s }\n"
    "%s"
    "solver { method = \"dopri5\", rtol = 1e-10, atol = 1e-14, tolerance = 1e-14 }\n";

static void test_rails(void) {
  char text[2048], rails[128];
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_fit_result res;
  ttb_error err;
  double theta = log(c_true);
  FILE *fp;
  write_rails("rails5.csv");
  fit_test_write("rails_data.csv", "quantity,value\ny_rms,0\ny_max,0\n");
  snprintf(text, sizeof text, rails_fit_file, c_true, "input { zeta = \"rails5.csv\" }",
           "rails_data.csv", "", "", "", "");
  if (fit_test_load("fit_rails_file.lua", text, &pb, &h, &err) ||
      fit_test_synthesise(&pb, &theta, 0.0, 1)) {
    TEST_FAIL_("%s", err.msg);
    return;
  }
  printf("over the rails of %s at c = %g: y rms %.6g m, max %.6g m\n", rails_spec, c_true,
         pb.obs[0].value, pb.obs[1].value);
  CHECK(pb.obs[0].value > 1e-4 && pb.obs[1].value > pb.obs[0].value);
  fp = fopen("rails_data.csv", "w");
  fprintf(fp, "quantity,value\ny_rms,%.17g\ny_max,%.17g\n", pb.obs[0].value, pb.obs[1].value);
  fclose(fp);
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);

  fit_test_write("smooth_data.csv", "quantity,value\ny_max,0\n");
  snprintf(rails, sizeof rails, ", irregularity = \"%s\"", rails_spec);
  snprintf(text, sizeof text, rails_fit_file, 800.0, "", "rails_data.csv", rails, "", "",
           "features { \"smooth_data.csv\" }\n");
  if (fit_test_load("fit_rails.lua", text, &pb, &h, &err)) {
    TEST_FAIL_("%s", err.msg);
    return;
  }
  CHECK_INT(pb.nruns, 2);
  CHECK(pb.runs[0].rails && !pb.runs[1].rails);
  CHECK_CONTAINS(pb.runs[0].label, "rails paper seed 5");
  CHECK_CONTAINS(pb.data[0].label, "(features, rails paper seed 5)");
  if (ttb_fit_solve(&pb, NULL, &res, &err)) {
    TEST_FAIL_("fit failed: %s", err.msg);
  } else {
    printf("c fitted over rails of a data set's irregularity: %.8g N s/m (truth %g); the smooth "
           "run's max |y| %.3g m\n", res.value[0], c_true, res.model[2]);
    CHECK_NEAR(res.value[0], c_true, 1e-6 * c_true);
    CHECK(res.model[2] == 0.0);
    ttb_fit_result_free(&res);
  }
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);

  snprintf(text, sizeof text, rails_fit_file, 800.0, "", "rails_data.csv",
           ", irregularity = \"paper,band=9:3,names=zeta\"", "", "", "");
  CHECK(fit_test_load("fit_rails_bad.lua", text, &pb, &h, &err) != 0);
  printf("bad band: %s\n", err.msg);
  CHECK_CONTAINS(err.msg, "fit_rails_bad.lua:4: features: irregularity: band 9 to 3 m");
  snprintf(text, sizeof text, rails_fit_file, 800.0, "", "rails_data.csv",
           ", irregularity = \"paper,from=0,length=50,names=zeta\"", "", "", "");
  CHECK(fit_test_load("fit_rails_short.lua", text, &pb, &h, &err) != 0);
  printf("short rails: %s\n", err.msg);
  CHECK_CONTAINS(err.msg, "fit_rails_short.lua:4: irregularity: run (rails paper seed 1): the "
                          "profile of input zeta ends at x = 50 m");
}

static void test_result_coverage(void) {
  static const char text[] =
      "model \"profile_fit.lua\"\n"
      "fit { \"v\", start = 20, lower = 1, upper = 100 }\n"
      "input { zeta = \"rail.csv\" }\n"
      "data { \"steady.csv\", output = \"y\" }\n";
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_error err;
  double theta;
  if (fit_test_load("fit_cover.lua", text, &pb, &h, &err)) {
    TEST_FAIL_("%s", err.msg);
    return;
  }
  theta = 20;
  CHECK_INT(ttb_fit_problem_check_result(&pb, &theta, &err), TTB_OK);
  theta = 22;
  CHECK_INT(ttb_fit_problem_check_result(&pb, &theta, &err), TTB_EINVAL);
  printf("beyond the profile at the result: %s\n", err.msg);
  CHECK_CONTAINS(err.msg, "at the fitted values: fit_cover.lua:3: input: run (defaults): rail.csv:");
  CHECK_CONTAINS(err.msg, "the profile of input zeta ends at x = 2");
  CHECK_CONTAINS(err.msg, "up to x = 220 m (at t = 10 s)");
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);
}

int main(void) {
  ttb_fit_problem pb;
  ttb_model_handle h;
  ttb_fit_result res;
  ttb_error err;
  fit_test_write("profile_fit.lua", model);
  write_profile("rail.csv", 210);
  write_profile("rail_short.csv", 150);
  write_data("steady.csv");

  if (load("rail.csv", NULL, &pb, &h, &err)) {
    TEST_FAIL_("%s", err.msg);
    return test_report("fit_input");
  }
  if (ttb_fit_solve(&pb, NULL, &res, &err)) {
    TEST_FAIL_("fit failed: %s", err.msg);
  } else {
    printf("c fitted to the closed-form steady state: %.8g N s/m (truth %g)\n", res.value[0],
           c_true);
    CHECK_NEAR(res.value[0], c_true, 1e-4 * c_true);
    ttb_fit_result_free(&res);
  }
  ttb_fit_problem_free(&pb);
  ttb_model_close(&h);

  CHECK(load("rail_short.csv", NULL, &pb, &h, &err) != 0);
  printf("short profile: %s\n", err.msg);
  CHECK_CONTAINS(err.msg, "fit_input.lua:3: input: run (defaults): rail_short.csv:");
  CHECK_CONTAINS(err.msg, "up to x = 200 m (at t = 10 s)");
  CHECK(load("rail.csv", "zeto", &pb, &h, &err) != 0);
  printf("unknown input: %s\n", err.msg);
  CHECK_CONTAINS(err.msg, "fit_input.lua:3: input: model profile_fit has no input 'zeto'; did "
                          "you mean 'zeta'?");
  test_rails();
  test_result_coverage();
  return test_report("fit_input");
}
