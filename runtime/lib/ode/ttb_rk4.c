/* ttb_rk4.c: the classical fourth-order Runge-Kutta stepper. */
#include "ttb_integrate.h"
#include "ttb_stepper.h"

/* work = [k2, k3, k4, stage state]. */
TTB_STATE_LOOPS
static int rk4_step(ttb_eval *e, double t, double h, const double *x, const double *k1,
                    double *xnew, double *knew, double *xerr, double *work) {
  const int n = e->nx;
  double *k2 = work, *k3 = work + n, *k4 = work + 2 * n, *xs = work + 3 * n;
  int i, rc;
  (void)xerr;
  for (i = 0; i < n; i++) xs[i] = x[i] + 0.5 * h * k1[i];
  if ((rc = ttb_eval_rhs(e, t + 0.5 * h, xs, k2))) return rc;
  for (i = 0; i < n; i++) xs[i] = x[i] + 0.5 * h * k2[i];
  if ((rc = ttb_eval_rhs(e, t + 0.5 * h, xs, k3))) return rc;
  for (i = 0; i < n; i++) xs[i] = x[i] + h * k3[i];
  if ((rc = ttb_eval_rhs(e, t + h, xs, k4))) return rc;
  for (i = 0; i < n; i++) xnew[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  return ttb_eval_rhs(e, t + h, xnew, knew);
}

/* Between steps: the cubic Hermite interpolant of (x, k1) and (xnew, knew),
   whose error O(h^4) matches rk4's global error (and is below the O(h^2) of
   newmark and hht, which use it too). */
void ttb_hermite_dense(int n, double theta, double h, const double *x, const double *xnew,
                       const double *k1, const double *knew, const double *work, double *xout) {
  const double t2 = theta * theta, t3 = t2 * theta;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  int i;
  (void)work;
  for (i = 0; i < n; i++) xout[i] = h00 * x[i] + h * h10 * k1[i] + h01 * xnew[i] + h * h11 * knew[i];
}

/* |h omega| <= 2 sqrt(2): where |1 + z + z^2/2 + z^3/6 + z^4/24| = 1 on z = i h omega. */
static const ttb_stepper_type rk4_type = {
    "rk4", 4, 0, 4, rk4_step, ttb_hermite_dense, NULL, 2.8284271247461903, NULL, NULL};
const ttb_stepper_type *const ttb_rk4 = &rk4_type;
