#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

typedef struct recorder {
  const ttb_model *m;
  const double *p, *w;
  int out;
  double *y, y0;
  int started;
  history *h;
} recorder;

static int record(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  recorder *r = ctx;
  history *h = r->h;
  double v;
  (void)err;
  r->m->outputs(t, x, xdot, r->p, r->w, r->y);
  v = r->y[r->out];
  if (!r->started) {
    r->y0 = r->m->output_relative[r->out] ? v : 0.0;
    r->started = 1;
  }
  if (h->n == h->cap) {
    h->cap = h->cap ? 2 * h->cap : 1024;
    h->t = realloc(h->t, sizeof(double) * h->cap);
    h->y = realloc(h->y, sizeof(double) * h->cap);
  }
  h->t[h->n] = t;
  h->y[h->n] = v - r->y0;
  h->n++;
  return 0;
}

int simulate_with(const ttb_model *m, const double *p, const double *w, const double *x0,
                  double t_end, const ttb_integrate_opts *o, int out, history *h) {
  double *x = calloc(m->nx, sizeof(double));
  double *y = calloc(m->ny, sizeof(double));
  recorder r;
  ttb_error err = {0, ""};
  int rc = TTB_OK;
  memset(h, 0, sizeof *h);
  if (x0) memcpy(x, x0, sizeof(double) * m->nx);
  else rc = ttb_initial_state(m, p, w, 0.0, x, &err);
  r.m = m;
  r.p = p;
  r.w = w;
  r.out = out;
  r.y = y;
  r.started = 0;
  r.h = h;
  if (rc == TTB_OK) rc = ttb_integrate(m, p, w, 0.0, x, t_end, o, record, &r, NULL, &err);
  if (rc != TTB_OK) fprintf(stderr, "simulate %s: %s\n", m->name, err.msg);
  free(x);
  free(y);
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
