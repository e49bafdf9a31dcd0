/*
 * ttb_sweep_plot.h: a sweep's statistics against its first axis, one curve
 * per combination of the other axes' values (ttb_figure.h): as panels a
 * study lays out in its own figures, or one PNG per statistic.
 */
#ifndef TTB_SWEEP_PLOT_H
#define TTB_SWEEP_PLOT_H

#include <stdio.h>

#include "ttb_figure.h"
#include "ttb_sweep.h"

#define TTB_SWEEP_LABEL 640

typedef struct ttb_sweep_panel {
  ttb_panel panel;  /* title: the statistic; x: the first axis (its factor for a report) */
  ttb_curve *curves;
  double *xy;       /* the curves' points */
  char (*labels)[TTB_SWEEP_LABEL];
  char title[TTB_SWEEP_LABEL], xlabel[TTB_SWEEP_LABEL], ylabel[TTB_SWEEP_LABEL];
} ttb_sweep_panel;

/* The panel of statistic k of results (npoints x nstats, as ttb_sweep_run
   fills it); s has at least one axis. Release with ttb_sweep_panel_free. */
int ttb_sweep_panel_make(const ttb_sweep *s, const double *results, int k, ttb_sweep_panel *p,
                         ttb_error *err);
void ttb_sweep_panel_free(ttb_sweep_panel *p);

/* The x label of axis x: "v / vcr_R2" (a report's factor), "H_m [1]". */
const char *ttb_sweep_axis_label(const ttb_sweep *s, const ttb_sweep_axis *x, char *buf,
                                 size_t size);

/* The PNG of a statistic: DIR/NAME_KIND_PART.png, PART the statistic
   "daf:max_abs@x1_over_L" as daf_max_abs_at_x1_over_L (KIND: "sweep",
   "montecarlo"). */
void ttb_sweep_png_path(const char *dir, const char *name, const char *kind, const char *stat,
                        char *buf, size_t size);

/* Writes panel as the PNG path (ttb_figure), "wrote PATH" on log; without
   gnuplot a warning on log, *none = 1 and 0. */
int ttb_sweep_figure(const char *path, const ttb_panel *panel, FILE *log, int *none,
                     ttb_error *err);

/* dir/<name>_sweep_<statistic>.png for every statistic ("car_disp:max_abs"
   as car_disp_max_abs, "@" as _at_), each path on log. Without gnuplot, a
   warning on log and 0. */
int ttb_sweep_plot(const ttb_sweep *s, const double *results, const char *dir,
                   const char *name, FILE *log, ttb_error *err);

#endif
