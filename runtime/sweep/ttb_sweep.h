/*
 * ttb_sweep.h: a parameter study: one run of a model at every point of a
 * grid, and statistics of its outputs over each run. Shared by `ttb sweep`
 * and the studies (studies/paper/ttbi_speed.c); how the points are spread over
 * threads and MPI ranks, and the result file, are ttb_sweep_run.h's.
 *
 * The grid is the product of its axes, each a parameter and its values:
 *   "v=0.05:3:0.01"       a range a:b:step, a <= b, step > 0 (a, a + step, ... <= b;
 *                         decimal values are exact: 0.79 is the number 0.79)
 *   "H_m=0,5,10,20,30"    a list
 *   "v=0.05:3:0.01*vcr_R2" either, times a report of the model (report() in
 *                         the model file), evaluated once, at the base parameters
 *                         (the defaults and --set), not at each point: the axis
 *                         is then the factor, mu = v / vcr_R2, the same speed on
 *                         every curve however the other parameters move the report.
 * Point i has axis indices j_0 = i mod n_0, j_1 = (i / n_0) mod n_1, ...: the
 * first axis varies fastest, so each curve against it is a block of rows.
 *
 * A statistic is "OUTPUT:STAT" over the whole run, sampled at the
 * integrator's output times (every step, with dense outputs between steps
 * when they are further apart than a given fraction of the run: for a
 * crossing, a spatial resolution), its extremes refined between samples
 * (ttb_summary.h): STAT max_abs, max, min,
 * rms (sqrt(1/T int y^2 dt), trapezoidal), or the time of an extreme,
 * t_max_abs, t_max, t_min, or sperling, Sperling's ride index Wz of an
 * acceleration [m/s^2] (its samples interpolated to a uniform grid of as many
 * points, ttb_sperling.h); "OUTPUT:STAT@POS" (STAT max_abs, max or min) is
 * the value of output POS when OUTPUT reaches it, e.g. the position
 * x1_over_L of the peak. Outputs flagged relative count from their value at
 * t = 0, as in `ttb run`.
 *
 * Each run starts from the static equilibrium at t = 0 and ends at the
 * model's duration at that point (or a fixed end time); its integrator
 * chooses its own steps (dopri5, tolerances) or takes a fixed one (rk4).
 *
 * Inputs (functions of position, ttb_profile.h) come from files, the same at
 * every point (ttb_sweep_input), and/or as random rails (ttb_rails.h) made
 * for each point from its seed (ttb_sweep_irregularity): with rails the axis
 * "seed=..." (whole numbers, 0 to 2^53) is the seed axis, not a parameter;
 * without one every point takes the rails' own seed. The rails of a seed are
 * the same at every point (one range for the sweep, ttb_sweep_prepare), so
 * that the points of one seed cross one track. Each point's profiles must
 * cover its run (ttb_instance_check_inputs, before its equilibrium).
 */
#ifndef TTB_SWEEP_H
#define TTB_SWEEP_H

#include "ttb_instance.h"
#include "ttb_integrate.h"
#include "ttb_model.h"
#include "ttb_number.h"
#include "ttb_profile.h"
#include "ttb_rails.h"
#include "ttb_status.h"

#define TTB_SWEEP_MAX_AXES 8
#define TTB_SWEEP_MAX_POINTS 1000000L /* more is refused outright */
#define TTB_SWEEP_TEXT 512             /* an axis or statistic as text */
#define TTB_SWEEP_SEED (-1)            /* ttb_sweep_axis.param of the seed axis */
#define TTB_SWEEP_MAX_SEED 9007199254740992.0 /* 2^53: seeds are exact doubles */

typedef enum ttb_sweep_kind {
  TTB_SWEEP_MAX_ABS = 0,
  TTB_SWEEP_MAX,
  TTB_SWEEP_MIN,
  TTB_SWEEP_RMS,
  TTB_SWEEP_T_MAX_ABS,
  TTB_SWEEP_T_MAX,
  TTB_SWEEP_T_MIN,
  TTB_SWEEP_SPERLING, /* Sperling's ride index Wz of an acceleration (ttb_sperling.h) */
  TTB_SWEEP_NKINDS
} ttb_sweep_kind;

typedef struct ttb_sweep_axis {
  int param;       /* index of the parameter, or TTB_SWEEP_SEED (the rails' seed) */
  const char *name, *unit; /* the parameter's, or "seed" and "1" */
  long n;          /* number of values */
  double *factors; /* n values as written */
  double scale;    /* the report's value at the base parameters, or 1 */
  int report;      /* index of the report, or -1: the parameter is factor * scale */
  char *text;      /* canonical, every value: "v=0.05:3:0.01*vcr_R2", "H_m=0,5,10" */
} ttb_sweep_axis;

typedef struct ttb_sweep_stat {
  int output;     /* the model output measured */
  ttb_sweep_kind kind;
  int at;         /* -1, or the output read at the extreme (OUTPUT:STAT@POS) */
  int col, at_col; /* their columns among the recorded outputs */
  char name[TTB_SWEEP_TEXT]; /* "car_disp:max_abs", "daf:max_abs@x1_over_L" */
  const char *unit;
} ttb_sweep_stat;

typedef struct ttb_sweep_profile { /* a profile from a file, for every point */
  char *name;           /* the model's input */
  ttb_profile_data d;   /* its samples, file and lines */
  char hash[17];        /* of the positions and values (resume compares it) */
} ttb_sweep_profile;

