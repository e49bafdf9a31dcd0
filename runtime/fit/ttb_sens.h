/*
 * ttb_sens.h: forward sensitivities of a model's state and outputs with
 * respect to some of its fit parameters (those marked fit = true, the columns
 * of jac_p).
 *
 * For parameters p_k (k < nf) the sensitivities S_k = dx/dp_k obey
 *   S_k' = J_x(t, x) S_k + J_p(t, x)[:, k],
 * integrated alongside x as one augmented system of nx (1 + nf) states, a
 * ttb_system (ttb_system.h) that ttb_integrate advances like any other.
 * Its state is laid out as a mechanical one, [Q, V] with
 *   Q = [q, dq/dp_0, ..., dq/dp_{nf-1}],  V = [q', dq'/dp_0, ...],
 * so that messages name "d<coord>/d<param>". With the same fixed-step RK4 grid
 * the result is the exact derivative of the discrete solution; with dopri5 and
 * bdf the sensitivities take part in the error control. For bdf's Newton
 * iterations the system's Jacobian is the block diagonal diag(J_x, ..., J_x),
 * leaving out the blocks d(J_x S_k)/dx, as CVODES's simultaneous corrector
 * does: the iterations converge to the same solution, the matrix stays as
 * sparse as J_x.
 *
 * Everything else is exact too, from the generated derivatives (no finite
 * differences; ttb_fit_check_gradient differences whole runs as a cross-check):
 *  - the initial sensitivity of the static equilibrium, dq0/dp = -K^-1 dg/dp,
 *    K from static_residual and dg/dp from static_jac_p (dq0'/dp = 0);
 *  - output sensitivities dy/dp_k = Jx S_k + Ja dq''/dp_k + Jp e_k with Jx,
 *    Ja, Jp from outputs_jac and dq''/dp_k the lower half of S_k', which the
 *    augmented rhs computes: it is read from the Xdot handed to the outputs.
 */
#ifndef TTB_SENS_H
#define TTB_SENS_H

#include "ttb_instance.h"
#include "ttb_status.h"
#include "ttb_system.h"

typedef struct ttb_sens ttb_sens;

/*
 * For m and the nf parameters whose jac_p columns are cols[0..nf) (indices
 * into m->fit_params). nf = 0 gives the plain model. The object is for one
 * thread at a time (the augmented rhs writes its scratch).
 */
int ttb_sens_alloc(ttb_sens **s, const ttb_model *m, int nf, const int *cols, ttb_error *err);
void ttb_sens_free(ttb_sens *s);

/* The model instance the system evaluates (to attach input profiles to,
   before ttb_sens_set_params). */
ttb_instance *ttb_sens_instance(ttb_sens *s);

/* Sets the parameters p (np values, copied) and updates the model instance;
   with_sens = 0 integrates the state alone. */
int ttb_sens_set_params(ttb_sens *s, const double *p, int with_sens, ttb_error *err);

/* The system to integrate: the augmented one, or with with_sens = 0 the
   model's own (ttb_instance_system). */
const ttb_system *ttb_sens_system(const ttb_sens *s);

/* X0 of the system: the static equilibrium at t0 the instance holds (its x0
   of ttb_instance_equilibrium, as ttb_simulate solves it before calling its
   initial hook) or rest (sensitivities 0) and, with sensitivities, its
   derivative as described above. */
int ttb_sens_initial_state(ttb_sens *s, double t0, int from_rest, double *X0, ttb_error *err);

/* y = outputs at (t, X) of the system, Xdot = its rhs there (as the
   integrator passes it to its callback); with sensitivities and dy != NULL
   also dy[i + k ny] = dy_i/dp_k. */
int ttb_sens_outputs(ttb_sens *s, double t, const double *X, const double *Xdot, double *y,
                     double *dy, ttb_error *err);

#endif
