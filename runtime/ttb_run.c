/* ttb_run.c: the run job. */
#include "ttb_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ttb_csv.h"
#include "ttb_fs.h"
#include "ttb_names.h"
#include "ttb_params.h"
#include "ttb_plot.h"
#include "ttb_recorder.h"
#include "ttb_static.h"
#include "ttb_summary.h"

#define DEFAULT_OUTPUTS 1000 /* output intervals when none is asked for */

void ttb_run_defaults(ttb_run_opts *o) {
  memset(o, 0, sizeof *o);
  ttb_integrate_defaults(&o->integ);
  o->out_dir = "out";
  o->log = stdout;
}

/* cols[0..*n) = the outputs named in the comma-separated list. */
static int plot_columns(const ttb_model *m, const char *list, int *cols, int *n,
                        ttb_error *err) {
  const char *s = list;
  *n = 0;
  while (*s) {
    size_t len = strcspn(s, ",");
    int i, found = -1;
    for (i = 0; i < m->ny && found < 0; i++)
      if (strlen(m->output_names[i]) == len && strncmp(m->output_names[i], s, len) == 0)
        found = i;
    if (found < 0) {
      char name[256];
      snprintf(name, sizeof name, "%.*s", (int)len, s);
      i = ttb_closest_name(name, m->output_names, m->ny);
      return ttb_fail(err, TTB_EINVAL, "model %s has no output '%s'%s%s%s", m->name, name,
                      i >= 0 ? "; did you mean '" : "", i >= 0 ? m->output_names[i] : "",
                      i >= 0 ? "'?" : "");
    }
    if (*n < m->ny) cols[(*n)++] = found;
    s += len;
    if (*s == ',') s++;
  }
  return 0;
}

/* End time, initial state and the defaulted output schedule. */
static int prepare(const ttb_model *m, const ttb_run_opts *o, const double *p, const double *w,
                   double *t_end, double *x0, ttb_integrate_opts *io, ttb_error *err) {
  int rc;
  *t_end = o->t_end;
  if (*t_end == 0.0) {
    if (!m->duration)
      return ttb_fail(err, TTB_EINVAL, "model %s names no duration: give an end time (--t-end)",
                      m->name);
    if ((rc = m->duration(p, t_end)))
      return ttb_fail(err, TTB_EMODEL, "model %s: duration failed with code %d", m->name, rc);
  }
  if (!(*t_end > 0.0))
    return ttb_fail(err, TTB_EINVAL, "model %s: end time %g s must be positive", m->name,
                    *t_end);
  *io = o->integ;
  if (io->out_dt == 0.0 && io->out_every == 0) {
    if (ttb_stepper_adaptive(io->method))
      io->out_dt = *t_end / DEFAULT_OUTPUTS;
    else if (io->dt > 0.0)
      io->out_every = (long)fmax(1.0, floor(*t_end / io->dt / DEFAULT_OUTPUTS + 0.5));
  }
  if (o->from_rest) {
    memset(x0, 0, sizeof(double) * (size_t)m->nx);
    return 0;
  }
  return ttb_initial_state(m, p, w, 0.0, x0, err);
}

static int write_results(const ttb_model *m, const ttb_run_opts *o, const ttb_record *rec,
                         const int *cols, int ncols, ttb_error *err) {
  size_t len = strlen(o->out_dir) + strlen(m->name) + 32;
  char *path = malloc(len);
  ttb_summary_stat *st = malloc(sizeof *st * (size_t)m->ny);
  int rc;
  if (!path || !st) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory writing results");
    goto done;
  }
  if ((rc = ttb_mkdirs(o->out_dir, err))) goto done;
  snprintf(path, len, "%s/%s.csv", o->out_dir, m->name);
  if ((rc = ttb_csv_write(path, rec, err))) goto done;
  if (o->log) fprintf(o->log, "wrote %s (%ld rows)\n", path, rec->nrow);
  ttb_summary_compute(rec, st);
  snprintf(path, len, "%s/%s_summary.csv", o->out_dir, m->name);
  if ((rc = ttb_summary_write(path, rec, st, err))) goto done;
  if (o->log) {
    fprintf(o->log, "wrote %s\n", path);
    ttb_summary_print(o->log, rec, st);
  }
  snprintf(path, len, "%s/%s.png", o->out_dir, m->name);
  rc = ttb_plot(path, rec, ncols ? cols : NULL, ncols, m->name, err);
  if (rc == TTB_ENOGNUPLOT) {
    fprintf(o->log ? o->log : stderr, "warning: %s\n", err ? err->msg : "gnuplot not found");
    ttb_error_clear(err);
    rc = 0;
  } else if (rc == 0 && o->log) {
    fprintf(o->log, "wrote %s\n", path);
  }
done:
  free(path);
  free(st);
  return rc;
}

int ttb_run(const ttb_model *m, const ttb_run_opts *o, ttb_error *err) {
  ttb_recorder r;
  ttb_integrate_opts io;
  ttb_integrate_stats stats;
  double *p, *w, *x0, t_end;
  int *cols, ncols = 0, i, rc;
  clock_t c0;

  if (m->ny == 0) return ttb_fail(err, TTB_EINVAL, "model %s has no outputs", m->name);
  memset(&r, 0, sizeof r);
  p = malloc(sizeof(double) * (size_t)(m->np + m->nwork + m->nx));
  cols = malloc(sizeof(int) * (size_t)m->ny);
  if (!p || !cols) {
    free(p);
    free(cols);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for model %s", m->name);
  }
  w = p + m->np;
  x0 = w + m->nwork;

  ttb_params_defaults(m, p);
  for (i = 0; i < o->nsets; i++)
    if ((rc = ttb_params_set(m, p, o->sets[i], err))) goto done;
  if (o->plot && (rc = plot_columns(m, o->plot, cols, &ncols, err))) goto done;
  if ((rc = m->precompute(p, w))) {
    rc = ttb_model_fail(err, m, "precompute", rc, "for these parameters");
    goto done;
  }
  if ((rc = prepare(m, o, p, w, &t_end, x0, &io, err))) goto done;

  rc = ttb_recorder_init(&r, m, p, w, NULL, 0,
                         io.out_dt > 0.0 ? (long)(t_end / io.out_dt) + 2 : DEFAULT_OUTPUTS + 2, err);
  if (rc) goto done;
  if (o->log)
    fprintf(o->log, "%s: %s from t = 0 to %g s, %s\n", m->name, ttb_stepper_name(io.method),
            t_end, o->from_rest ? "from rest" : "from static equilibrium");
  c0 = clock();
  rc = ttb_integrate(m, p, w, 0.0, x0, t_end, &io, ttb_recorder_output, &r, &stats, err);
  if (rc) goto done;
  if (o->log)
    fprintf(o->log, "%ld steps, %ld rejected, %ld rhs calls, %.3g s CPU\n", stats.steps,
            stats.rejected, stats.nrhs, (double)(clock() - c0) / CLOCKS_PER_SEC);
  rc = write_results(m, o, &r.rec, cols, ncols, err);
done:
  ttb_recorder_free(&r);
  free(p);
  free(cols);
  return rc;
}
