/*
 * ttb_instance.h: one model made ready to integrate: its parameter vector,
 * its work array (the precomputed parameter-only values and the spline
 * tables of its inputs, laid out as the generated code reads them:
 * ttb_model.h, ttb_spline.h), its end time and its initial state. Every
 * program of the project sets a model up through this one object, after
 * SUNDIALS' problem objects (create once, set, initialise, use, free).
 *
 *   ttb_instance *in = ttb_instance_new(&three_mass_model, &err);
 *   ttb_instance_assign(in, "v=12", &err);          parameters, by name
 *   ttb_instance_attach(in, "zeta_R", &profile, &err);   inputs, by name
 *   ttb_instance_attach_file(in, "zeta_L", "rails.csv", &err);  ... or from a file
 *   ttb_instance_update(in, &err);                  precompute, tables, t_end
 *   ttb_instance_check_inputs(in, 0, in->t_end, &err);   profiles long enough
 *   ttb_instance_equilibrium(in, 0.0, &err);        x0 = static equilibrium
 *   sys = ttb_instance_system(in);                  for ttb_integrate
 *   ...
 *   (or, from update to the integration, one crossing: ttb_simulate.h)
 *   ttb_instance_free(in);
 *
 * After ttb_instance_update the instance is only read by the model's
 * functions, so one instance may serve concurrent integrations.
 */
#ifndef TTB_INSTANCE_H
#define TTB_INSTANCE_H

#include "ttb_integrate.h"
#include "ttb_model.h"
#include "ttb_status.h"
#include "ttb_system.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Samples of an input (a function of position x [m]) at x0 + j h,
   j = 0 .. n-1 (n >= 2, h > 0). */
typedef struct ttb_profile {
  double x0, h;
  long n;
  const double *values;
} ttb_profile;

/* Samples of an input at any strictly increasing positions x[j] [m],
   j = 0 .. n-1 (n >= 2); file, when not NULL, names where they came from,
   first_line and last_line its lines of the first and last sample, for
   messages. */
typedef struct ttb_samples {
  long n;
  const double *x, *values;
  const char *file;
  long first_line, last_line;
} ttb_samples;

/* An attached input (private): its samples (owned), s.x NULL for the
   uniform grid x0 + j h; zero_beyond for one that is meant to be zero
   outside its samples (a mode shape), which the coverage check passes. */
typedef struct ttb_input_store {
  double x0, h;
  int zero_beyond;
  ttb_samples s;
} ttb_input_store;

typedef struct ttb_instance {
  const ttb_model *model;
  double *p;    /* np parameter values: the defaults, then what was set */
  double *w;    /* work array, nw values; valid after ttb_instance_update */
  long nw;
  double t_end; /* the model's duration at p (0 when it names none; inf or NaN
                   when it is not defined there), after update */
  double *x0;   /* nx initial state: 0 until ttb_instance_equilibrium */
  /* private */
  ttb_input_store *inputs; /* ninput attached inputs, s.n = 0: none */
  int updated;         /* w and t_end belong to p and the inputs */
  char label[280];     /* "model <name>", the system's name in messages */
} ttb_instance;

/* An instance of m at its default parameters, no inputs, x0 = 0; NULL with
   err filled when out of memory. */
ttb_instance *ttb_instance_new(const ttb_model *m, ttb_error *err);
void ttb_instance_free(ttb_instance *in);

/* Parameter `name` = value; TTB_EPARAM for an unknown name (suggesting the
   closest) or a value that is not finite. */
int ttb_instance_set(ttb_instance *in, const char *name, double value, ttb_error *err);
/* Parameter i (0 .. np-1) = value, with ttb_instance_set's check and message. */
int ttb_instance_set_index(ttb_instance *in, int i, double value, ttb_error *err);
/* One override "name=value" (as --set takes it). */
int ttb_instance_assign(ttb_instance *in, const char *assignment, ttb_error *err);
/* All np parameters at once. */
void ttb_instance_set_params(ttb_instance *in, const double *p);

/* Attaches profile pr (copied) to input `name`; pr NULL detaches it (the
   input is then zero). TTB_EINVAL for an unknown input, fewer than two
   samples, a spacing that is not positive or a sample that is not finite.
   The input is the natural cubic spline through the samples (ttb_spline.h),
   zero outside them. */
int ttb_instance_attach(ttb_instance *in, const char *name, const ttb_profile *pr,
                        ttb_error *err);

