/*
 * ttb_fit_problem.h: a fit description checked against its model and its
 * data read: the fitted parameters, the runs (one per distinct set of
 * overrides) and the observations, each a data value and the model quantity
 * it is compared with. Everything a user can get wrong is found here, before
 * any integration.
 *
 * The optimiser's variables theta are p_k, or log p_k for parameters fitted in
 * log space. Residual i is weight_i (model_i(theta) - value_i).
 */
#ifndef TTB_FIT_PROBLEM_H
#define TTB_FIT_PROBLEM_H

#include "ttb_fit_file.h"
#include "ttb_integrate.h"
#include "ttb_model.h"
#include "ttb_profile.h"

typedef enum ttb_fit_stat {
  TTB_STAT_SAMPLE = 0, /* the output at a time of a record */
  TTB_STAT_AT,         /* the output at a given time */
  TTB_STAT_MAX_ABS,    /* max |output| over the run's feature grid */
  TTB_STAT_MAX,
  TTB_STAT_MIN,
  TTB_STAT_RMS         /* sqrt(1/T int output^2 dt), trapezoidal on the grid */
} ttb_fit_stat;

typedef struct ttb_fit_param {
  const char *name;
  int index, col; /* model parameter, column of jac_p */
  double start, lower, upper;
  int log;
} ttb_fit_param;

typedef struct ttb_fit_obs {
  int run, output, dataset;
  ttb_fit_stat stat;
  long it;        /* sample, at: the index of its time in the run's times */
  double value, weight;
  long line;      /* its line in the data set's file */
} ttb_fit_obs;

typedef struct ttb_fit_run {
  double *p;            /* np: defaults, fixed overrides, the run's own */
  char *key, *label;    /* its overrides and rails, exact and for people ("v=5, H_m=30") */
  ttb_rails *rails;     /* its random rails (its data set's irregularity), or NULL */
  char *rails_where;    /* "fit.lua:12:", where they are given */
  double rails_from, rails_length; /* their range, what the run reads at the start values */
  double t_end;
  long nt;              /* output times, t[0] = 0, increasing */
  double *t;
  unsigned char *grid;  /* grid[i]: t[i] belongs to the feature grid */
  double out_dt;        /* > 0: all t on a grid of out_dt (one integration);
                           0: integrated from one output time to the next */
} ttb_fit_run;

typedef struct ttb_fit_dataset {
  char *file, *label; /* label: "file (output)" or "file (features)" */
  int features;
  int relative;       /* features: residuals relative to each value */
  int output;         /* time history: the output matched */
} ttb_fit_dataset;

typedef struct ttb_fit_profile { /* an input of every run */
  const char *input;              /* the model's name of it */
  ttb_profile_data d;
} ttb_fit_profile;

typedef struct ttb_fit_problem {
  const ttb_model *m;
  ttb_fit_profile *profiles;
  int nprofiles;
  char inputs_where[TTB_WHERE_MAX]; /* "fit.lua:3:", where input { } gives them */
  int nf;
  ttb_fit_param *par;
  int nruns;
  ttb_fit_run *runs;
  long nobs;
  ttb_fit_obs *obs;
  int ndata;
  ttb_fit_dataset *data;
  ttb_integrate_opts integ;
  int from_rest, threads, max_iterations;
  ttb_fit_loss loss;
  double loss_scale, tolerance;
} ttb_fit_problem;

/* Checks spec against m (parameter, output, input and column names; fitted
   parameters must be marked fit = true), reads the data sets and the input
   profiles, and checks that the profiles cover every run at the start values.
   Errors name the fit file line, or the data file, line and column. */
int ttb_fit_problem_build(const ttb_model *m, const ttb_fit_spec *spec, ttb_fit_problem *pb,
                          ttb_error *err);
void ttb_fit_problem_free(ttb_fit_problem *pb);

/* Attaches the problem's input profiles, and run r's rails, to in. */
int ttb_fit_problem_attach(const ttb_fit_problem *pb, int r, ttb_instance *in, ttb_error *err);

/* The coverage check of ttb_fit_problem_build at theta, the result of a fit
   (a fitted speed or length moves what a run reads): TTB_EINVAL naming the
   run, the input and the positions beyond its data. */
int ttb_fit_problem_check_result(const ttb_fit_problem *pb, const double *theta,
                                 ttb_error *err);

/* theta of the start values; bounds of theta (+-HUGE_VAL when none). */
void ttb_fit_theta_start(const ttb_fit_problem *pb, double *theta);
void ttb_fit_theta_bounds(const ttb_fit_problem *pb, double *lower, double *upper);
/* Parameter value of variable k: exp(theta_k) in log space, else theta_k. */
double ttb_fit_param_value(const ttb_fit_problem *pb, int k, double theta_k);

const char *ttb_fit_stat_name(ttb_fit_stat s);

#endif
