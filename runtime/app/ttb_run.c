/* ttb_run.c: the run job: the options checked and applied to an instance,
   one crossing (ttb_simulate) into a recorder, the results written. */
#include "ttb_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ttb_bridge_modes.h"
#include "ttb_comfort.h"
#include "ttb_csv.h"
#include "ttb_event_log.h"
#include "ttb_fs.h"
#include "ttb_instance.h"
#include "ttb_names.h"
#include "ttb_plot.h"
#include "ttb_recorder.h"
#include "ttb_simulate.h"
#include "ttb_summary.h"

void ttb_run_defaults(ttb_run_opts *o) {
  memset(o, 0, sizeof *o);
  ttb_integrate_defaults(&o->integ);
  o->out_dir = "out";
  o->log = stdout;
}

/* cols[0..*n) = the outputs named in the comma-separated list. */
static int output_columns(const ttb_model *m, const char *list, int *cols, int *n,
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
      char name[256], tail[TTB_DID_YOU_MEAN_MAX];
      snprintf(name, sizeof name, "%.*s", (int)len, s);
      return ttb_fail(err, TTB_EINVAL, "model %s has no output '%s'%s", m->name, name,
                      ttb_did_you_mean(name, m->output_names, m->ny, NULL, tail, sizeof tail));
    }
    if (*n < m->ny) cols[(*n)++] = found;
    s += len;
    if (*s == ',') s++;
  }
  return 0;
}

/* The name before '=' of assignment "NAME=..." into buf (size bytes). */
static const char *name_of(const char *assignment, char *buf, size_t size) {
  snprintf(buf, size, "%.*s", (int)strcspn(assignment, "="), assignment);
  return buf;
}

/* TTB_EINVAL when two of items[0..n) ("NAME=...", from option opt) name
   the same NAME: the later would silently replace the earlier. */
static int given_twice(const char *opt, const char *const *items, int n, ttb_error *err) {
  char a[256], b[256];
  int i, k;
  for (i = 0; i < n; i++)
    for (k = 0; k < i; k++)
      if (strcmp(name_of(items[i], a, sizeof a), name_of(items[k], b, sizeof b)) == 0)
        return ttb_fail(err, TTB_EINVAL, "%s %s is given twice (%.200s and %.200s): give it once",
                        opt, a, items[k], items[i]);
  return 0;
}

/* TTB_EINVAL when an override sets a parameter that a bridge's mode files
   provide (ttb_bridge_modes_param): the files would silently replace it. */
static int set_by_modes(const ttb_run_opts *o, ttb_error *err) {
  char bridge[256], param[256];
  int i, k;
  for (i = 0; i < o->nmodes; i++)
    for (k = 0; k < o->nsets; k++)
      if (ttb_bridge_modes_param(name_of(o->modes[i], bridge, sizeof bridge),
                                 name_of(o->sets[k], param, sizeof param)))
        return ttb_fail(err, TTB_EINVAL, "--set %.200s: parameter %s of bridge %s is given by "
                        "its mode files (--modes %.200s): change it there, or drop the --set",
                        o->sets[k], param, bridge, o->modes[i]);
  return 0;
}

/* The instance set up for the run: overrides, input profiles, bridge modes. */
static int prepare(ttb_instance *in, const ttb_run_opts *o, ttb_error *err) {
  int i, rc;
  if ((rc = given_twice("--input", o->inputs, o->ninputs, err)) ||
      (rc = given_twice("--modes", o->modes, o->nmodes, err)))
    return rc;
  for (i = 0; i < o->nsets; i++)
    if ((rc = ttb_instance_assign(in, o->sets[i], err))) return rc;
  if ((rc = set_by_modes(o, err))) return rc;
  for (i = 0; i < o->ninputs; i++)
    if ((rc = ttb_instance_input_assign(in, o->inputs[i], err))) return rc;
  for (i = 0; i < o->nmodes; i++)
    if ((rc = ttb_instance_modes_assign(in, o->modes[i], err))) return rc;
  return 0;
}

/* Room to reserve for the recorded rows (the history grows beyond it). */
static long expected_rows(double t_end, const ttb_integrate_opts *io) {
  double rows = io->out_dt > 0.0 ? t_end / io->out_dt + 2 : TTB_SIMULATE_OUTPUTS + 2;
  return (long)fmin(rows, 1e6);
}

/* What the run keeps while it integrates (the ready hook's and sink's ctx). */
typedef struct run_state {
  const ttb_run_opts *o;
  ttb_recorder r;
  ttb_event_log events;
} run_state;

/* ttb_simulate's ready hook: the input profiles and a warning on unstable
   modes on the log, the recorder sized to the end time, the event log (its
   init evaluates the updated model), the run's line. */
