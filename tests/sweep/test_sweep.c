/*
 * test_sweep.c: the sweep engine (ttb_sweep.h, ttb_sweep_run.h) on known
 * answers: a decimal range holds its decimals exactly (0.05:3:0.01 holds the
 * number 0.79), the grid's order (first axis fastest), a report multiplier
 * evaluated once at the base parameters and not at each point, the
 * statistics of test_osc against its closed form (max, min, max |.|, rms, the
 * time of the peak, another output at the peak), the same results on 1 and 3
 * threads, and the result file (its header, and a resume that keeps rows).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_fs.h"
#include "ttb_sweep_run.h"
#include "ttbi.h"

static void test_range(void) {
  ttb_sweep s;
  ttb_error err;
  char lit[40];
  long k;
  CHECK_INT(ttb_sweep_init(&s, &test_osc_model, NULL, 0, &err), TTB_OK);
  CHECK_INT(ttb_sweep_vary(&s, "omega=0.05:3:0.01", &err), TTB_OK);
  CHECK_INT(s.axes[0].n, 296);
  for (k = 0; k < s.axes[0].n; k++) { /* each the double nearest the decimal (5 + k) / 100 */
    snprintf(lit, sizeof lit, "%ld.%02ld", (5 + k) / 100, (5 + k) % 100);
    if (s.axes[0].factors[k] != strtod(lit, NULL)) break;
  }
  CHECK_INT(k, 296);
  CHECK(s.axes[0].factors[74] == 0.79);
  CHECK_INT(ttb_sweep_vary(&s, "zeta=0.1,0.2,0.05", &err), TTB_OK);
  CHECK_INT(s.npoints, 296 * 3);
  CHECK_INT(ttb_sweep_index(&s, 297, 0), 1); /* point 297: omega 0.06, zeta 0.2 */
  CHECK_INT(ttb_sweep_index(&s, 297, 1), 1);
  CHECK(ttb_sweep_value(&s, 1, 2) == 0.05);
  CHECK(strcmp(s.axes[0].text, "omega=0.05:3:0.01") == 0);
  CHECK(strcmp(s.axes[1].text, "zeta=0.1,0.2,0.05") == 0);
  ttb_sweep_free(&s);

  CHECK_INT(ttb_sweep_init(&s, &test_osc_model, NULL, 0, &err), TTB_OK);
  CHECK_INT(ttb_sweep_vary(&s, "omega=1:2:0.3", &err), TTB_OK); /* 1, 1.3, 1.6, 1.9 */
  CHECK_INT(s.axes[0].n, 4);
  CHECK(s.axes[0].factors[3] == 1.9);
  CHECK_INT(ttb_sweep_vary(&s, "T=1e-3:3e-3:1e-3", &err), TTB_OK);
  CHECK_INT(s.axes[1].n, 3);
  CHECK(s.axes[1].factors[2] == 3e-3);
  ttb_sweep_free(&s);
}

/* v = mu * vcr_R2 with vcr_R2 at the base parameters: the same speeds for every H_m,
   although vcr_R2 itself grows with H_m. */
static void test_report_multiplier(void) {
  static const char *const sets[] = {"I_bR=0.2"};
  ttb_instance *in = ttb_instance_new(&ttbi_model, NULL);
  ttb_sweep s;
  ttb_error err;
  double base, at30;
  CHECK_INT(ttb_instance_assign(in, "I_bR=0.2", &err), TTB_OK);
  CHECK_INT(ttb_instance_report(in, "vcr_R2", &base, &err), TTB_OK);
  CHECK_INT(ttb_instance_assign(in, "H_m=30", &err), TTB_OK);
  CHECK_INT(ttb_instance_report(in, "vcr_R2", &at30, &err), TTB_OK);
  CHECK(at30 > 1.1 * base);
  CHECK_INT(ttb_sweep_init(&s, &ttbi_model, sets, 1, &err), TTB_OK);
  CHECK_INT(ttb_sweep_vary(&s, "v=0.5,1*vcr_R2", &err), TTB_OK);
  CHECK_INT(ttb_sweep_vary(&s, "H_m=0,30", &err), TTB_OK);
  CHECK_NEAR(s.axes[0].scale, base, 0.0);
  CHECK_NEAR(ttb_sweep_value(&s, 0, ttb_sweep_index(&s, 3, 0)), base, 0.0); /* mu 1, H_m 30 */
  CHECK(strcmp(s.overrides, "I_bR=0.2") == 0);
  ttb_sweep_free(&s);
  ttb_instance_free(in);
}

/* The statistics of test_osc (from its static equilibrium x0 = F0 / omega^2)
   against the closed form on a grid 100 times finer than the samples. */
