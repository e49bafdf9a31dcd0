/* ttb_recorder.c: a model instance's outputs into a time history. */
#include "ttb_recorder.h"

#include <stdlib.h>
#include <string.h>

int ttb_recorder_init(ttb_recorder *r, const ttb_instance *in, const int *cols, int ncol,
                      long reserve, ttb_error *err) {
  const ttb_model *m = in->model;
  int i, n = cols ? ncol : m->ny;
  memset(r, 0, sizeof *r);
  r->in = in;
  r->ncol = n;
  r->cols = malloc(sizeof(int) * (size_t)(n + 1));
  r->names = malloc(sizeof(char *) * (size_t)(n + 1));
  r->units = malloc(sizeof(char *) * (size_t)(n + 1));
  r->y = malloc(sizeof(double) * (size_t)(m->ny + 1));
  r->y0 = malloc(sizeof(double) * (size_t)(m->ny + 1));
  r->row = malloc(sizeof(double) * (size_t)(n + 1));
  if (!r->cols || !r->names || !r->units || !r->y || !r->y0 || !r->row) {
    ttb_recorder_free(r);
    return ttb_fail(err, TTB_ENOMEM, "model %s: no memory to record its outputs", m->name);
  }
  for (i = 0; i < n; i++) {
    r->cols[i] = cols ? cols[i] : i;
    r->names[i] = m->output_names[r->cols[i]];
    r->units[i] = m->output_units[r->cols[i]];
  }
  return ttb_history_init(&r->rec, n, r->names, r->units, reserve, err);
}

int ttb_recorder_init_summary(ttb_recorder *r, const ttb_instance *in, const int *cols,
                              int ncol, ttb_summary_stat *summary, ttb_error *err) {
  int i, rc = ttb_recorder_init(r, in, cols, ncol, 1, err);
  if (rc) return rc;
  r->summary = summary;
  for (i = 0; i < r->ncol; i++) ttb_summary_start(&summary[i]);
  return 0;
}

void ttb_recorder_finish(ttb_recorder *r) {
  int i;
  for (i = 0; r->summary && i < r->ncol; i++) ttb_summary_finish(&r->summary[i]);
}

int ttb_recorder_output(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  ttb_recorder *r = ctx;
  const ttb_model *m = r->in->model;
  int i, rc = m->outputs(t, x, xdot, r->in->p, r->in->w, r->y);
  if (rc)
    return ttb_fail(err, TTB_EMODEL, "model %s: outputs failed with code %d at t = %.10g s",
                    m->name, rc, t);
  if (r->count++ == 0) memcpy(r->y0, r->y, sizeof(double) * (size_t)m->ny);
  for (i = 0; i < m->ny; i++)
    if (m->output_relative[i]) r->y[i] -= r->y0[i];
  for (i = 0; i < r->ncol; i++) r->row[i] = r->y[r->cols[i]];
  if (!r->summary) return ttb_history_append(&r->rec, t, r->row, err);
  for (i = 0; i < r->ncol; i++) ttb_summary_add(&r->summary[i], t, r->row[i]);
  return 0;
}

void ttb_recorder_free(ttb_recorder *r) {
  ttb_history_free(&r->rec);
  free(r->cols);
  free(r->names);
  free(r->units);
  free(r->y);
  free(r->y0);
  free(r->row);
  memset(r, 0, sizeof *r);
}
