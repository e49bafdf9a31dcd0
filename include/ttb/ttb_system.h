/*
 * ttb_system.h: a first-order system x' = F(t, x) as the integrators see it,
 * after GSL odeiv2's gsl_odeiv2_system: a dimension, a right-hand side, an
 * optional sparse Jacobian and a user pointer. The steppers know nothing
 * else; a model instance (ttb_instance_system) and the forward-sensitivity
 * system of the fitter are two such systems.
 *
 * Callbacks return 0 on success, > 0 for a recoverable failure at this point
 * (an adaptive method retries with a smaller step), < 0 for a fatal one; see
 * ttb_model.h, whose convention they follow.
 */
#ifndef TTB_SYSTEM_H
#define TTB_SYSTEM_H

#include <stddef.h>

#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_system {
  int nx;
  /* xdot = F(t, x). */
  int (*rhs)(double t, const double *x, double *xdot, void *params);
  /* jac = dF/dx in jac_sparsity order and, when xdot is not NULL, F too;
     NULL when the system has no Jacobian. The implicit method (bdf) uses it
     in its Newton matrix only, where an approximation of dF/dx serves too
     (the sensitivity system gives its block diagonal). */
  int (*jac)(double t, const double *x, double *xdot, double *jac, void *params);
  const ttb_sparsity *jac_sparsity; /* nx x nx, rows ascending in each column;
                                       NULL without jac */
  void *params;
  /* 1 when x = [q, q'] (nx = 2 nq) and F = [q', a(t, q, q')], the form of a
     model (ttb_instance_system), which newmark and hht need; 0 otherwise
     (the fitter's sensitivity system). */
  int second_order;
  /* For messages, each may be NULL: what the system is ("model three_mass"),
     the name of state component i (written into buf, returned), and the
     message for a non-zero return rc of rhs at `context` ("at step 12,
     t = 0.3 s"), which fills err and returns TTB_EMODEL. */
  const char *name;
  const char *(*state_name)(const void *params, int i, char *buf, size_t size);
  int (*explain)(const void *params, int rc, const char *context, ttb_error *err);
} ttb_system;

/* The name of state component i of s ("x[i]" without a state_name). */
const char *ttb_system_state_name(const ttb_system *s, int i, char *buf, size_t size);

/* The message for rhs's return rc at context (s->explain, or a generic one). */
int ttb_system_explain(const ttb_system *s, int rc, const char *context, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
