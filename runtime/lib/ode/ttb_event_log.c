/* ttb_event_log.c: the intervals of a run in which event outputs were not positive. */
#include "ttb_event_log.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"

static int eval(void *ctx, double t, const double *x, const double *xdot, double *g,
                ttb_error *err) {
  ttb_event_log *log = ctx;
  const ttb_instance *in = log->in;
  const ttb_model *m = in->model;
  int i, rc;
  if ((rc = m->outputs(t, x, xdot, in->p, in->w, log->y)))
    return ttb_fail(err, TTB_EMODEL, "model %s: outputs failed with code %d at t = %.10g s",
                    m->name, rc, t);
  for (i = 0; i < log->n; i++) g[i] = log->y[log->cols[i]];
  return 0;
}

static int push(ttb_event_log *log, int output, double t_down, ttb_error *err) {
  if (log->niv == log->cap) {
    long cap = log->cap ? 2 * log->cap : 16;
    ttb_event_interval *iv = realloc(log->iv, sizeof *iv * (size_t)cap);
    if (!iv) return ttb_fail(err, TTB_ENOMEM, "out of memory for %ld events", cap);
    log->iv = iv, log->cap = cap;
  }
  log->iv[log->niv].output = output;
  log->iv[log->niv].t_down = t_down;
  log->iv[log->niv].t_up = NAN;
  log->iv[log->niv].open = 0;
  log->niv++;
  return 0;
}

static int crossed(void *ctx, int i, double t, int direction, ttb_error *err) {
  ttb_event_log *log = ctx;
  long k;
  if (direction < 0) return push(log, i, t, err);
  for (k = log->niv - 1; k >= 0; k--) /* the interval of output i still open */
    if (log->iv[k].output == i && isnan(log->iv[k].t_up)) {
      log->iv[k].t_up = t;
      return 0;
    }
  return 0;
}

int ttb_event_log_init(ttb_event_log *log, const ttb_instance *in, ttb_error *err) {
  const ttb_model *m = in->model;
  int i, rc;
  memset(log, 0, sizeof *log);
  log->in = in;
  for (i = 0; m->output_event && i < m->ny; i++) log->n += m->output_event[i] != 0;
  if (!log->n) return 0;
  log->cols = malloc(sizeof(int) * (size_t)log->n);
  log->y = malloc(sizeof(double) * (size_t)(m->ny + m->nx));
  if (!log->cols || !log->y) {
    ttb_event_log_free(log);
    return ttb_fail(err, TTB_ENOMEM, "model %s: out of memory for its events", m->name);
  }
  log->xdot_scratch = log->y + m->ny;
  log->n = 0;
  for (i = 0; i < m->ny; i++)
    if (m->output_event[i]) log->cols[log->n++] = i;
  log->events.n = log->n;
  log->events.eval = eval;
  log->events.crossed = crossed;
  log->events.ctx = log;
  /* an output already not positive at t = 0 starts an interval there */
  if ((rc = m->rhs(0.0, in->x0, in->p, in->w, log->xdot_scratch)) ||
      (rc = m->outputs(0.0, in->x0, log->xdot_scratch, in->p, in->w, log->y))) {
    ttb_event_log_free(log);
    return ttb_fail(err, TTB_EMODEL, "model %s: the event outputs cannot be evaluated at t = 0 "
                    "(code %d)", m->name, rc);
  }
  for (i = 0; i < log->n; i++)
    if (!(log->y[log->cols[i]] > 0.0) && (rc = push(log, i, 0.0, err))) {
      ttb_event_log_free(log);
      return rc;
    }
  return 0;
}

void ttb_event_log_finish(ttb_event_log *log, double t_end) {
  long k;
  log->t_end = t_end;
  for (k = 0; k < log->niv; k++)
    if (isnan(log->iv[k].t_up)) log->iv[k].open = 1;
}

void ttb_event_log_free(ttb_event_log *log) {
  free(log->cols);
  free(log->y);
  free(log->iv);
  memset(log, 0, sizeof *log);
}

static double end_of(const ttb_event_log *log, const ttb_event_interval *iv) {
  return iv->open ? log->t_end : iv->t_up;
}

int ttb_event_log_write(const char *path, const ttb_event_log *log, ttb_error *err) {
  const ttb_model *m = log->in->model;
  ttb_atomic a;
  long k;
  int rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("output,from [s],to [s],duration [s]\n", a.fp);
  for (k = 0; k < log->niv; k++) {
    const ttb_event_interval *iv = &log->iv[k];
    fprintf(a.fp, "%s,%.10g,", m->output_names[log->cols[iv->output]], iv->t_down);
    if (!iv->open) fprintf(a.fp, "%.10g", iv->t_up);
    fprintf(a.fp, ",%.10g\n", end_of(log, iv) - iv->t_down);
  }
  return ttb_atomic_commit(&a, err);
}

void ttb_event_log_print(FILE *fp, const ttb_event_log *log) {
  const ttb_model *m = log->in->model;
  int i;
  for (i = 0; i < log->n; i++) {
    long k, count = 0;
    double first = NAN, longest = 0.0, total = 0.0;
    for (k = 0; k < log->niv; k++) {
      const ttb_event_interval *iv = &log->iv[k];
      double d;
      if (iv->output != i) continue;
      d = end_of(log, iv) - iv->t_down;
      if (!count++) first = iv->t_down;
      longest = fmax(longest, d);
      total += d;
    }
    if (count)
      fprintf(fp, "%s <= 0: %ld time%s, first at t = %.6g s, longest %.4g ms, in all %.4g ms\n",
              m->output_names[log->cols[i]], count, count == 1 ? "" : "s", first,
              1e3 * longest, 1e3 * total);
    else
      fprintf(fp, "%s > 0 throughout\n", m->output_names[log->cols[i]]);
  }
}
