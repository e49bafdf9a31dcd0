/*
 * ttb_simulate.h: one crossing of an instance, the sequence every command
 * and study runs: update -> end time -> input coverage -> initial state
 * (static equilibrium or rest) -> modes check -> integration (or the
 * quasi-static response), with the output at every output time handed to a
 * sink (a ttb_recorder, a sweep's collector, the fitter's recorder of its
 * output times, which integrates its sensitivity system through the fields
 * system, initial, inputs_checked and times).
 *
 *   ttb_simulate_opts o;
 *   ttb_simulate_defaults(&o);
 *   o.integ.method = ttb_rk4, o.integ.dt = 1e-4, o.integ.out_every = 1;
 *   ttb_recorder_init(&r, in, NULL, 0, 1000, &err);
 *   ttb_simulate(in, &o, ttb_recorder_output, &r, NULL, &err);
 *
 * The end-time rule, one for every caller (ttb_end_time): an explicit end
 * time, else the model's duration at the parameters, else TTB_EINVAL "model
 * M names no duration: give an end time (HINT)"; an end time that is not
 * positive and finite, TTB_EINVAL "model M: end time T s ... is not a
 * positive finite time ...".
 */
#ifndef TTB_SIMULATE_H
#define TTB_SIMULATE_H

#include "ttb_instance.h"
#include "ttb_integrate.h"
#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Output intervals over the end time when nothing else is asked for. */
#define TTB_SIMULATE_OUTPUTS 1000

/* What ttb_simulate found before integrating, handed to the ready hook. */
typedef struct ttb_simulate_start {
  double t_end;                     /* the end time of the rule (also in->t_end) */
  ttb_integrate_opts *integ;        /* the options of the integration, schedule defaulted:
                                       the ready hook may set its events (which may
                                       evaluate the updated model) */
  int unstable;                     /* modes with omega^2 < 0 at the initial state */
  double omega2_min;                /* the lowest omega^2 [(rad/s)^2] (0 when not checked) */
} ttb_simulate_start;

typedef struct ttb_simulate_opts {
  ttb_integrate_opts integ; /* method, step, tolerances, output schedule, events */
  double t_end;             /* != 0: the end time [s]; 0: the model's duration */
  const char *t_end_hint;   /* how the caller's user gives an end time, for the
                               messages; NULL: "--t-end" */
  int from_rest;            /* start from x = 0 instead of the static equilibrium */
  int quasi_static;         /* no integration: the static equilibrium q_s(t) at every
                               output time (integ.out_dt, else `outputs` of them),
                               Newton from the one before (in halved steps of time
                               when Newton fails), handed on as x = [q_s, 0], x' = 0;
                               stats->steps counts the equilibria, stats->nrhs their
                               Newton iterations. Not with from_rest. */
  long outputs;             /* when integ names no schedule (out_dt = out_every = 0):
                               > 0: about this many output intervals over the end
                               time (out_dt for an adaptive method, out_every for a
                               fixed step); 0: every step (out_every = 1) */
  long samples;             /* > 0 and integ.out_dt = 0: out_gap = t_end / samples */
  /* Called once all is checked, just before the integration (NULL: none),
     with the sink's ctx: a recorder sized to the end time, an event log, a
     log line. Its
     non-zero return (err filled) is returned. */
  int (*ready)(void *ctx, const ttb_instance *in, const ttb_simulate_start *s, ttb_error *err);
  /* The fitter's run (NULL, 0: a crossing of the instance's own system): */
  const ttb_system *system; /* integrate this system (of in's model: its
                               sensitivity system) instead of the instance's */
  /* fills x0 (system->nx values) after the instance's equilibrium (in->x0,
     zero from rest) and before the modes check, with the sink's ctx; NULL:
     x0 is in->x0 (the system then of its size). Its non-zero return (err
     filled) is returned. */
  int (*initial)(void *ctx, ttb_instance *in, double t0, int from_rest, double *x0,
                 ttb_error *err);
  int inputs_checked;       /* the coverage checked by the caller (the fitter: at its
                               start values and its result): not checked here */
  const double *times;      /* ntimes ascending output times from 0 (not with
                               quasi_static), integ's schedule as given otherwise:
                               with integ.out_dt > 0 (they lie on its multiples) one
                               integration to the last of them, a single time one
                               output interval 0 .. the end time, else one
                               integration from each time to the next (out_dt
                               their interval; stats summed over them) */
  long ntimes;
} ttb_simulate_opts;

/* integ of ttb_integrate_defaults, the model's duration, from the static
   equilibrium, every step output. */
void ttb_simulate_defaults(ttb_simulate_opts *o);

/* The end time of a crossing of model m at parameters p: `given` when it is
   not 0, else m's duration at p; TTB_EINVAL when m names none (the message
   says to give one, as `hint` says: NULL "--t-end"), or when the time is not
   positive and finite; TTB_EMODEL when the duration fails. */
int ttb_end_time(const ttb_model *m, const double *p, double given, const char *hint,
                 double *t_end, ttb_error *err);

/*
 * One crossing of in (its parameters and inputs set): ttb_instance_update,
 * the end time (ttb_end_time, stored in in->t_end), the inputs' coverage of
 * 0 .. t_end (ttb_instance_check_inputs, unless o->inputs_checked), the
 * initial state (the static equilibrium at t = 0, or rest; then o->initial),
 * the modes about it (ttb_instance_check_modes: a fixed step beyond the
 * method's stability limit refused), o->ready, then the integration of
 * o->system (else the instance's) from t = 0 to t_end or at o->times (or the
 * quasi-static response), sink(ctx, t, x, xdot) at every output time.
 * stats (may be NULL) as ttb_integrate fills it. 0, or the first failure's
 * status with err filled.
 */
int ttb_simulate(ttb_instance *in, const ttb_simulate_opts *o, ttb_output_fn sink, void *ctx,
                 ttb_integrate_stats *stats, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
