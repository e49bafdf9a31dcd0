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

/* The finite number that fills all of s (strtod's syntax) into *v: 0, or -1
   for no number, text after it, one beyond the range of a double, or one
   that underflows to zero. A small number that rounds to a subnormal double
   (1e-308) is a number: strtod's ERANGE is no error then. */
int ttb_parse_number(const char *s, double *v);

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
