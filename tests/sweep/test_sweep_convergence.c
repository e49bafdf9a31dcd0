/*
 * test_sweep_convergence: the step control of the paper's Figs. 9-11 sweep
 * (studies/paper/ttbi_speed.c: dopri5 at TTBI_SPEED_RTOL, TTBI_SPEED_ATOL) is
 * converged: on a subset of its grid (the slowest crossing, the two peaks
 * the paper quotes, and the fast end where the car body's acceleration peak
 * is hardest to resolve; all five H_m) every statistic is within 0.1 % of its
 * value at a hundredth of the tolerances and twice the samples (half the
 * largest spacing). benchmarks/bench_sweep.c checks the whole grid.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "test_util.h"
#include "ttb_sweep_run.h"
#include "ttbi_speed.h"

#define MU "0.05,0.79,1.27,2.65,2.9"
#define NPOINTS (5 * 5)

int main(void) {
  static double coarse[NPOINTS * TTBI_SPEED_NSTAT], fine[NPOINTS * TTBI_SPEED_NSTAT];
  ttb_sweep s;
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  ttb_error err;
  double worst[TTBI_SPEED_NSTAT] = {0};
  long i;
  int k;
  ttb_sweep_run_defaults(&o);
  CHECK_INT(ttbi_speed_define(&s, MU, TTBI_SPEED_RTOL, TTBI_SPEED_ATOL, TTBI_SPEED_SAMPLES, &err),
            TTB_OK);
  CHECK_INT(s.npoints, NPOINTS);
  CHECK_INT(ttb_sweep_run(&s, &o, coarse, &rep, &err), TTB_OK);
  ttb_sweep_free(&s);
  CHECK_INT(ttbi_speed_define(&s, MU, TTBI_SPEED_RTOL / 100, TTBI_SPEED_ATOL / 100,
                              2 * TTBI_SPEED_SAMPLES, &err),
            TTB_OK);
  CHECK_INT(ttb_sweep_run(&s, &o, fine, &rep, &err), TTB_OK);
  for (i = 0; i < NPOINTS; i++)
    for (k = 0; k < TTBI_SPEED_NSTAT; k++) {
      double a = coarse[i * TTBI_SPEED_NSTAT + k], b = fine[i * TTBI_SPEED_NSTAT + k];
      char label[256];
      if (!(fabs(a - b) <= 1e-3 * fabs(b)))
        printf("%s, %s: %.10g, at a hundredth of the tolerances, twice the samples %.10g\n",
               ttb_sweep_label(&s, i, 0, label, sizeof label), s.stats[k].name, a, b);
      CHECK_NEAR(a, b, 1e-3 * fabs(b));
      worst[k] = fmax(worst[k], fabs(a - b) / fabs(b));
    }
  for (k = 0; k < TTBI_SPEED_NSTAT; k++)
    printf("%-26s largest relative change %.2e\n", s.stats[k].name, worst[k]);
  ttb_sweep_free(&s);
  return test_report("sweep_convergence");
}
