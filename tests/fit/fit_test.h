/*
 * fit_test.h: helpers of the fitter tests: fit files and data written to the
 * working directory, problems loaded from them, synthetic observations.
 */
#ifndef FIT_TEST_H
#define FIT_TEST_H

#include <stdint.h>

#include "ttb_fit_problem.h"
#include "ttb_registry.h"

/* Writes text to path; exits the test on failure. */
void fit_test_write(const char *path, const char *text);

/* A time-history CSV "t [s],y [unit]" of zeros at t = k dt, k = 0..n (the
   unit of the output it stands for: ttb fit checks it). */
void fit_test_grid(const char *path, const char *unit, double dt, int n);

/* Writes fit file `path` with `text` and loads it (model shipped or a model
   file) into pb; returns the status, the message in err. */
int fit_test_load(const char *path, const char *text, ttb_fit_problem *pb, ttb_model_handle *h,
                  ttb_error *err);

/* Observation values := model at the variables theta + sigma N(0, 1) (seeded). */
int fit_test_synthesise(ttb_fit_problem *pb, const double *theta, double sigma, uint64_t seed);

#endif