/* The same for samples at any increasing positions (copied): TTB_EINVAL
   also for positions that do not increase (naming the file and line when s
   has a file). Positions within 1e-9 h of a uniform grid make a uniform
   table (evaluated a little faster). */
int ttb_instance_attach_samples(ttb_instance *in, const char *name, const ttb_samples *s,
                                ttb_error *err);

/* The same for samples of a function that is zero beyond them (a bridge's
   mode shape off the deck): ttb_instance_check_inputs does not ask them to
   cover the positions the model reads. */
int ttb_instance_attach_shape(ttb_instance *in, const char *name, const ttb_samples *s,
                              ttb_error *err);

/* Reads the profile of input `name` from a CSV file (ttb_profile_read) and
   attaches it. */
int ttb_instance_attach_file(ttb_instance *in, const char *name, const char *path,
                             ttb_error *err);

/* One attachment "NAME=FILE" (as --input takes it): ttb_instance_attach_file;
   TTB_EINVAL when it is not of that form. */
int ttb_instance_input_assign(ttb_instance *in, const char *assignment, ttb_error *err);

/* The samples of input k (0 when none attached) and their first and last
   positions [m]. */
long ttb_instance_input_range(const ttb_instance *in, int k, double *first, double *last);

/*
 * Checks that every attached input (but a shape: ttb_instance_attach_shape)
 * covers the positions at which the model reads it for t in [t0, t1] (the
 * instance updated): TTB_EINVAL otherwise,
 * naming the input, its file and line, the positions it covers and those
 * the model reads, and when. The model is a black box here: at 65 times
 * in [t0, t1] and two states (x0 and a fixed small one), its rhs and
 * outputs are evaluated with the input replaced by a table that is zero on
 * the profile's range and not outside it; any change means the model reads
 * the input outside the range at that time.
 */
int ttb_instance_check_inputs(const ttb_instance *in, double t0, double t1, ttb_error *err);

/* Where the model reads input k at time t (found the same way, to 1e-9 m):
   *lo and *hi, or *read = 0 when it does not read it then. */
int ttb_instance_input_reach(const ttb_instance *in, int k, double t, int *read, double *lo,
                             double *hi, ttb_error *err);

/* Where the model reads input k over [t0, t1], at the times and states the
   coverage check probes (ttb_instance_check_inputs): the lowest *lo and
   highest *hi position, or *read = 0 when it never reads it then. For a
   profile made to measure (ttb_rails.h); the coverage check still decides. */
int ttb_instance_input_span(const ttb_instance *in, int k, double t0, double t1, int *read,
                            double *lo, double *hi, ttb_error *err);

/* Fills the work array from p and the inputs, and t_end from the model's
   duration. A mass matrix that is not positive definite names the
   coordinate. Needed after any set or attach before the model is evaluated. */
int ttb_instance_update(ttb_instance *in, ttb_error *err);

/* x0 = [q, q' = 0] with q the static equilibrium at t0 (Newton from q = 0;
   ttb_static.h); updates first when needed. */
int ttb_instance_equilibrium(ttb_instance *in, double t0, ttb_error *err);

/*
 * The undamped modes about the initial state x0 at t0 (ttb_modes.h), for a
 * run with options o: *unstable the modes with omega^2 < 0 (an indefinite
 * stiffness: the state is unstable) and *omega2_min the lowest omega^2;
 * TTB_EINVAL when o's fixed step is beyond the method's stability limit for
 * the fastest mode (ttb_integrate_check_omega). A model without a mass or
 * stiffness, or whose modes cannot be found (the run then reports why), has
 * nothing to check: 0 with *unstable = 0; so has a model of more than
 * TTB_CHECK_MODES_MAX coordinates (a finite-element substructure), whose
 * dense eigenproblem would cost more than the run: there rk4 meets a step
 * beyond its limit as a blow-up (TTB_EBLOWUP), and newmark, hht and bdf
 * have no limit.
 */
#define TTB_CHECK_MODES_MAX 600
int ttb_instance_check_modes(const ttb_instance *in, double t0, const ttb_integrate_opts *o,
                             int *unstable, double *omega2_min, ttb_error *err);

/* The value of report `name` (report() in the model file) at the instance's
   parameters; TTB_EINVAL for an unknown name. */
int ttb_instance_report(const ttb_instance *in, const char *name, double *value,
                        ttb_error *err);

/* The system x' = F(t, x) of the model at this instance's parameters, for
   ttb_integrate (the instance must stay alive and updated while it is used). */
ttb_system ttb_instance_system(const ttb_instance *in);

#ifdef __cplusplus
}
#endif
#endif
