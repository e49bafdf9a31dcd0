/*
 * ttb_params.h: a model's parameter vector from its defaults and
 * `name=value` overrides.
 */
#ifndef TTB_PARAMS_H
#define TTB_PARAMS_H

#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* p[0..np) = the model's defaults. */
void ttb_params_defaults(const ttb_model *m, double *p);

/* Index of parameter `name`, or -1. */
int ttb_param_index(const ttb_model *m, const char *name);

/* TTB_EPARAM: "model M has no parameter 'name'; did you mean ...?" */
int ttb_unknown_param(ttb_error *err, const ttb_model *m, const char *name);

/* Applies one override "name=value" to p. TTB_EPARAM for an unknown name (the
   message suggests the closest known one), a value that is not a finite number,
   or a missing '='. */
int ttb_params_set(const ttb_model *m, double *p, const char *assignment, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
