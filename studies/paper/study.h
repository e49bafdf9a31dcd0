/*
 * study.h: what the paper studies share: a model instance at chosen
 * parameter values (ttb_instance.h, with its static equilibrium), one
 * crossing of it with the paper's integrator, and the natural modes of a
 * subsystem with each mode's kinetic energy per coordinate. Parallel loops
 * are ttb_parallel (ttb_parallel.h); figures decimate their curves
 * themselves (ttb_figure.h).
 */
#ifndef STUDY_H
#define STUDY_H

#include "ttb_history.h"
#include "ttb_instance.h"
#include "ttb_recorder.h"
#include "ttb_status.h"
#include "ttb_summary.h"

/* An instance of m with names[k] = values[k] (k < n) over the defaults,
   updated, and with want_x0 its static equilibrium at t = 0 in x0; NULL with
   err filled (TTB_EPARAM names an unknown parameter). */
ttb_instance *study_instance(const ttb_model *m, const char *const *names, const double *values,
                             int n, int want_x0, ttb_error *err);

/*
 * One crossing (ttb_simulate: update, the model's duration, the inputs'
 * coverage, the static equilibrium, the modes check): classical RK4 at step
 * dt from t = 0 to the duration, outputs cols[0..ncol) recorded at every step
 * into r->rec (r initialised here, to be released with ttb_recorder_free;
 * relative outputs as the change from t = 0).
 */
int study_crossing(ttb_instance *in, double dt, const int *cols, int ncol, ttb_recorder *r,
                   ttb_error *err);

/*
 * Modes of in's model about x0 with only the coordinates matching patterns
 * kept (NULL: all): *n of them, omega2[i] ascending and share[n i + j] the
 * share of mode i's kinetic energy in kept coordinate j, keep[j] its index.
 * omega2, share and keep have room for nq, nq * nq and nq values.
 */
int study_modes(const ttb_instance *in, const char *patterns, int *n, double *omega2,
                double *share, int *keep, ttb_error *err);

/* study_crossing, keeping the recorded history in *kept (its columns named
   names[] with units[], arrays that outlive it) and its summary in stat. */
int study_kept_crossing(ttb_instance *in, double dt, const int *cols, int ncol,
                        const char *const *names, const char *const *units, ttb_history *kept,
                        ttb_summary_stat *stat, ttb_error *err);

/* Index of output `name` of m, or TTB_EINVAL naming it. */
int study_output(const ttb_model *m, const char *name, ttb_error *err);

#endif
