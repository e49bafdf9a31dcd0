/*
 * ttb_integrate.h: time integration of a first-order system, after GSL
 * odeiv2.
 *
 * Methods are small vtables (ttb_rk4, ttb_dopri5, ttb_bdf, ttb_newmark,
 * ttb_hht) behind one
 * driver, ttb_integrate, which advances x' = F(t, x) of a ttb_system
 * (ttb_system.h) from (t0, x0) to t_end and hands (t, x, xdot) to a callback
 * at the output times. The explicit steppers share the driver's step-size
 * control, which allocates its work vectors once and does not allocate in
 * its step loop; bdf brings its own (SUNDIALS' CVODE).
 *
 * Which to use: rk4 at a fixed step for the paper's studies (its step is
 * what the paper states); dopri5 (the default) for accuracy at the least
 * cost while the step is set by the accuracy of the motion of interest;
 * bdf for a stiff model, where an explicit method's step is set by the
 * stability of fast, barely excited modes (a track with many modes per
 * layer, stiff contact springs) rather than by the motion of interest;
 * newmark and hht, the implicit fixed-step schemes of structural dynamics,
 * for a second-order system (ttb_system.second_order) at a step set by the
 * motion of interest however stiff the model (unconditionally stable), hht
 * damping the modes far above 1/dt (ttb_newmark.c).
 */
#ifndef TTB_INTEGRATE_H
#define TTB_INTEGRATE_H

#include "ttb_status.h"
#include "ttb_system.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_stepper_type ttb_stepper_type;

extern const ttb_stepper_type *const ttb_rk4;    /* classical RK4, fixed step */
extern const ttb_stepper_type *const ttb_dopri5; /* Dormand-Prince 5(4), adaptive, dense output */
/* Variable-order (1-5), variable-step BDF with Newton iterations on the
   system's Jacobian (CVODE), adaptive, dense output: for stiff systems. */
extern const ttb_stepper_type *const ttb_bdf;
/* Newmark's average acceleration (beta = 1/4, gamma = 1/2, the trapezoidal
   rule), fixed step, implicit: second order, no numerical damping. */
extern const ttb_stepper_type *const ttb_newmark;
/* Hilber-Hughes-Taylor alpha (hht_alpha of the options), fixed step,
   implicit: second order, damps modes with h omega >> 1. */
extern const ttb_stepper_type *const ttb_hht;

/* The stepper called name ("rk4", "dopri5", "bdf", "newmark", "hht"), or NULL. */
const ttb_stepper_type *ttb_stepper_find(const char *name);
/* The names ttb_stepper_find knows, for messages: "rk4, dopri5, bdf, newmark
   or hht". */
const char *ttb_stepper_names(void);
const char *ttb_stepper_name(const ttb_stepper_type *s);
int ttb_stepper_adaptive(const ttb_stepper_type *s);

/* hht's default alpha, and the range of alpha: -1/3 damps most. */
#define TTB_HHT_ALPHA (-0.05)
#define TTB_HHT_ALPHA_MIN (-1.0 / 3.0)

/* bdf's default highest order: BDF2, the highest A-stable one (ttb_bdf.c). */
#define TTB_BDF_ORDER 2

/* The linear solver of the Newton iterations: bdf's, for the matrix I - gamma J;
   newmark's and hht's (ttb_newmark.c), auto or sparse. */
typedef enum ttb_linear_solver {
  TTB_LINEAR_AUTO = 0, /* bdf: dense for small systems or without a Jacobian, else sparse;
                          newmark, hht: from 200 coordinates a kept factorisation and the
                          Jacobian's low-rank change (ttb_lowrank.h), else sparse */
  TTB_LINEAR_DENSE,    /* LU with partial pivoting (J by differences without a Jacobian) */
  TTB_LINEAR_SPARSE    /* KLU (SuiteSparse) over the Jacobian's sparsity (newmark, hht:
                          refactorised when the iteration slows) */
} ttb_linear_solver;

/* The solver called name ("auto", "dense", "sparse"); -1 for another name. */
int ttb_linear_solver_find(const char *name);
/* The name of ls, as ttb_linear_solver_find reads it. */
const char *ttb_linear_solver_name(ttb_linear_solver ls);

/*
 * Event functions g_i(t, x), i = 0 .. n-1, whose zero crossings the
 * integration locates: a crossing is a change between g_i > 0 and g_i <= 0
 * over a step (two crossings inside one step cancel and are not seen).
 * dopri5 finds it on the step's dense output (the Illinois variant of
 * regula falsi, to tol) and ends that step just past it, so that no step
 * straddles the switch (a contact that opens, a force law with a kink) and
 * the next starts there; bdf uses CVODE's root finding, which does the same;
 * rk4 finds it on its cubic Hermite interpolant and keeps its steps.
 */
typedef struct ttb_events {
  int n;
  /* g[0 .. n-1] at (t, x), xdot = F(t, x); non-zero (err filled) stops. */
  int (*eval)(void *ctx, double t, const double *x, const double *xdot, double *g,
              ttb_error *err);
  /* Called for every crossing, in time order: function i at time t, rising
     (+1: from g <= 0 to g > 0) or falling (-1); non-zero (err filled) stops. */
  int (*crossed)(void *ctx, int i, double t, int direction, ttb_error *err);
  void *ctx;
  double tol; /* s, how closely a crossing is located; 0 = 1e-10 of the run */
} ttb_events;

