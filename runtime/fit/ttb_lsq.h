/*
 * ttb_lsq.h: bounded, robust nonlinear least squares through Ceres Solver,
 * behind a C interface (ttb_lsq.cc is the only C++ of the runtime).
 *
 * minimise 1/2 sum_i rho(r_i(theta)^2) over lower <= theta <= upper, the
 * residuals and their Jacobian from one callback for all of them (each
 * residual is its own Ceres residual block, so that the loss acts on each).
 */
#ifndef TTB_LSQ_H
#define TTB_LSQ_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" { /* the runtime's headers have no C++ guards of their own */
#endif

#include "ttb_fit_file.h"
#include "ttb_status.h"

/* r[0..m) at theta and, when J != NULL, J (row-major m x n). Returns 0 or a
   ttb_status with err filled; a failure at a trial point shrinks the step. */
typedef int (*ttb_lsq_fn)(void *ctx, const double *theta, double *r, double *J, ttb_error *err);

typedef struct ttb_lsq_problem {
  int n;                       /* variables */
  long m;                      /* residuals */
  const double *lower, *upper; /* n bounds each, +-HUGE_VAL for none; NULL: unbounded */
  ttb_fit_loss loss;
  double loss_scale;           /* the loss's a: residuals beyond it are down-weighted */
  int max_iterations;
  double tolerance;            /* relative change of cost and of theta at convergence */
  FILE *log;                   /* one line per iteration; NULL: quiet */
  ttb_lsq_fn eval;
  void *ctx;
} ttb_lsq_problem;

typedef struct ttb_lsq_result {
  int iterations;
  long evaluations;        /* callback calls, with and without J */
  double cost0, cost;      /* 1/2 sum rho(r^2) at the start and the end */
  double seconds;          /* wall time of the solve */
  int converged;
  char message[512];       /* Ceres's report of why it stopped */
  double *cov;             /* n x n, caller-allocated: (J^T J)^-1 at the solution, loss
                              included, unscaled by the residual variance */
  int cov_ok;              /* 0: J is rank deficient or ill conditioned */
} ttb_lsq_result;

/* Solves from theta (in place). TTB_ENOCONV (theta is the best point found,
   res filled) when the very first evaluation fails or Ceres gives up on a
   failure; the message is the callback's. */
int ttb_lsq_solve(const ttb_lsq_problem *p, double *theta, ttb_lsq_result *res, ttb_error *err);

/*
 * For J (row-major m x n): colnorm[k] = |J e_k|, and the eigenvalues eval[]
 * (ascending) and eigenvectors evec (column-major n x n) of D^-1 J^T J D^-1,
 * D = diag(colnorm) (1 where a column is zero). An eigenvalue near 0 means
 * the parameters of its eigenvector's large entries are not identifiable.
 */
void ttb_lsq_scaled_eigen(long m, int n, const double *J, double *colnorm, double *eval,
                          double *evec);

#ifdef __cplusplus
}
#endif
#endif
