/*
 * ttb_static.h: static equilibrium g(q) = 0 of a model by Newton iteration,
 * g and K = dg/dq from the model's static_residual; K factorised dense (LU
 * with partial pivoting) for a small model, sparse (KLU over the model's
 * stiffness pattern) from TTB_STATIC_SPARSE_MIN coordinates on, where a
 * dense K would cost nq^2 memory and nq^3 / 3 operations a step (a bridge
 * or track of finite elements: nq of thousands).
 */
#ifndef TTB_STATIC_H
#define TTB_STATIC_H

#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The smallest model whose K is factorised sparse by default: below it the
   dense LU is as fast, and the shipped models (ttbi_train: 104) keep their
   results to the last digit. */
#define TTB_STATIC_SPARSE_MIN 200

typedef struct ttb_static_opts {
  int max_iter;    /* Newton iterations */
  double step_tol; /* converged when |dq|_inf <= step_tol (1 + |q|_inf) ... */
  double res_tol;  /* ... and |g|_inf <= res_tol (1 + |g(q_start)|_inf) */
  int sparse_min;  /* K sparse (KLU) from this many coordinates on; 0 =
                      TTB_STATIC_SPARSE_MIN */
} ttb_static_opts;

/* 50 iterations, step_tol 1e-10, res_tol 1e-10, sparse from
   TTB_STATIC_SPARSE_MIN coordinates. */
void ttb_static_defaults(ttb_static_opts *o);

/*
 * Solves g(t, q) = 0 for q, starting from the q given. TTB_ESINGULAR names
 * the coordinate whose column of K has no usable pivot (no restoring force);
 * TTB_ENOCONV the one with the largest residual. o and iterations may be NULL.
 */
int ttb_static_solve(const ttb_model *m, const double *p, const double *w, double t, double *q,
                     const ttb_static_opts *o, int *iterations, ttb_error *err);

/*
 * B := K(q)^-1 B for the nb columns of B (nq x nb, column-major), K = dg/dq
 * at q factorised as ttb_static_solve does (dense below sparse_min
 * coordinates, else KLU): the sensitivity of an equilibrium, dq/dp = -K^-1
 * dg/dp. TTB_ESINGULAR names the coordinate without a usable pivot.
 */
int ttb_static_solve_columns(const ttb_model *m, const double *p, const double *w, double t,
                             const double *q, int nb, double *B, ttb_error *err);

/* x0 = [q, q' = 0] with q the static equilibrium at t0 (Newton from q = 0). */
int ttb_initial_state(const ttb_model *m, const double *p, const double *w, double t0,
                      double *x0, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
