/*
 * test_run.c: the run job end to end on test_osc: the CSV against the closed
 * form from the static equilibrium x0 = F0 / omega^2, the relative output,
 * the summary, the plot, parameter overrides and the errors of a run; the
 * comfort table of the acceleration a against the closed form's (its peak on a
 * fine grid, its Sperling index from closed-form samples).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_en1991.h"
#include "ttb_run.h"
#include "ttb_sperling.h"

#define MAXROWS 4000

typedef struct table {
  long nrow;
  double v[MAXROWS][4];
  char header[256];
} table;

static table tab;

static int read_csv(const char *path, table *t) {
  FILE *fp = fopen(path, "r");
  char line[512];
  t->nrow = 0;
  if (!fp) return -1;
  if (!fgets(t->header, sizeof t->header, fp)) t->header[0] = '\0';
  while (t->nrow < MAXROWS && fgets(line, sizeof line, fp)) {
    double *r = t->v[t->nrow];
    if (sscanf(line, "%lf,%lf,%lf,%lf", &r[0], &r[1], &r[2], &r[3]) == 4) t->nrow++;
  }
  fclose(fp);
  return 0;
}

static void test_run_osc(void) {
  const double *p = test_osc_model.param_defaults;
  const double x0 = p[OSC_F0] / (p[OSC_OMEGA] * p[OSC_OMEGA]);
  ttb_run_opts o;
  ttb_error err;
  double ex = 0.0, erel = 0.0, ea = 0.0, max_rel = 0.0, v[7];
  long i;
  FILE *fp;
  char line[512];

  ttb_run_defaults(&o);
  o.integ.rtol = 1e-10;
  o.integ.atol = 1e-12;
  o.integ.out_dt = 0.002;
  o.out_dir = TEST_TMP "/out";
  o.log = NULL;
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_OK);
  CHECK_INT(read_csv(TEST_TMP "/out/test_osc.csv", &tab), 0);
  CHECK(strcmp(tab.header, "t [s],x [m],x_rel [m],a [m/s^2]\n") == 0);
  CHECK_INT(tab.nrow, 2501);
  CHECK(tab.v[0][0] == 0.0 && tab.v[tab.nrow - 1][0] == 5.0);
  CHECK_NEAR(tab.v[0][1], x0, 1e-10 * x0); /* %.10g */
  for (i = 0; i < tab.nrow; i++) {
    double t = tab.v[i][0], x, vel, a;
    test_osc_exact(p, x0, 0.0, t, &x, &vel);
    a = p[OSC_F0] * cos(p[OSC_OMEGA_F] * t) - 2.0 * p[OSC_ZETA] * p[OSC_OMEGA] * vel -
        p[OSC_OMEGA] * p[OSC_OMEGA] * x;
    ex = fmax(ex, fabs(tab.v[i][1] - x));
    erel = fmax(erel, fabs(tab.v[i][2] - (x - x0)));
    ea = fmax(ea, fabs(tab.v[i][3] - a));
  }
  for (i = 0; i <= 500000; i++) { /* the continuous peak, on a grid 100 times finer */
    double x, vel;
    test_osc_exact(p, x0, 0.0, 5.0 * i / 500000.0, &x, &vel);
    max_rel = fmax(max_rel, fabs(x - x0));
  }
  CHECK_NEAR(ex, 0.0, 1e-8);
  CHECK_NEAR(erel, 0.0, 1e-8);
  CHECK_NEAR(ea, 0.0, 1e-6);

  fp = fopen(TEST_TMP "/out/test_osc_summary.csv", "r");
  CHECK(fp != NULL);
  if (fp) {
    int found = 0;
    while (fgets(line, sizeof line, fp))
      if (sscanf(line, "x_rel,m,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                 &v[5], &v[6]) == 7)
        found = 1;
    fclose(fp);
    CHECK(found);
    CHECK_NEAR(v[4], max_rel, 1e-8); /* max |x - x0|, the peak refined between samples */
  }
  fp = fopen(TEST_TMP "/out/test_osc.png", "rb");
  CHECK(fp != NULL);
  if (fp) fclose(fp);
}

static void test_overrides_and_rest(void) {
  const char *sets[] = {"omega=3", "T=2"};
  ttb_run_opts o;
  ttb_error err;
  ttb_run_defaults(&o);
  o.sets = sets;
  o.nsets = 2;
  o.integ.method = ttb_rk4;
  o.integ.dt = 0.001;
  o.out_dir = TEST_TMP "/out2";
  o.plot = "x_rel";
  o.log = NULL;
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_OK);
  CHECK_INT(read_csv(TEST_TMP "/out2/test_osc.csv", &tab), 0);
  CHECK_NEAR(tab.v[0][1], 1.0 / 9.0, 1e-10);
  CHECK_INT(tab.nrow, 1001); /* about 1000 intervals by default: every 2nd step */
  CHECK(tab.v[tab.nrow - 1][0] == 2.0);

  o.from_rest = 1;
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_OK);
  CHECK_INT(read_csv(TEST_TMP "/out2/test_osc.csv", &tab), 0);
  CHECK(tab.v[0][1] == 0.0 && tab.v[0][2] == 0.0);
  CHECK_NEAR(tab.v[0][3], 1.0, 1e-10); /* a(0) = F0 */
}

