/*
 * ttb_stepper.h: the stepper interface shared by the driver and the steppers
 * (internal to the runtime).
 */
#ifndef TTB_STEPPER_H
#define TTB_STEPPER_H

#include "ttb_integrate.h"
#include "ttb_system.h"

/* The loops over the state that every step runs, compiled also for AVX-512 and AVX2 and
   picked when the program loads (GCC's function multiversioning): the same
   operations in wider registers, so the same results, faster where the
   processor has them. No FMA: contracting a * b + c would round differently,
   and results would change from one processor to another. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define TTB_STATE_LOOPS __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define TTB_STATE_LOOPS
#endif

/* The system a stepper advances, with what its last evaluation found. */
typedef struct ttb_eval {
  const ttb_system *sys;
  int nx;
  long nrhs;        /* rhs calls so far */
  int rc;           /* last non-zero return of rhs */
  int bad;          /* first bad component of the last rejected state */
  double bad_value; /* its value */
  double t;         /* time of the last failed evaluation */
  /* An implicit fixed-step method's own (newmark, hht: ttb_newmark.c): its
     data from begin(), its Newton matrix's Jacobians and factorisations and
     the largest weighted local error estimate of its steps. */
  void *state;
  long njac, nsetup;
  double err_est_max;
} ttb_eval;

/* x holds no NaN, Inf or |x_i| > 1e100; else TTB_EBLOWUP with the first
   such component in e (at time t). */
int ttb_eval_check(ttb_eval *e, double t, const double *x);

/* xdot = F(t, x) after checking x: TTB_EBLOWUP when some x_i is NaN, Inf or
   |x_i| > 1e100, TTB_EMODEL when the system's rhs returns non-zero (e->rc). */
int ttb_eval_rhs(ttb_eval *e, double t, const double *x, double *xdot);

/* The message of a failed evaluation (ttb_eval_rhs status rc) during step
   `step` from time t; advice ends a blow-up's message ("try a smaller step,
   e.g. --dt 0.001"). Returns rc's status. */
int ttb_eval_fail(const ttb_eval *e, int rc, long step, double t, const char *advice,
                  ttb_error *err);

/* What the system is called in messages ("system" without a name). */
const char *ttb_system_label(const ttb_system *s);

/* Outputs every out_dt from t0: the number of output times after t0 up to
   t_end, the last being t_end (a remainder below 1e-9 out_dt is rounding),
   and output time j = 1 .. n of them. */
long ttb_output_count(double t0, double t_end, double out_dt);
double ttb_output_time(double t0, double t_end, double out_dt, long j, long n);

/* The smallest step of an adaptive method when h_min is 0: 1e-12 of the
   span, and no less than what rounding of t allows. */
double ttb_default_h_min(double t0, double t_end);

struct ttb_stepper_type {
  const char *name;
  int order;
  int adaptive; /* error-controlled, dense output between the steps */
  int nwork;    /* work vectors of length nx */
  /* Advances (t, x), k1 = F(t, x), by h: writes xnew, knew = F(t + h, xnew)
     and, if adaptive, the local error estimate xerr; work keeps the stages
     dense() needs. Returns a ttb_eval_rhs status. */
  int (*step)(ttb_eval *e, double t, double h, const double *x, const double *k1,
              double *xnew, double *knew, double *xerr, double *work);
  /* x(t + theta h), 0 <= theta <= 1, within the step just taken. */
  void (*dense)(int nx, double theta, double h, const double *x, const double *xnew,
                const double *k1, const double *knew, const double *work, double *xout);
  /* A method with its own step-size control (step and dense NULL): the whole
     integration, with the options checked and outputs as ttb_integrate
     describes them. */
  int (*integrate)(const ttb_system *sys, double t0, const double *x0, double t_end,
                   const ttb_integrate_opts *o, ttb_output_fn out, void *ctx,
                   ttb_integrate_stats *stats, ttb_error *err);
  /* A fixed-step method: stable for an undamped mode of frequency omega
     while h omega is at most this (its stability interval on the imaginary
     axis); 0 for an adaptive one, whose error control limits the step, and
     for an unconditionally stable one (newmark, hht). */
  double imag_stability;
  /* An implicit fixed-step method (newmark, hht), NULL for the others: its
     data for one integration into e->state (begin, with err for the
     messages of its step's own failures, TTB_ENOCONV and TTB_ESINGULAR,
     which step() returns with err filled), freed by end. Such a method
     solves each step to rtol and atol. */
  int (*begin)(ttb_eval *e, const ttb_integrate_opts *o, ttb_error *err);
  void (*end)(ttb_eval *e);
};

/* The cubic Hermite interpolant of (x, k1) and (xnew, knew) at theta, the
   dense output of rk4, newmark and hht (a stepper's dense()). */
void ttb_hermite_dense(int n, double theta, double h, const double *x, const double *xnew,
                       const double *k1, const double *knew, const double *work, double *xout);

/* The crossings of the event functions (ttb_integrate.h) during one
   integration, step by step (ttb_events.c): g0 at the step's start, g1 at
   its end, when[i] the located time of function i's crossing in the step. */
typedef struct ttb_crossings {
  const ttb_events *ev;
  double tol;
  double *g0, *g1, *g, *when;
  int *order;
} ttb_crossings;

/* g at time tau inside the step being examined (the stepper's interpolant). */
typedef int (*ttb_crossing_at)(void *ctx, double tau, double *g, ttb_error *err);

/* Ready for ev over [t0, t_end], g0 at (t0, x0, xdot0); ev NULL: no events. */
int ttb_crossings_init(ttb_crossings *c, const ttb_events *ev, double t0, double t_end,
                       const double *x0, const double *xdot0, ttb_error *err);
void ttb_crossings_free(ttb_crossings *c);
/* g1 at the end (t1, x1, xdot1) of the step from t0; the number of functions
   that crossed in *changed, each located (when[]) on at() to c->tol; *t_past
   the earliest time at which the first of them has crossed. */
int ttb_crossings_step(ttb_crossings *c, double t0, double t1, const double *x1,
                       const double *xdot1, ttb_crossing_at at, void *ctx, int *changed,
                       double *t_past, ttb_error *err);
/* Hands the crossings of the step (ttb_crossings_step) to ev->crossed in time
   order; then the step's end is the next one's start. */
int ttb_crossings_report(ttb_crossings *c, ttb_error *err);

#endif
