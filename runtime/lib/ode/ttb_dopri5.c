/*
 * ttb_dopri5.c: the Dormand-Prince 5(4) stepper with its fourth-order
 * continuous extension (Hairer, Norsett & Wanner, Solving ODE I, II.5-6;
 * coefficients as in Hairer's DOPRI5 code). FSAL: the seventh stage is F at
 * the new state and serves as the next step's first.
 */
#include "ttb_integrate.h"
#include "ttb_stepper.h"

#define A21 (1.0 / 5.0)
#define A31 (3.0 / 40.0)
#define A32 (9.0 / 40.0)
#define A41 (44.0 / 45.0)
#define A42 (-56.0 / 15.0)
#define A43 (32.0 / 9.0)
#define A51 (19372.0 / 6561.0)
#define A52 (-25360.0 / 2187.0)
#define A53 (64448.0 / 6561.0)
#define A54 (-212.0 / 729.0)
#define A61 (9017.0 / 3168.0)
#define A62 (-355.0 / 33.0)
#define A63 (46732.0 / 5247.0)
#define A64 (49.0 / 176.0)
#define A65 (-5103.0 / 18656.0)
#define A71 (35.0 / 384.0)
#define A73 (500.0 / 1113.0)
#define A74 (125.0 / 192.0)
#define A75 (-2187.0 / 6784.0)
#define A76 (11.0 / 84.0)
#define E1 (71.0 / 57600.0)
#define E3 (-71.0 / 16695.0)
#define E4 (71.0 / 1920.0)
#define E5 (-17253.0 / 339200.0)
#define E6 (22.0 / 525.0)
#define E7 (-1.0 / 40.0)
#define D1 (-12715105075.0 / 11282082432.0)
#define D3 (87487479700.0 / 32700410799.0)
#define D4 (-10690763975.0 / 1880347072.0)
#define D5 (701980252875.0 / 199316789632.0)
#define D6 (-1453857185.0 / 822651844.0)
#define D7 (69997945.0 / 29380423.0)

/* work = [k2, k3, k4, k5, k6, stage state]. */
TTB_STATE_LOOPS
static int dopri5_step(ttb_eval *e, double t, double h, const double *x, const double *k1,
                       double *xnew, double *knew, double *xerr, double *work) {
  const int n = e->nx;
  double *k2 = work, *k3 = work + n, *k4 = work + 2 * n, *k5 = work + 3 * n;
  double *k6 = work + 4 * n, *xs = work + 5 * n;
  int i, rc;
  for (i = 0; i < n; i++) xs[i] = x[i] + h * A21 * k1[i];
  if ((rc = ttb_eval_rhs(e, t + h / 5.0, xs, k2))) return rc;
  for (i = 0; i < n; i++) xs[i] = x[i] + h * (A31 * k1[i] + A32 * k2[i]);
  if ((rc = ttb_eval_rhs(e, t + 0.3 * h, xs, k3))) return rc;
  for (i = 0; i < n; i++) xs[i] = x[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
  if ((rc = ttb_eval_rhs(e, t + 0.8 * h, xs, k4))) return rc;
  for (i = 0; i < n; i++)
    xs[i] = x[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
  if ((rc = ttb_eval_rhs(e, t + h * (8.0 / 9.0), xs, k5))) return rc;
  for (i = 0; i < n; i++)
    xs[i] = x[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
  if ((rc = ttb_eval_rhs(e, t + h, xs, k6))) return rc;
  for (i = 0; i < n; i++)
    xnew[i] = x[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
  if ((rc = ttb_eval_rhs(e, t + h, xnew, knew))) return rc;
  for (i = 0; i < n; i++)
    xerr[i] = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * knew[i]);
  return 0;
}

TTB_STATE_LOOPS
static void dopri5_dense(int n, double theta, double h, const double *x, const double *xnew,
                         const double *k1, const double *knew, const double *work,
                         double *xout) {
  const double *k3 = work + n, *k4 = work + 2 * n, *k5 = work + 3 * n, *k6 = work + 4 * n;
  const double th1 = 1.0 - theta;
  int i;
  for (i = 0; i < n; i++) {
    double r2 = xnew[i] - x[i];
    double r3 = h * k1[i] - r2;
    double r4 = r2 - h * knew[i] - r3;
    double r5 = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] +
                     D7 * knew[i]);
    xout[i] = x[i] + theta * (r2 + th1 * (r3 + theta * (r4 + th1 * r5)));
  }
}

static const ttb_stepper_type dopri5_type = {"dopri5", 5, 1, 6, dopri5_step, dopri5_dense, NULL, 0.0, NULL, NULL};
const ttb_stepper_type *const ttb_dopri5 = &dopri5_type;