static int ready(void *ctx, const ttb_instance *in, const ttb_simulate_start *st,
                 ttb_error *err) {
  run_state *rs = ctx;
  const ttb_run_opts *o = rs->o;
  const ttb_model *m = in->model;
  int i, rc;
  for (i = 0; o->log && i < m->ninput; i++) {
    double first, last;
    long n = ttb_instance_input_range(in, i, &first, &last);
    if (n) fprintf(o->log, "input %s: %ld samples, x = %g to %g m\n", m->input_names[i], n, first,
                   last);
  }
  if (st->unstable && o->log)
    fprintf(o->log, "warning: %s: the stiffness at the %s is indefinite: %d mode%s with "
            "omega^2 < 0 (lowest %g (rad/s)^2, growing like exp(%.3g t), t in s); the state "
            "is unstable (ttb modes lists them)\n", in->label,
            o->from_rest ? "initial state (rest)" : "static equilibrium", st->unstable,
            st->unstable == 1 ? "" : "s", st->omega2_min, sqrt(-st->omega2_min));
  if (o->log)
    fprintf(o->log, "%s: %s from t = 0 to %g s, %s\n", m->name,
            o->quasi_static ? "quasi-static" : ttb_stepper_name(st->integ->method), st->t_end,
            o->quasi_static ? "the static equilibrium at every output time"
            : o->from_rest  ? "from rest"
                            : "from static equilibrium");
  rc = ttb_recorder_init(&rs->r, in, NULL, 0, expected_rows(st->t_end, st->integ), err);
  if (rc || (rc = ttb_event_log_init(&rs->events, in, err))) return rc;
  if (rs->events.n) st->integ->events = &rs->events.events;
  return 0;
}

static int record(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  return ttb_recorder_output(&((run_state *)ctx)->r, t, x, xdot, err);
}

/* The comfort table of the columns comfort[0..ncomfort) into c. */
static int judge_comfort(const ttb_history *rec, const ttb_summary_stat *st, const int *comfort,
                         int ncomfort, ttb_comfort *c, ttb_error *err) {
  int k, rc;
  for (k = 0; k < ncomfort; k++)
    if ((rc = ttb_comfort_compute(rec, comfort[k], &st[comfort[k]], &c[k], err))) return rc;
  return 0;
}

/* The CSV, the summary, the comfort table and the plot of a run, replaced
   together (ttb_fileset): a plot or comfort table that is not written
   (--no-plot, no gnuplot, no --comfort) removes the old one. */
static int write_results(const ttb_model *m, const ttb_run_opts *o, const ttb_history *rec,
                         const ttb_event_log *events, const int *cols, int ncols,
                         const int *comfort, int ncomfort, ttb_error *err) {
  char csv[300], summary[300], png[300], judged[300], evcsv[300], path[8192];
  const char *stale[] = {png, judged, evcsv, NULL};
  ttb_summary_stat *st = malloc(sizeof *st * (size_t)m->ny);
  ttb_comfort *c = malloc(sizeof *c * (size_t)(ncomfort ? ncomfort : 1));
  ttb_fileset fs;
  int rc, plotted = 0;
  snprintf(csv, sizeof csv, "%s.csv", m->name);
  snprintf(summary, sizeof summary, "%s_summary.csv", m->name);
  snprintf(png, sizeof png, "%s.png", m->name);
  snprintf(judged, sizeof judged, "%s_comfort.csv", m->name);
  snprintf(evcsv, sizeof evcsv, "%s_events.csv", m->name);
  if (!st || !c) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory writing results");
    goto done;
  }
  ttb_summary_compute(rec, st);
  if ((rc = judge_comfort(rec, st, comfort, ncomfort, c, err))) goto done;
  if ((rc = ttb_fileset_open(&fs, o->out_dir, err))) goto done;
  if (ttb_fileset_path(&fs, csv, path, sizeof path) ||
      (rc = ttb_csv_write(path, rec, err)))
    goto fail;
  if (ttb_fileset_path(&fs, summary, path, sizeof path) ||
      (rc = ttb_summary_write(path, rec, st, err)))
    goto fail;
  if (ncomfort && (ttb_fileset_path(&fs, judged, path, sizeof path) ||
                   (rc = ttb_comfort_write(path, rec, c, ncomfort, err))))
    goto fail;
  if (events->n && (ttb_fileset_path(&fs, evcsv, path, sizeof path) ||
                    (rc = ttb_event_log_write(path, events, err))))
    goto fail;
  if (!o->no_plot && !ttb_fileset_path(&fs, png, path, sizeof path)) {
    rc = ttb_plot(path, rec, ncols ? cols : NULL, ncols, m->name, err);
    plotted = rc == 0;
    if (rc == TTB_ENOGNUPLOT) {
      fprintf(o->log ? o->log : stderr, "warning: %s\n", err ? err->msg : "gnuplot not found");
      ttb_error_clear(err);
      rc = 0;
    }
    if (rc) goto fail;
  }
  if ((rc = ttb_fileset_commit(&fs, stale, err))) goto done;
  if (o->log) {
    fprintf(o->log, "wrote %s/%s (%ld rows)\nwrote %s/%s\n", o->out_dir, csv, rec->nrow,
            o->out_dir, summary);
    ttb_summary_print(o->log, rec, st);
    if (ncomfort) {
      fprintf(o->log, "wrote %s/%s\n", o->out_dir, judged);
      ttb_comfort_print(o->log, rec, c, ncomfort);
    }
    if (events->n) {
      fprintf(o->log, "wrote %s/%s\n", o->out_dir, evcsv);
      ttb_event_log_print(o->log, events);
    }
    if (plotted) fprintf(o->log, "wrote %s/%s\n", o->out_dir, png);
  }
  goto done;