typedef struct ttb_integrate_opts {
  const ttb_stepper_type *method;
  double dt;        /* fixed step (rk4, newmark, hht); first trial step (dopri5, bdf),
                       0 = automatic */
  double rtol, atol; /* adaptive: local error per step <= atol + rtol |x_i|; newmark
                        and hht: how exactly each step's equation is solved */
  double h_min;     /* adaptive: smallest step; 0 = 1e-12 (t_end - t0) */
  double h_max;     /* adaptive: largest step; 0 = t_end - t0 */
  long max_steps;   /* attempted steps, accepted or not (bdf: taken); 0 = the
                       method's default (ttb_integrate_max_steps) */
  int pi_control;   /* dopri5: 1 = PI step-size control, 0 = standard control */
  ttb_linear_solver linear_solver; /* bdf, newmark, hht */
  int max_order;    /* bdf: highest order 1 .. 5; 0 = TTB_BDF_ORDER */
  double hht_alpha; /* hht: alpha in [-1/3, 0], TTB_HHT_ALPHA by default */
  double out_dt;    /* output every out_dt from t0 (the stepper's dense output
                       between steps: dopri5's 4th-order extension, rk4's cubic
                       Hermite; rk4 at a multiple of dt outputs its steps);
                       0 = see out_every */
  long out_every;   /* with out_dt = 0: every n-th step (rk4) or every accepted step
                       (adaptive, n ignored) */
  double out_gap;   /* dopri5 with out_dt = 0: also outputs inside a step longer than
                       out_gap (dense output, evenly spaced), so that no two are more
                       than out_gap apart; 0 = none */
  const ttb_events *events; /* zero crossings to locate; NULL = none */
} ttb_integrate_opts;

/* dopri5, rtol 1e-6, atol 1e-9, PI control, automatic linear solver, hht's
   alpha TTB_HHT_ALPHA, the method's step limit, output every step. */
void ttb_integrate_defaults(ttb_integrate_opts *o);

/* The default step limits: a fixed-step method's count is known before the
   run and may be large; an adaptive method that takes a million steps is
   held back by a stiff mode (bdf's case) or a singularity, and would
   otherwise crawl on for hours. */
#define TTB_MAX_STEPS_FIXED 100000000L
#define TTB_MAX_STEPS_ADAPTIVE 1000000L
/* The step limit of o: max_steps, or the method's default when 0. */
long ttb_integrate_max_steps(const ttb_integrate_opts *o);

/* Called at t0, at every output time and at t_end, with xdot = F(t, x).
   A non-zero return stops the integration and is returned by ttb_integrate
   (the callback fills err). */
typedef int (*ttb_output_fn)(void *ctx, double t, const double *x, const double *xdot,
                             ttb_error *err);

typedef struct ttb_integrate_stats {
  long steps;    /* accepted steps */
  long rejected; /* rejected steps (adaptive methods) */
  long nrhs;     /* calls of the system's rhs */
  long njac;     /* Jacobians (bdf: by differences without the system's jac; newmark,
                    hht) */
  long nsetup;   /* factorisations of the Newton matrix (bdf, newmark, hht) */
  double t;      /* time reached */
  /* newmark and hht: the largest over the steps of the local error estimate
     of Zienkiewicz and Xie, e_q = h^2 (beta - 1/6) (a_{n+1} - a_n), in the
     RMS norm with weights 1 / (atol + rtol |q_i|) (dopri5's error test:
     <= 1 is a step within the tolerances); 0 for the other methods. */
  double err_est_max;
} ttb_integrate_stats;

/* The smallest relative tolerance: some forty rounding errors. */
#define TTB_TOL_MIN 1e-14

/* Checks o on its own (a method, dt > 0 for a fixed-step one, tolerances
   rtol = 0 or in [TTB_TOL_MIN, 1) and atol > 0 for the adaptive and implicit
   ones, hht's alpha in [-1/3, 0], a finite output interval);
   ttb_integrate does too, and also that the run is at most 1e9 s long and its
   steps (fixed step) and outputs countable. */
int ttb_integrate_check(const ttb_integrate_opts *o, ttb_error *err);

/* A fixed step o->dt beyond the method's stability limit for a mode of
   frequency omega_max [rad/s] (rk4: dt omega_max <= 2 sqrt(2)): TTB_EINVAL
   naming label, the limit and a step within it; 0 for an adaptive method,
   a step within the limit or omega_max <= 0. */
int ttb_integrate_check_omega(const ttb_integrate_opts *o, double omega_max, const char *label,
                              ttb_error *err);
/* The limit itself: the largest stable fixed step for omega_max, or 0 when
   the method has none (adaptive). */
double ttb_stepper_stable_dt(const ttb_stepper_type *s, double omega_max);

/*
 * Integrates sys from (t0, x0) to t_end > t0. rk4 stops with TTB_EBLOWUP
 * when a stage or state holds a NaN, Inf or |x_i| > 1e100, and with
 * TTB_EMODEL when rhs returns non-zero. dopri5 and bdf retry such a step
 * (rhs < 0 excepted: fatal at once) with smaller steps and stop with
 * TTB_ESTEP (the error test keeps failing at h_min), TTB_EBLOWUP or
 * TTB_EMODEL (the failure persists); bdf also with TTB_ENOCONV (the Newton
 * iteration keeps failing) or TTB_ESINGULAR (the Newton matrix is singular);
 * newmark and hht, fixed-step, stop with TTB_EBLOWUP, TTB_EMODEL, TTB_ENOCONV
 * and TTB_ESINGULAR at once, and with TTB_EINVAL for a system not in
 * second-order form or without a Jacobian.
 * err names the step, the time and the state component. stats may be NULL.
 */
int ttb_integrate(const ttb_system *sys, double t0, const double *x0, double t_end,
                  const ttb_integrate_opts *o, ttb_output_fn out, void *ctx,
                  ttb_integrate_stats *stats, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