static void test_statistics(void) {
  enum { MAX, MIN, MAX_ABS_REL, RMS, T_MAX, A_AT_MAX, NSTAT };
  static const char *const stats[NSTAT] = {"x:max", "x:min", "x_rel:max_abs", "x:rms",
                                           "x:t_max", "x:max@a"};
  ttb_sweep s;
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  ttb_error err;
  double r1[2 * NSTAT], r3[2 * NSTAT];
  int k, pt;
  CHECK_INT(ttb_sweep_init(&s, &test_osc_model, NULL, 0, &err), TTB_OK);
  s.integ.rtol = 1e-11;
  s.integ.atol = 1e-13;
  s.integ.out_dt = 1e-3;
  CHECK_INT(ttb_sweep_vary(&s, "omega=5,9", &err), TTB_OK);
  for (k = 0; k < NSTAT; k++) CHECK_INT(ttb_sweep_collect(&s, stats[k], &err), TTB_OK);
  ttb_sweep_run_defaults(&o);
  o.threads = 1;
  CHECK_INT(ttb_sweep_run(&s, &o, r1, &rep, &err), TTB_OK);
  o.threads = 3;
  CHECK_INT(ttb_sweep_run(&s, &o, r3, &rep, &err), TTB_OK);
  CHECK(memcmp(r1, r3, sizeof r1) == 0);
  CHECK_INT(rep.run, 2);
  for (pt = 0; pt < 2; pt++) {
    double p[5], x0, mx = -1e300, mn = 1e300, mr = 0, sq = 0, tmax = 0, amax = 0;
    const double *r = r1 + pt * NSTAT;
    const long n = 500000;
    long i;
    memcpy(p, test_osc_model.param_defaults, sizeof p);
    p[OSC_OMEGA] = pt ? 9 : 5;
    x0 = p[OSC_F0] / (p[OSC_OMEGA] * p[OSC_OMEGA]);
    for (i = 0; i <= n; i++) {
      double t = p[OSC_T] * (double)i / (double)n, x, v, a;
      test_osc_exact(p, x0, 0.0, t, &x, &v);
      a = p[OSC_F0] * cos(p[OSC_OMEGA_F] * t) - 2 * p[OSC_ZETA] * p[OSC_OMEGA] * v -
          p[OSC_OMEGA] * p[OSC_OMEGA] * x;
      if (x > mx) mx = x, tmax = t, amax = a;
      mn = fmin(mn, x);
      mr = fmax(mr, fabs(x - x0));
      sq += (i == 0 || i == n ? 0.5 : 1.0) * x * x * p[OSC_T] / (double)n;
    }
    CHECK_NEAR(r[MAX], mx, 1e-9);
    CHECK_NEAR(r[MIN], mn, 1e-9);
    CHECK_NEAR(r[MAX_ABS_REL], mr, 1e-9);
    CHECK_NEAR(r[RMS], sqrt(sq / p[OSC_T]), 1e-7 * r[RMS]); /* trapezoidal at 1 ms */
    CHECK_NEAR(r[T_MAX], tmax, 1e-4);
    CHECK_NEAR(r[A_AT_MAX], amax, 1e-3 * fabs(amax)); /* a between two samples */
  }
  ttb_sweep_free(&s);
}

/* The file: the header names the sweep; a resume keeps the rows it finds. */
static void test_file(void) {
  ttb_sweep s;
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  ttb_error err;
  double r[3];
  char text[2048];
  FILE *fp;
  size_t n;
  CHECK_INT(ttb_mkdirs(TEST_TMP, &err), TTB_OK);
  CHECK_INT(ttb_sweep_init(&s, &test_osc_model, NULL, 0, &err), TTB_OK);
  CHECK_INT(ttb_sweep_vary(&s, "omega=4,5,6", &err), TTB_OK);
  CHECK_INT(ttb_sweep_collect(&s, "x_rel:max_abs", &err), TTB_OK);
  ttb_sweep_run_defaults(&o);
  o.path = TEST_TMP "/osc_sweep.csv";
  CHECK_INT(ttb_sweep_run(&s, &o, r, &rep, &err), TTB_OK);
  fp = fopen(o.path, "r");
  n = fp ? fread(text, 1, sizeof text - 1, fp) : 0;
  text[n] = '\0';
  if (fp) fclose(fp);
  CHECK_CONTAINS(text, "# ttb sweep: model test_osc, hash 0\n# vary omega=4,5,6 (3 values)\n"
                       "# set (the defaults)\n# integrate dopri5 rtol=1e-06 atol=1e-09\n"
                       "omega [rad/s],x_rel:max_abs [m]\n4,");
  o.resume = 1;
  CHECK_INT(ttb_sweep_run(&s, &o, r, &rep, &err), TTB_OK);
  CHECK_INT(rep.kept, 3);
  CHECK_INT(rep.run, 0);
  ttb_sweep_free(&s);
}

int main(void) {
  test_range();
  test_report_multiplier();
  test_statistics();
  test_file();
  return test_report("test_sweep");
}
