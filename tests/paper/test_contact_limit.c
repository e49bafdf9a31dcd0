/*
 * test_contact_limit: the Hertz variant (ttbi) tends to the rigid-contact
 * variant (ttbi_rigid) as the contact stiffness k_H grows.
 *
 * Reference: ttbi_rigid, a separate model (the wheels follow the rails; its
 * own equations are checked against a hand projection in test_rhs). For a
 * smooth crossing the Hertz springs add a compliance P / k_H in series with
 * the track, so the car displacement and bridge midspan histories (both
 * relative to their own initial equilibrium) must differ from the rigid ones
 * by O(1 / k_H): with k_H = 1.3e8, 1.3e9, 1.3e10 N/m each tenfold step must
 * cut the difference by a factor 7..13. The car acceleration differs more,
 * O(k_H^-1/2): a wheel entering the span meets a kink in the deflected rail,
 * a velocity jump for a rigid wheel and a contact oscillation of frequency
 * ~ sqrt(k_H / m) for a Hertz one; printed, not checked. RK4 dt = 1e-4 s,
 * v = 0.25 v_cr = 18.08 m/s, the whole run (x_1 = 0 .. 2 L).
 */
#include <math.h>
#include <stdio.h>

#include "paper_util.h"
#include "simulate.h"
#include "test_util.h"
#include "ttbi.h"
#include "ttbi_rigid.h"

int main(void) {
  static const char *const OUT[3] = {"car_disp", "midspan_right", "car_acc"};
  const double v = 0.25 * 72.32, dt = 1e-4;
  double p[ttbi_NP], pr[ttbi_rigid_NP], diff[3][3], peak[3], t_end;
  paper_run rigid, hertz;
  int j, o;
  paper_defaults(&ttbi_rigid_model, pr);
  paper_set(&ttbi_rigid_model, pr, "v", v);
  t_end = 2 * pr[param_index(&ttbi_rigid_model, "L")] / v;
  CHECK_INT(paper_run_rk4(&ttbi_rigid_model, pr, t_end, dt, &rigid), TTB_OK);
  for (o = 0; o < 3; ++o) peak[o] = paper_max_abs(&rigid, output_index(&ttbi_rigid_model, OUT[o]));
  for (j = 0; j < 3; ++j) {
    double k_H = 1.3e8 * pow(10, j);
    paper_defaults(&ttbi_model, p);
    paper_set(&ttbi_model, p, "v", v);
    paper_set(&ttbi_model, p, "k_H", k_H);
    CHECK_INT(paper_run_rk4(&ttbi_model, p, t_end, dt, &hertz), TTB_OK);
    CHECK_INT(hertz.n, rigid.n);
    printf("k_H %.1e N/m: max |Hertz - rigid| / max |rigid|:", k_H);
    for (o = 0; o < 3; ++o) {
      /* the output lists of the two variants are the same */
      diff[j][o] = paper_max_diff(&hertz, &rigid, output_index(&ttbi_model, OUT[o])) / peak[o];
      printf(" %s %.3e", OUT[o], diff[j][o]);
    }
    printf("\n");
    paper_run_free(&hertz);
  }
  for (o = 0; o < 2; ++o) {
    CHECK(peak[o] > 1e-3);
    for (j = 0; j + 1 < 3; ++j) CHECK_BETWEEN(diff[j][o] / diff[j + 1][o], 7, 13);
    CHECK(diff[2][o] < 1e-5);
  }
  printf("difference ratios per tenfold k_H: car_disp %.2f, %.2f; midspan %.2f, %.2f; "
         "car_acc %.2f, %.2f\n", diff[0][0] / diff[1][0], diff[1][0] / diff[2][0],
         diff[0][1] / diff[1][1], diff[1][1] / diff[2][1], diff[0][2] / diff[1][2],
         diff[1][2] / diff[2][2]);
  paper_run_free(&rigid);
  return test_report("paper_contact_limit");
}
