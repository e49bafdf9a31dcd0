/*
 * bench_sweep: the paper's Figs. 9-11 sweep (studies/paper/ttbi_speed.c: 1480
 * crossings of the 112-state model ttbi, mu = 0.05 .. 3 step 0.01 x H_m = 0,
 * 5, 10, 20, 30) through the sweep engine of `ttb sweep`. Prints figures,
 * asserts nothing (the speed goal lives here, not in a test):
 *   1. the whole grid at the study's settings on every core: wall and CPU
 *      time (goal: under 5 s wall on 2 cores);
 *   2. the cost of one crossing against mu, on one thread (a crossing at
 *      mu = 0.05 is 60 times longer than one at mu = 3);
 *   3. convergence: the whole grid again at a hundredth of the tolerances and
 *      twice the samples, and the largest relative change of each statistic
 *      (goal: below 0.1 % everywhere).
 *   bench_sweep [threads]      (default: every core)
 * The MPI comparison is benchmarks/bench_sweep_mpi.sh.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>

#include "ttb_parallel.h"
#include "ttb_sweep_run.h"
#include "ttbi_speed.h"

static double cpu_seconds(void) {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec +
         (double)u.ru_stime.tv_sec + 1e-6 * (double)u.ru_stime.tv_usec;
}

/* The grid at (rtol, atol, samples) on `threads` threads into results. */
static int run_grid(double rtol, double atol, long samples, int threads, double *results,
                    ttb_sweep *s, ttb_error *err) {
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  double c0 = cpu_seconds();
  int rc;
  if ((rc = ttbi_speed_define(s, NULL, rtol, atol, samples, err))) return rc;
  ttb_sweep_run_defaults(&o);
  o.threads = threads;
  if ((rc = ttb_sweep_run(s, &o, results, &rep, err))) return rc;
  printf("  rtol %g, atol %g, %ld samples: %ld crossings in %.2f s wall, %.2f s CPU on %d "
         "threads (%.0f crossings/s)\n", rtol, atol, samples, s->npoints, rep.seconds,
         cpu_seconds() - c0, rep.threads, (double)s->npoints / rep.seconds);
  return 0;
}

/* The cost of single crossings against mu (one thread, H_m = 0 and 30). */
static int per_point(ttb_error *err) {
  static const char *const mu = "0.05,0.1,0.2,0.3,0.5,0.79,1,1.5,2,3";
  ttb_sweep s;
  ttb_instance *in;
  double stats[TTBI_SPEED_NSTAT];
  long i;
  int rc;
  if ((rc = ttbi_speed_define(&s, mu, TTBI_SPEED_RTOL, TTBI_SPEED_ATOL, TTBI_SPEED_SAMPLES, err)))
    return rc;
  if (!(in = ttb_instance_new(s.m, err))) return TTB_ENOMEM;
  printf("\n2. one crossing against mu (one thread; the crossing lasts 2 L / v):\n"
         "  %6s %5s %10s %12s\n", "mu", "H_m", "t_end [s]", "wall [ms]");
  for (i = 0; i < s.npoints && rc == 0; i++) {
    long h = ttb_sweep_index(&s, i, 1);
    double t0, best = HUGE_VAL;
    int rep;
    if (h != 0 && h != 4) continue;
    for (rep = 0; rep < 3 && rc == 0; rep++) {
      t0 = ttb_now();
      rc = ttb_sweep_point(&s, in, i, stats, err);
      best = fmin(best, ttb_now() - t0);
    }
    printf("  %6g %5g %10.3f %12.2f\n", s.axes[0].factors[ttb_sweep_index(&s, i, 0)],
           s.axes[1].factors[h], in->t_end, 1e3 * best);
  }
  ttb_instance_free(in);
  ttb_sweep_free(&s);
  return rc;
}

int main(int argc, char **argv) {
  int threads = argc > 1 ? atoi(argv[1]) : 0, k, rc;
  ttb_sweep coarse, fine;
  ttb_error err;
  double *a = malloc(sizeof(double) * 1480 * TTBI_SPEED_NSTAT);
  double *b = malloc(sizeof(double) * 1480 * TTBI_SPEED_NSTAT);
  long i;
  if (!a || !b) return 1;
  printf("bench_sweep: Figs. 9-11 of ttbi (1480 crossings), %d cores\n\n1. the grid:\n",
         ttb_cores());
  rc = run_grid(TTBI_SPEED_RTOL, TTBI_SPEED_ATOL, TTBI_SPEED_SAMPLES, threads, a, &coarse, &err);
  if (rc == 0) rc = per_point(&err);
  if (rc == 0) {
    printf("\n3. convergence: the grid at a hundredth of the tolerances, twice the samples:\n");
    rc = run_grid(TTBI_SPEED_RTOL / 100, TTBI_SPEED_ATOL / 100, 2 * TTBI_SPEED_SAMPLES, threads,
                  b, &fine, &err);
  }
  for (k = 0; rc == 0 && k < TTBI_SPEED_NSTAT; k++) {
    double worst = 0.0;
    long at = 0;
    char label[256];
    for (i = 0; i < coarse.npoints; i++) {
      double x = a[i * TTBI_SPEED_NSTAT + k], y = b[i * TTBI_SPEED_NSTAT + k];
      if (fabs(x - y) / fabs(y) > worst) worst = fabs(x - y) / fabs(y), at = i;
    }
    printf("  %-26s largest relative change %.2e (%s)\n", coarse.stats[k].name, worst,
           ttb_sweep_label(&coarse, at, 0, label, sizeof label));
  }
  if (rc) fprintf(stderr, "bench_sweep: %s\n", err.msg);
  if (rc == 0) ttb_sweep_free(&coarse), ttb_sweep_free(&fine);
  free(a);
  free(b);
  return rc ? 1 : 0;
}
