/*
 * study.h: what the paper studies share: a model set up at chosen parameter
 * values (work array, static equilibrium, end time), one crossing of it with
 * the paper's integrator, a record thinned for plotting, the natural modes of
 * a subsystem with each mode's kinetic energy per coordinate, and a parallel
 * loop over independent runs (pthreads).
 */
#ifndef STUDY_H
#define STUDY_H

#include "ttb_model.h"
#include "ttb_record.h"
#include "ttb_recorder.h"
#include "ttb_status.h"

/* A model ready to run: p = defaults with overrides, w = precomputed work
   array, x0 = the static equilibrium at t = 0, t_end = the model's duration. */
typedef struct study_problem {
  const ttb_model *m;
  double *p, *w, *x0;
  double t_end;
} study_problem;

/* Sets names[k] = values[k] (k < n) over the defaults; TTB_EPARAM names an
   unknown parameter. The static equilibrium is skipped when want_x0 is 0. */
int study_problem_init(study_problem *pb, const ttb_model *m, const char *const *names,
                       const double *values, int n, int want_x0, ttb_error *err);
void study_problem_free(study_problem *pb);

/* Index of output (kind 'y') or report (kind 'r') `name` of m, or TTB_EINVAL. */
int study_index(const ttb_model *m, char kind, const char *name, ttb_error *err);

/* The value of report `name` at pb's parameters. */
int study_report(const study_problem *pb, const char *name, double *value, ttb_error *err);

/*
 * One crossing: classical RK4 at step dt from (0, x0) to t_end, outputs
 * cols[0..ncol) recorded at every step into r->rec (r initialised here, to be
 * released with ttb_recorder_free; relative outputs as the change from t = 0).
 */
int study_crossing(const study_problem *pb, double dt, const int *cols, int ncol,
                   ttb_recorder *r, ttb_error *err);

/* out = rows 0, every, 2 every, ... and the last row of in (initialised here),
   its columns called names[] with units[] (NULL: those of in). */
int study_thin(const ttb_record *in, long every, const char *const *names,
               const char *const *units, ttb_record *out, ttb_error *err);

/*
 * Modes of pb's model about x0 with only the coordinates matching patterns
 * kept (NULL: all): *n of them, omega2[i] ascending and share[n i + j] the
 * share of mode i's kinetic energy in kept coordinate j, keep[j] its index.
 * omega2, share and keep have room for nq, nq * nq and nq values.
 */
int study_modes(const study_problem *pb, const char *patterns, int *n, double *omega2,
                double *share, int *keep, ttb_error *err);

/* Runs job(ctx, i, err) for i = 0 .. n-1 on up to nthreads threads, taking
   indices in order; returns the status of the failing job with the lowest i
   (its message in err), or 0. */
typedef int (*study_job)(void *ctx, int i, ttb_error *err);
int study_parallel(study_job job, void *ctx, int n, int nthreads, ttb_error *err);

/* Processors online (at least 1). */
int study_cores(void);

/* Monotonic wall-clock time [s]. */
double study_now(void);

#endif
