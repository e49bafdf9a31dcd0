/*
 * ttb_sweep_montecarlo.h: a sweep with a seed axis (random rails, ttb_sweep.h)
 * read as a Monte Carlo. Each combination of the other axes' values is a
 * group; for each group and statistic, over its n seeds (ttb_sample.h):
 *   mean, standard deviation (n - 1 in the denominator), and the 95 %
 *   quantile (linear between order statistics, Hyndman and Fan's type 7),
 * of the values as the sweep's file holds them (%.10g), so that a resumed
 * sweep, or one on other threads or ranks, gives the same figures.
 *
 *   OUT/<name>_montecarlo.csv   the sweep's '#' lines, one on the Monte Carlo,
 *     then per group the other axes' columns, "seeds [1]", and per statistic
 *     "<stat>:mean", "<stat>:std", "<stat>:q95" with its unit:
 *       H_m [1],seeds [1],car_acc:rms:mean [m/s^2],car_acc:rms:std [m/s^2],...
 *   OUT/<name>_montecarlo_<stat>.png   against the first other axis with more
 *     than one value: the mean (solid), mean - std and mean + std (dashed) and
 *     the 95 % quantile (marks), a colour per combination of the remaining
 *     axes; without such an axis, the histogram of each group's values with
 *     its mean, mean +- std and quantile drawn as vertical lines.
 */
#ifndef TTB_SWEEP_MONTECARLO_H
#define TTB_SWEEP_MONTECARLO_H

#include <stdio.h>

#include "ttb_sweep.h"

#define TTB_MONTECARLO_P 0.95 /* the quantile reported */

typedef struct ttb_montecarlo {
  long ngroups, nseeds;
  int nstats;
  double *mean, *sd, *q95; /* [g nstats + k] */
  double *values;          /* [(g nstats + k) nseeds + j]: sorted ascending */
} ttb_montecarlo;

/* The Monte Carlo of results (npoints x nstats, as ttb_sweep_run fills
   them) over s's seed axis (which it must have). */
int ttb_montecarlo_compute(const ttb_sweep *s, const double *results, ttb_montecarlo *mc,
                           ttb_error *err);
void ttb_montecarlo_free(ttb_montecarlo *mc);

/* The point of seed j (its index on the seed axis) of group g. */
long ttb_montecarlo_point(const ttb_sweep *s, long g, long j);

/* The CSV at path, atomically. */
int ttb_montecarlo_write(const ttb_sweep *s, const ttb_montecarlo *mc, const char *path,
                         ttb_error *err);

/* dir/<name>_montecarlo_<stat>.png for every statistic, each path on log;
   without gnuplot a warning on log and 0. */
int ttb_montecarlo_plot(const ttb_sweep *s, const ttb_montecarlo *mc, const char *dir,
                        const char *name, FILE *log, ttb_error *err);

/* A table of the groups (at most `max` of them, then a count) on fp. */
void ttb_montecarlo_print(const ttb_sweep *s, const ttb_montecarlo *mc, long max, FILE *fp);

#endif
