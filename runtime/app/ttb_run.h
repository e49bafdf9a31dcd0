/*
 * ttb_run.h: the "run" job: parameters, precompute, initial state,
 * integration, and the CSV, summary and plot of the outputs.
 */
#ifndef TTB_RUN_H
#define TTB_RUN_H

#include <stdio.h>

#include "ttb_integrate.h"
#include "ttb_model.h"
#include "ttb_status.h"

typedef struct ttb_run_opts {
  const char *const *sets;  /* nsets overrides "name=value" */
  int nsets;
  const char *const *inputs; /* ninputs profiles "NAME=FILE" (ttb_profile.h) */
  int ninputs;
  const char *const *modes; /* nmodes bridges "NAME=MODES.csv,SHAPES.csv" (ttb_bridge_modes.h) */
  int nmodes;
  ttb_integrate_opts integ; /* method, steps, tolerances, output interval; with
                               out_dt = out_every = 0 about 1000 output intervals */
  double t_end;             /* 0: the model's duration(p) */
  const char *out_dir;      /* created if missing */
  int from_rest;            /* start from x = 0 instead of the static equilibrium */
  int quasi_static;         /* no integration: the static equilibrium at every output
                               time (the loads where they are then; no inertia, no
                               damping, no speed effects), e.g. the divisor of a DAF */
  const char *plot;         /* comma-separated outputs to plot; NULL: all */
  int no_plot;              /* write no plot (and remove an older one) */
  const char *comfort;      /* comma-separated car-body accelerations [m/s^2] whose
                               comfort to judge (ttb_comfort.h); NULL: none */
  FILE *log;                /* progress and the summary table; NULL: quiet */
} ttb_run_opts;

/* Defaults: ttb_integrate_defaults, out_dir "out", log stdout. */
void ttb_run_defaults(ttb_run_opts *o);

/*
 * Runs m from t = 0 and writes <out_dir>/<name>.csv, <name>_summary.csv,
 * <name>.png (a missing gnuplot is a warning on log, not a failure) and, with
 * comfort, <name>_comfort.csv (an older one is removed without). Outputs
 * flagged output_relative are recorded as the change from their value at t = 0.
 * Each input profile must cover the positions the model reads it at from
 * t = 0 to the end (ttb_instance_check_inputs). The crossing itself, its end
 * time and its checks are ttb_simulate's (ttb_simulate.h). With quasi_static the
 * outputs are those of x = [q_s(t), 0], q'' = 0, q_s(t) the static
 * equilibrium g(t, q_s) = 0 at each output time (Newton from the last one).
 */
int ttb_run(const ttb_model *m, const ttb_run_opts *o, ttb_error *err);

#endif