typedef struct ttb_sweep {
  const ttb_model *m;
  double *base;   /* np parameters: the defaults and the overrides */
  ttb_integrate_opts integ; /* out_dt = out_every = 0: statistics over every step */
  double t_end;   /* > 0: every run ends here; 0: the model's duration at the point */
  long samples;   /* > 0: statistics sampled at every step and, with dopri5, between
                     steps so that no two samples of a run are more than t_end / samples
                     apart (for a crossing, a spatial resolution); 0: at every step
                     (integ.out_dt > 0: every out_dt instead) */
  int naxes;
  ttb_sweep_axis axes[TTB_SWEEP_MAX_AXES];
  int nstats;
  ttb_sweep_stat *stats;
  int ncols;      /* the outputs the runs record, in column order */
  int *cols;
  long npoints;   /* product of the axes' sizes (1 without axes) */
  char *overrides; /* the overrides, canonical: "a=1, b=2" in parameter order, or "" */
  unsigned char *set; /* np flags: given an override (so not to be varied) */
  int ninputs;
  ttb_sweep_profile *inputs;
  ttb_rails *rails;   /* random rails at every point, or NULL */
  double rails_from, rails_length; /* their range [m] (ttb_sweep_prepare) */
  int prepared;       /* ttb_sweep_prepare was called after the last change */
  int seed_axis;      /* the index of the seed axis, or -1 */
} ttb_sweep;

/* A sweep of m at its defaults with the overrides sets[0..nsets) ("name=value",
   as --set takes them), integrated with ttb_integrate_defaults, no axes and no
   statistics yet. TTB_EPARAM names an unknown parameter. */
int ttb_sweep_init(ttb_sweep *s, const ttb_model *m, const char *const *sets, int nsets,
                   ttb_error *err);
void ttb_sweep_free(ttb_sweep *s);

/* Input NAME of the model from FILE at every point ("NAME=FILE", as --input
   takes it; read now, ttb_profile_read). TTB_EINVAL for an unknown input
   (suggesting the closest), one given twice or a malformed file (naming its
   line); TTB_EIO for a file that cannot be read. */
int ttb_sweep_input(ttb_sweep *s, const char *assignment, ttb_error *err);

/* Random rails at every point (ttb_rails_parse of spec, e.g. "paper" or
   "german-high,band=2:80"), before the axes: its seed axis is then "seed".
   TTB_EINVAL naming the spectrum, key or value; for rails given twice; for an
   input also given from a file. */
int ttb_sweep_irregularity(ttb_sweep *s, const char *spec, ttb_error *err);

/* The rails' range, once the axes are set: from and length as the spec gives
   them, else the positions the model reads the rails' inputs at over the
   runs of every combination of the axes other than seed (ttb_rails_range at
   each), their union. Needed before running a sweep with rails. */
int ttb_sweep_prepare(ttb_sweep *s, ttb_error *err);

/* The seed of point i: its value on the seed axis, else the rails' seed. */
uint64_t ttb_sweep_seed(const ttb_sweep *s, long i);

/* Adds the axis spec ("NAME=..." as above). TTB_EINVAL, naming the spec, for
   an empty, reversed or non-finite range or list, a step that is not
   positive, a repeated value, an unknown report, a parameter already varied
   or set, or more than TTB_SWEEP_MAX_POINTS points; TTB_EPARAM for an unknown
   parameter (suggesting the closest). With rails, "seed=..." is the seed
   axis: TTB_EINVAL for a value that is not a whole number in [0, 2^53], a
   report, a seed also given in the rails' spec, or a model parameter of that
   name; without rails, "seed" is a parameter like any other (TTB_EINVAL
   saying that seeds need rails when the model has none of that name). */
int ttb_sweep_vary(ttb_sweep *s, const char *spec, ttb_error *err);

/* Adds the statistic spec ("OUTPUT:STAT[@POS]"); TTB_EINVAL for an unknown
   output or statistic (listing the known), or one collected twice. */
int ttb_sweep_collect(ttb_sweep *s, const char *spec, ttb_error *err);
/* max_abs and rms of every output. */
int ttb_sweep_collect_all(ttb_sweep *s, ttb_error *err);


/* Index j of point i on axis a; the parameter value there. */
long ttb_sweep_index(const ttb_sweep *s, long i, int a);
double ttb_sweep_value(const ttb_sweep *s, int a, long j);

/* The values of point i on axes from, from + 1, ..., into buf:
   "v = 0.05 vcr_R2 = 3.61568 m/s, H_m = 5" (from = 0), "H_m = 5" (from = 1). */
const char *ttb_sweep_label(const ttb_sweep *s, long i, int from, char *buf, size_t size);
/* The same without axis `except` (-1: none), e.g. a Monte Carlo group's without the seed. */
const char *ttb_sweep_label_except(const ttb_sweep *s, long i, int from, int except, char *buf,
                                   size_t size);

/* The parameters of point i into in (the base, then its axes' values, each
   through ttb_instance_set_index: TTB_EPARAM for a value that is not finite). */
int ttb_sweep_set_point(const ttb_sweep *s, ttb_instance *in, long i, ttb_error *err);

/* The profiles of point i attached to in: the files' and, with rails, the
   rails of its seed over the sweep's range (ttb_sweep_prepare). */
int ttb_sweep_attach(const ttb_sweep *s, ttb_instance *in, long i, ttb_error *err);

/*
 * Runs point i on instance in (of s->m; its parameters are overwritten) and
 * writes the nstats statistics to stats: one crossing by ttb_simulate (the
 * end time s->t_end, else the model's duration at the point). A failure names the point. in may be
 * reused for the next point; it is used by one thread at a time.
 */
int ttb_sweep_point(const ttb_sweep *s, ttb_instance *in, long i, double *stats,
                    ttb_error *err);

#endif
