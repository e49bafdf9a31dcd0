/*
 * test_trends: the trends the paper reports (Eroglu, Koc, Esen 2023,
 * Sections 4.2-4.3, Figs. 4, 5, 8; Table 5) with the reconstructed parameters.
 *
 * Reference: the paper's qualitative findings, each measured here on ttbi
 * (Hertz contact, smooth rails) crossings with RK4 dt = 1e-4 s over the
 * whole record x_1 = 0 .. 2 L:
 * 1. the car-body displacement max_t |car_disp| and the car acceleration RMS
 *    fall as H_m rises 0 -> 10 -> 30, at v = 0.25 v_cr and v = v_cr
 *    (v_cr = 72.32 m/s);
 * 2. the right beam's DAF = max_t |daf_signed_right| exceeds 1 at v = v_cr
 *    without field (paper: 1.32) and falls below 1 at H_m = 30 (paper: 0.72);
 * 3. the bridge frequencies and critical speeds (reports) rise with H_m;
 * 4. the numbers are converged in the step: dt = 5e-5 s changes the DAF and
 *    the RMS at v = v_cr, H_m = 0 by less than 1e-4 relative.
 * The paper's RMS values (H_m = 0 / 30: 0.0409 / 0.0375 m/s^2 at 0.25 v_cr,
 * 0.328 / 0.231 at v_cr) are printed next to ours, not checked: its
 * parameter tables are lost and ours are a reconstruction.
 */
#include <math.h>
#include <stdio.h>

#include "paper_util.h"
#include "simulate.h"
#include "test_util.h"
#include "ttbi.h"

static const ttb_model *m = &ttbi_model;

typedef struct trend {
  double car_max, acc_rms, daf;
} trend;

static trend crossing(double v, double H_m, double dt) {
  double p[ttbi_NP];
  paper_run r;
  trend out = {0, 0, 0};
  paper_defaults(m, p);
  paper_set(m, p, "v", v);
  paper_set(m, p, "H_m", H_m);
  CHECK_INT(paper_run_rk4(m, p, 2 * p[param_index(m, "L")] / v, dt, &r), TTB_OK);
  out.car_max = paper_max_abs(&r, output_index(m, "car_disp"));
  out.acc_rms = paper_rms(&r, output_index(m, "car_acc"));
  out.daf = paper_max_abs(&r, output_index(m, "daf_signed_right"));
  paper_run_free(&r);
  return out;
}

int main(void) {
  static const double MU[2] = {0.25, 1.0}, H[3] = {0, 10, 30};
  static const double PAPER_RMS[2][3] = {{0.0409, NAN, 0.0375}, {0.328, NAN, 0.231}};
  const double v_cr = 72.32;
  trend tr[2][3];
  int i, h;
  for (i = 0; i < 2; ++i)
    for (h = 0; h < 3; ++h) {
      char paper[32] = "";
      tr[i][h] = crossing(MU[i] * v_cr, H[h], 1e-4);
      if (!isnan(PAPER_RMS[i][h])) snprintf(paper, sizeof paper, " (paper %.4f)", PAPER_RMS[i][h]);
      printf("v = %.2f v_cr, H_m = %2g: car max |disp| %.5e m, car acc RMS %.5f m/s^2%s, "
             "DAF right %.4f\n",
             MU[i], H[h], tr[i][h].car_max, tr[i][h].acc_rms, paper, tr[i][h].daf);
    }
  for (i = 0; i < 2; ++i)
    for (h = 0; h + 1 < 3; ++h) {
      CHECK(tr[i][h + 1].car_max < tr[i][h].car_max);
      CHECK(tr[i][h + 1].acc_rms < tr[i][h].acc_rms);
    }
  CHECK(tr[1][0].daf > 1);
  CHECK(tr[1][2].daf < 1);
  {
    double r0[64], r1[64], p[ttbi_NP];
    int k;
    paper_defaults(m, p);
    CHECK_INT(m->reports(p, r0), 0);
    paper_set(m, p, "H_m", 30);
    CHECK_INT(m->reports(p, r1), 0);
    for (k = 0; k < m->nreport; ++k) CHECK(r1[k] > r0[k]);
  }
  {
    trend fine = crossing(v_cr, 0, 5e-5);
    printf("v = v_cr, H_m = 0 at dt = 5e-5 s: DAF %.6f (dt 1e-4: %.6f), RMS %.6f (%.6f)\n",
           fine.daf, tr[1][0].daf, fine.acc_rms, tr[1][0].acc_rms);
    CHECK_NEAR(fine.daf, tr[1][0].daf, 1e-4 * fine.daf);
    CHECK_NEAR(fine.acc_rms, tr[1][0].acc_rms, 1e-4 * fine.acc_rms);
  }
  return test_report("paper_trends");
}
