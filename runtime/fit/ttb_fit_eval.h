/*
 * ttb_fit_eval.h: the model quantities of a fit problem's observations and
 * their exact derivatives in theta, from the runs integrated with forward
 * sensitivities (ttb_sens.h), the runs in parallel on pthreads.
 */
#ifndef TTB_FIT_EVAL_H
#define TTB_FIT_EVAL_H

#include <stdio.h>

#include "ttb_fit_problem.h"

/*
 * model[i] = the model quantity of observation i at theta; with dmodel !=
 * NULL also dmodel[i nf + k] = d model[i] / d theta_k (row-major). Runs
 * evaluate on pb->threads threads (0: every core). A failing run's message
 * names the run's overrides and the parameter values.
 */
int ttb_fit_eval(const ttb_fit_problem *pb, const double *theta, double *model, double *dmodel,
                 ttb_error *err);

/* r[i] = weight_i (model_i - value_i) and, with J != NULL, its Jacobian
   (row-major nobs x nf). */
int ttb_fit_residuals(const ttb_fit_problem *pb, const double *theta, double *r, double *J,
                      ttb_error *err);

/*
 * The cross-check: J of ttb_fit_residuals against central differences of
 * whole runs, theta_k +- rel_step max(|theta_k|, 1e-3 ...). maxrel[k] = the
 * largest |J_ik - FD_ik| / max_i |FD_ik| over i (relative to the column's
 * size, so tiny entries do not dominate). A table goes to log if not NULL.
 */
int ttb_fit_check_gradient(const ttb_fit_problem *pb, const double *theta, double rel_step,
                           double *maxrel, FILE *log, ttb_error *err);

#endif