/* a(t) of test_osc from the static equilibrium x0. */
static double osc_acc(const double *p, double x0, double t) {
  double x, v;
  test_osc_exact(p, x0, 0.0, t, &x, &v);
  return p[OSC_F0] * cos(p[OSC_OMEGA_F] * t) - 2.0 * p[OSC_ZETA] * p[OSC_OMEGA] * v -
         p[OSC_OMEGA] * p[OSC_OMEGA] * x;
}

static void test_comfort(void) {
  const double *p = test_osc_model.param_defaults;
  const double x0 = p[OSC_F0] / (p[OSC_OMEGA] * p[OSC_OMEGA]), dt = 0.002;
  const long n = 2501; /* 0 to 5 s */
  double *a = malloc(sizeof(double) * (size_t)n), peak = 0.0, wz, b, t_b, wz_run;
  char line[512], level[64], grade[64];
  ttb_run_opts o;
  ttb_error err;
  FILE *fp;
  long i;
  int found = 0;
  for (i = 0; i < n; i++) a[i] = osc_acc(p, x0, (double)i * dt);
  for (i = 0; i <= 500000; i++) peak = fmax(peak, fabs(osc_acc(p, x0, 5.0 * i / 500000.0)));
  CHECK_INT(ttb_sperling_index(a, n, dt, &wz, &err), TTB_OK);
  ttb_run_defaults(&o);
  o.integ.rtol = 1e-10;
  o.integ.atol = 1e-12;
  o.integ.out_dt = dt;
  o.out_dir = TEST_TMP "/comfort";
  o.comfort = "a";
  o.no_plot = 1;
  o.log = NULL;
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_OK);
  fp = fopen(TEST_TMP "/comfort/test_osc_comfort.csv", "r");
  CHECK(fp != NULL);
  if (fp) {
    CHECK(fgets(line, sizeof line, fp) != NULL);
    CHECK(strcmp(line, "output,max_abs [m/s^2],t_max_abs [s],en1990_level,sperling_wz,"
                       "sperling_grade\n") == 0);
    if (fgets(line, sizeof line, fp) &&
        sscanf(line, "a,%lf,%lf,%63[^,],%lf,%63[^\n]", &b, &t_b, level, &wz_run, grade) == 5)
      found = 1;
    fclose(fp);
  }
  CHECK(found);
  if (found) {
    CHECK_NEAR(b, peak, 1e-6 * peak);
    CHECK(strcmp(level, ttb_en_comfort_level(peak)) == 0);
    CHECK_NEAR(wz_run, wz, 1e-6 * wz);
    CHECK(strcmp(grade, ttb_sperling_grade(wz)) == 0);
  }
  o.comfort = NULL; /* a run without --comfort removes the older table */
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_OK);
  CHECK(access(TEST_TMP "/comfort/test_osc_comfort.csv", F_OK) != 0);
  o.comfort = "x"; /* not an acceleration: refused before anything is written */
  o.out_dir = TEST_TMP "/comfort2";
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "x is in m");
  CHECK(access(TEST_TMP "/comfort2", F_OK) != 0);
  free(a);
}

static void test_errors(void) {
  const char *bad_mass[] = {"m2=-1"};
  const char *unknown[] = {"omgea=1"};
  ttb_run_opts o;
  ttb_error err;
  ttb_run_defaults(&o);
  o.out_dir = TEST_TMP "/out3";
  o.log = NULL;
  CHECK_INT(ttb_run(&test_chain_model, &o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "--t-end");
  o.t_end = 1.0;
  o.sets = bad_mass;
  o.nsets = 1;
  CHECK_INT(ttb_run(&test_chain_model, &o, &err), TTB_EMODEL);
  CHECK_CONTAINS(err.msg, "precompute");
  CHECK_CONTAINS(err.msg, "mass matrix not positive definite at coordinate y_lower");
  o.sets = unknown;
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "did you mean 'omega'");
  o.nsets = 0;
  o.plot = "x,xrel";
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "no output 'xrel'; did you mean 'x_rel'");
  o.plot = NULL;
  o.integ.method = ttb_rk4;
  CHECK_INT(ttb_run(&test_osc_model, &o, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "--dt");
  CHECK(fopen(TEST_TMP "/out3/test_osc.csv", "r") == NULL); /* nothing written */
}

int main(void) {
  CHECK_INT(system("rm -rf '" TEST_TMP "'"), 0);
  test_run_osc();
  test_overrides_and_rest();
  test_comfort();
  test_errors();
  return test_report("test_run");
}