fail:
  if (!rc) rc = ttb_fail(err, TTB_EIO, "cannot write into %s", o->out_dir);
  ttb_fileset_abort(&fs);
done:
  free(st);
  free(c);
  return rc;
}

int ttb_run(const ttb_model *m, const ttb_run_opts *o, ttb_error *err) {
  run_state rs;
  ttb_simulate_opts so;
  ttb_integrate_stats stats;
  ttb_instance *in;
  int *cols, ncols = 0, ncomfort = 0, i, rc;
  clock_t c0;

  if (m->ny == 0) return ttb_fail(err, TTB_EINVAL, "model %s has no outputs", m->name);
  if (o->quasi_static && o->from_rest)
    return ttb_fail(err, TTB_EINVAL, "--quasi-static is a sequence of static equilibria: it "
                    "cannot start from rest (--from-rest)");
  memset(&rs, 0, sizeof rs);
  rs.o = o;
  if (!(in = ttb_instance_new(m, err))) return TTB_ENOMEM;
  if (!(cols = malloc(sizeof(int) * 2 * (size_t)m->ny))) { /* plotted, then comfort */
    ttb_instance_free(in);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for model %s", m->name);
  }
  if (o->plot && (rc = output_columns(m, o->plot, cols, &ncols, err))) goto done;
  if (o->comfort && (rc = output_columns(m, o->comfort, cols + m->ny, &ncomfort, err))) goto done;
  for (i = 0; i < ncomfort; i++)
    if (strcmp(m->output_units[cols[m->ny + i]], "m/s^2") != 0) {
      rc = ttb_fail(err, TTB_EINVAL, "--comfort %s: %s is in %s, and comfort is judged on a "
                    "car-body acceleration in m/s^2", o->comfort, m->output_names[cols[m->ny + i]],
                    m->output_units[cols[m->ny + i]]);
      goto done;
    }
  if ((rc = prepare(in, o, err))) goto done;
  ttb_simulate_defaults(&so);
  so.integ = o->integ;
  so.t_end = o->t_end;
  so.from_rest = o->from_rest;
  so.quasi_static = o->quasi_static;
  so.outputs = TTB_SIMULATE_OUTPUTS;
  so.ready = ready;
  c0 = clock();
  if ((rc = ttb_simulate(in, &so, record, &rs, &stats, err))) goto done;
  ttb_event_log_finish(&rs.events, in->t_end);
  if (o->log) {
    if (o->quasi_static)
      fprintf(o->log, "%ld static equilibria, %ld Newton iterations", stats.steps, stats.nrhs);
    else
      fprintf(o->log, "%ld steps, %ld rejected, %ld rhs calls", stats.steps, stats.rejected,
              stats.nrhs);
    if (stats.njac) fprintf(o->log, ", %ld Jacobians, %ld factorisations", stats.njac,
                            stats.nsetup);
    if (o->integ.method == ttb_newmark || o->integ.method == ttb_hht)
      fprintf(o->log, ", largest local error estimate %.3g (1 = the tolerances)", stats.err_est_max);
    fprintf(o->log, ", %.3g s CPU\n", (double)(clock() - c0) / CLOCKS_PER_SEC);
  }
  rc = write_results(m, o, &rs.r.rec, &rs.events, cols, ncols, cols + m->ny, ncomfort, err);
done:
  ttb_event_log_free(&rs.events);
  ttb_recorder_free(&rs.r);
  ttb_instance_free(in);
  free(cols);
  return rc;
}
