/*
 * simulate.h: run a model and keep one output's time history, for the model
 * tests (the same runtime path as `ttb run`: precompute, static equilibrium,
 * integration, outputs; relative outputs measured from t = 0).
 */
#ifndef SIMULATE_H
#define SIMULATE_H
#include "ttb_integrate.h"
#include "ttb_model.h"

typedef struct history {
  int n, cap;
  double *t, *y;
} history;

/* The index of output `name`, or -1. */
int output_index(const ttb_model *m, const char *name);
/* The index of parameter `name`; aborts the test when unknown. */
int param_index(const ttb_model *m, const char *name);

/* Integrates m with parameters p from x0 (NULL: the static equilibrium at
   t = 0) to t_end and records output `out` at every output time of o.
   Returns a ttb_status; prints the error. h is freed with history_free. */
int simulate(const ttb_model *m, const double *p, const double *x0, double t_end,
             const ttb_integrate_opts *o, int out, history *h);
/* The same with the work array w given (ttb_work_new: inputs bound). */
int simulate_with(const ttb_model *m, const double *p, const double *w, const double *x0,
                  double t_end, const ttb_integrate_opts *o, int out, history *h);
void history_free(history *h);

double history_max_abs(const history *h);

#endif
