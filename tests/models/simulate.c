#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_recorder.h"
#include "ttb_static.h"
#include "ttb_work.h"

int output_index(const ttb_model *m, const char *name) {
  int i;
  for (i = 0; i < m->ny; ++i)
    if (strcmp(m->output_names[i], name) == 0) return i;
  return -1;
}

int param_index(const ttb_model *m, const char *name) {
  int i;
  for (i = 0; i < m->np; ++i)
    if (strcmp(m->param_names[i], name) == 0) return i;
  fprintf(stderr, "%s has no parameter %s\n", m->name, name);
  exit(2);
}

int simulate_with(const ttb_model *m, const double *p, const double *w, const double *x0,
                  double t_end, const ttb_integrate_opts *o, int out, history *h) {
  double *x = calloc(m->nx, sizeof(double));
  ttb_recorder r;
  ttb_error err = {0, ""};
  long i;
  int rc = TTB_OK;
  memset(h, 0, sizeof *h);
  if (x0) memcpy(x, x0, sizeof(double) * m->nx);
  else rc = ttb_initial_state(m, p, w, 0.0, x, &err);
  if (rc == TTB_OK) rc = ttb_recorder_init(&r, m, p, w, &out, 1, 1024, &err);
  if (rc == TTB_OK) {
    rc = ttb_integrate(m, p, w, 0.0, x, t_end, o, ttb_recorder_output, &r, NULL, &err);
    h->n = h->cap = (int)r.rec.nrow;
    h->t = malloc(sizeof(double) * (size_t)(h->n + 1));
    h->y = malloc(sizeof(double) * (size_t)(h->n + 1));
    for (i = 0; i < r.rec.nrow; ++i) {
      h->t[i] = TTB_RECORD_AT(&r.rec, i, -1);
      h->y[i] = TTB_RECORD_AT(&r.rec, i, 0);
    }
    ttb_recorder_free(&r);
  }
  if (rc != TTB_OK) fprintf(stderr, "simulate %s: %s\n", m->name, err.msg);
  free(x);
  return rc;
}

int simulate(const ttb_model *m, const double *p, const double *x0, double t_end,
             const ttb_integrate_opts *o, int out, history *h) {
  ttb_error err;
  double *w = ttb_work_new(m, p, NULL, &err);
  int rc;
  if (!w) {
    fprintf(stderr, "simulate %s: %s\n", m->name, err.msg);
    memset(h, 0, sizeof *h);
    return err.status;
  }
  rc = simulate_with(m, p, w, x0, t_end, o, out, h);
  free(w);
  return rc;
}

void history_free(history *h) {
  free(h->t);
  free(h->y);
  memset(h, 0, sizeof *h);
}

double history_max_abs(const history *h) {
  double m = 0;
  int i;
  for (i = 0; i < h->n; ++i)
    if (fabs(h->y[i]) > m) m = fabs(h->y[i]);
  return m;
}
