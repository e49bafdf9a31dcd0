/*
 * ttb_work.h: a model's work array: the precomputed parameter-only values
 * and the spline tables of its inputs (functions of position, e.g. a rail
 * irregularity), laid out as the generated code reads them (ttb_model.h,
 * ttb_spline.h).
 */
#ifndef TTB_WORK_H
#define TTB_WORK_H
#include "ttb_model.h"
#include "ttb_status.h"

/* Samples of an input at x0 + j h, j = 0 .. n-1 (n >= 2, h > 0). */
typedef struct ttb_profile {
  double x0, h;
  long n;
  const double *values;
} ttb_profile;

/*
 * Allocates and fills the work array of m for parameters p: precompute(p)
 * (a failure names the coordinate whose mass pivot failed), then one spline
 * table per input from profiles[k]; profiles, or an entry, NULL means the
 * input is zero. Returns NULL with err filled on failure; free() the result.
 */
double *ttb_work_new(const ttb_model *m, const double *p, const ttb_profile *const *profiles,
                     ttb_error *err);

#endif
