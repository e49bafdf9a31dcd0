/* ttb_fit_problem.c: checking a fit description and reading its data. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_fit_problem.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_names.h"
#include "ttb_params.h"
#include "ttb_simulate.h"
#include "ttb_table.h"

#define MAX_SETS 64 /* overrides of one run */

typedef struct builder {
  ttb_fit_problem *pb;
  const ttb_fit_spec *spec;
  double *base;     /* defaults and fixed overrides */
  double *obs_t;    /* time of each observation (sample, at), else NAN */
  long cap_obs;
  unsigned char *run_features; /* per run: has feature observations */
  int cap_runs;
} builder;

const char *ttb_fit_stat_name(ttb_fit_stat s) {
  static const char *const names[] = {"sample", "at", "max_abs", "max", "min", "rms"};
  return (unsigned)s < sizeof names / sizeof *names ? names[s] : "?";
}

static int stat_of(const char *name) {
  int s;
  for (s = TTB_STAT_AT; s <= TTB_STAT_RMS; s++)
    if (strcmp(name, ttb_fit_stat_name((ttb_fit_stat)s)) == 0) return s;
  return -1;
}

static int param_index(const ttb_model *m, const char *where, const char *name, int *idx,
                       ttb_error *err) {
  char s[300];
  if ((*idx = ttb_param_index(m, name)) >= 0) return 0;
  return ttb_fail(err, TTB_EPARAM, "%s model %s has no parameter '%s'%s", where, m->name, name,
                  ttb_did_you_mean(name, m->param_names, m->np, NULL, s, sizeof s));
}

static int output_index(const ttb_model *m, const char *where, const char *name, int *idx,
                        ttb_error *err) {
  char s[300];
  int i;
  for (i = 0; i < m->ny; i++)
    if (strcmp(m->output_names[i], name) == 0) return *idx = i, 0;
  return ttb_fail(err, TTB_EINVAL, "%s model %s has no output '%s'%s", where, m->name, name,
                  ttb_did_you_mean(name, m->output_names, m->ny, NULL, s, sizeof s));
}

static int fitted(const ttb_fit_problem *pb, int index) {
  int k;
  for (k = 0; k < pb->nf; k++)
    if (pb->par[k].index == index) return 1;
  return 0;
}

static int params(builder *b, ttb_error *err) {
  ttb_fit_problem *pb = b->pb;
  const ttb_model *m = pb->m;
  const ttb_fit_spec *sp = b->spec;
  int k, j, rc;
  if (!(pb->par = calloc((size_t)sp->nparams, sizeof *pb->par)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  for (k = 0; k < sp->nparams; k++) {
    const ttb_fit_spec_param *s = &sp->params[k];
    ttb_fit_param *p = &pb->par[k];
    if ((rc = param_index(m, s->where, s->name, &p->index, err))) return rc;
    if (fitted(pb, p->index))
      return ttb_fail(err, TTB_EINVAL, "%s %s is fitted twice", s->where, s->name);
    for (p->col = -1, j = 0; j < m->nfit; j++)
      if (m->fit_params[j] == p->index) p->col = j;
    if (p->col < 0)
      return ttb_fail(err, TTB_EINVAL,
                      "%s parameter %s of model %s is not marked fit = true in the model file, "
                      "so no sensitivity dF/d%s is generated: mark it and regenerate",
                      s->where, s->name, m->name, s->name);
    p->name = m->param_names[p->index];
    p->start = s->start, p->lower = s->lower, p->upper = s->upper, p->log = s->log;
    pb->nf++;
  }
  ttb_params_defaults(m, b->base);
  for (k = 0; k < sp->nfixed; k++) {
    int i;
    if ((rc = param_index(m, sp->file, sp->fixed[k].name, &i, err))) return rc;
    if (fitted(pb, i))
      return ttb_fail(err, TTB_EINVAL, "%s: parameter %s is fitted and fixed", sp->file,
                      sp->fixed[k].name);
    b->base[i] = sp->fixed[k].value;
  }
  return 0;
}

/* The run with parameters base + overrides (idx, val)[0..n) over the rails
   of data set d (none: NULL), created when new. */
static int find_run(builder *b, const int *idx, const double *val, int n,
                    const ttb_fit_spec_data *d, int *run, ttb_error *err) {
  const ttb_rails *rails = d ? d->rails : NULL;
  ttb_fit_problem *pb = b->pb;
  const ttb_model *m = pb->m;
  char key[MAX_SETS * 40 + TTB_RAILS_TEXT] = "", label[MAX_SETS * 40 + TTB_RAILS_TEXT] = "";
  size_t kl = 0, ll = 0;
  int i, j, order[MAX_SETS], rc;
  ttb_fit_run *r;
  for (i = 0; i < n; i++) { /* by parameter index; a later override wins */
    for (j = i; j > 0 && idx[order[j - 1]] > idx[i]; j--) order[j] = order[j - 1];
    order[j] = i;
  }
  for (i = 0; i < n; i++) {
    int o = order[i];
    if (i + 1 < n && idx[order[i + 1]] == idx[o]) continue;
    kl += (size_t)snprintf(key + kl, sizeof key - kl, "%d=%.17g;", idx[o], val[o]);
    ll += (size_t)snprintf(label + ll, sizeof label - ll, "%s%s=%g", ll ? ", " : "",
                           m->param_names[idx[o]], val[o]);
  }
  if (rails) {
    char text[TTB_RAILS_TEXT];
    ttb_rails_text(rails, text, sizeof text);
    kl += (size_t)snprintf(key + kl, sizeof key - kl, "rails=%s;", text);
    ll += (size_t)snprintf(label + ll, sizeof label - ll, "%srails %s seed %llu", ll ? ", " : "",
                           rails->g.spectrum.name, (unsigned long long)rails->g.seed);
  }
  for (i = 0; i < pb->nruns; i++)
    if (strcmp(pb->runs[i].key, key) == 0) return *run = i, 0;
  if (pb->nruns == b->cap_runs) {
    int nc = b->cap_runs ? 2 * b->cap_runs : 8;
    ttb_fit_run *nr = realloc(pb->runs, sizeof *nr * (size_t)nc);
    unsigned char *nf = nr ? realloc(b->run_features, (size_t)nc) : NULL;
    if (nr) pb->runs = nr;
    if (!nf) return ttb_fail(err, TTB_ENOMEM, "out of memory");
    b->run_features = nf;
    b->cap_runs = nc;
  }
  r = &pb->runs[pb->nruns];
  memset(r, 0, sizeof *r);
  b->run_features[pb->nruns] = 0;
  r->p = malloc(sizeof(double) * (size_t)(m->np + 1));
  r->key = strdup(key);
  r->label = strdup(label[0] ? label : "defaults");
  if (rails) {
    r->rails = malloc(sizeof *r->rails);
    r->rails_where = strdup(d->where);
    if (!r->rails || !r->rails_where) return ttb_fail(err, TTB_ENOMEM, "out of memory");
    *r->rails = *rails;
  }
  *run = pb->nruns++;
  if (!r->p || !r->key || !r->label) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  memcpy(r->p, b->base, sizeof(double) * (size_t)m->np);
  for (i = 0; i < n; i++) r->p[idx[i]] = val[i];
  for (i = 0; i < pb->nf; i++) r->p[pb->par[i].index] = pb->par[i].start;
  if ((rc = ttb_end_time(m, r->p, b->spec->t_end, "solver { t_end = ... }", &r->t_end, err))) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    return ttb_fail(err, rc, "run (%s): %s", r->label, msg);
  }
  return 0;
}

static int add_obs(builder *b, const ttb_fit_obs *o, double t, ttb_error *err) {
  ttb_fit_problem *pb = b->pb;
  if (pb->nobs == b->cap_obs) {
    long nc = b->cap_obs ? 2 * b->cap_obs : 1024;
    ttb_fit_obs *no = realloc(pb->obs, sizeof *no * (size_t)nc);
    double *nt = no ? realloc(b->obs_t, sizeof *nt * (size_t)nc) : NULL;
    if (no) pb->obs = no;
    if (!nt) return ttb_fail(err, TTB_ENOMEM, "out of memory");
    b->obs_t = nt;
    b->cap_obs = nc;
  }
  pb->obs[pb->nobs] = *o;
  b->obs_t[pb->nobs++] = t;
  if (o->stat >= TTB_STAT_MAX_ABS) b->run_features[o->run] = 1;
  return 0;
}

/* The set = { ... } overrides of a data set into idx, val. */
static int data_sets(builder *b, const ttb_fit_spec_data *d, int *idx, double *val, int *n,
                     ttb_error *err) {
  int i, rc;
  if (d->nsets > MAX_SETS / 2)
    return ttb_fail(err, TTB_EINVAL, "%s more than %d overrides", d->where, MAX_SETS / 2);
  for (i = 0; i < d->nsets; i++) {
    if ((rc = param_index(b->pb->m, d->where, d->sets[i].name, &idx[i], err))) return rc;
    if (fitted(b->pb, idx[i]))
      return ttb_fail(err, TTB_EINVAL, "%s set: %s is fitted, it cannot be set", d->where,
                      d->sets[i].name);
    val[i] = d->sets[i].value;
  }
  *n = d->nsets;
  return 0;
}

static int column(const ttb_table *t, const ttb_fit_spec_data *d, const char *name,
                  const char *what, int *c, ttb_error *err) {
  if ((*c = ttb_table_column(t, name)) >= 0) return 0;
  return ttb_fail(err, TTB_EINVAL, "%s:%ld: no column '%s' (%s, asked for at %s)", t->file,
                  t->header_line, name, what, d->where);
}

/* A time history's units: the time column's `t [s]` (not for x1/L), the
   value column's the unit of the output it is compared with (mm is not
   fitted as m); TTB_EINVAL naming the header otherwise. */
static int history_units(const ttb_table *t, const ttb_model *m, int output, int position,
                         int cval, ttb_error *err) {
  char what[300];
  int rc;
  if (!position && (rc = ttb_table_check_unit(t, 0, "s", "the time", err))) return rc;
  snprintf(what, sizeof what, "output %s", m->output_names[output]);
  return ttb_table_check_unit(t, cval, m->output_units[output], what, err);
}

static int history(builder *b, int ds, const ttb_fit_spec_data *d, const ttb_table *t,
                   ttb_error *err) {
  const ttb_model *m = b->pb->m;
  int idx[MAX_SETS], n, run, cval, cw = -1, rc, position, k;
  double val[MAX_SETS], scale = 1.0, prev = -HUGE_VAL;
  long r;
  const char *h0 = t->header[0];
  ttb_fit_obs o;
  char where[512];
  memset(&o, 0, sizeof o);
  o.dataset = ds;
  o.stat = TTB_STAT_SAMPLE;
  if ((rc = output_index(m, d->where, d->output, &o.output, err)) ||
      (rc = data_sets(b, d, idx, val, &n, err)) ||
      (rc = find_run(b, idx, val, n, d, &run, err)))
    return rc;
  o.run = run;
  position = strcmp(h0, "x1/L") == 0;
  if (!position && ttb_table_column(t, "t") != 0 && ttb_table_column(t, "time") != 0)
    return ttb_fail(err, TTB_EINVAL, "%s: the first column, '%s', must be the time t [s] or the "
                    "position x1/L", ttb_table_where(t, -1, 0, where, sizeof where), h0);
  if (position) {
    int il, iv;
    if ((rc = param_index(m, d->where, d->length, &il, err)) ||
        (rc = param_index(m, d->where, d->speed, &iv, err)))
      return rc;
    if (fitted(b->pb, il) || fitted(b->pb, iv))
      return ttb_fail(err, TTB_EINVAL, "%s x1/L axis: %s and %s must not be fitted", d->where,
                      d->length, d->speed);
    scale = b->pb->runs[run].p[il] / b->pb->runs[run].p[iv];
  }
  if (d->column) rc = column(t, d, d->column, "the value column", &cval, err);
  else if ((cval = ttb_table_column(t, d->output)) < 0) {
    if (t->ncol < 2)
      return ttb_fail(err, TTB_EINVAL, "%s:%ld: only one column: no values for output %s",
                      t->file, t->header_line, d->output);
    cval = 1;
  }
  if (!rc && d->weights) rc = column(t, d, d->weights, "the weights column", &cw, err);
  if (!rc) rc = history_units(t, m, o.output, position, cval, err);
  if (rc) return rc;
  for (r = 0; r < t->nrow; r++) {
    double tt, w = 1.0;
    if ((rc = ttb_table_number(t, r, 0, &tt, err)) ||
        (rc = ttb_table_number(t, r, cval, &o.value, err)) ||
        (cw >= 0 && (rc = ttb_table_number(t, r, cw, &w, err))))
      return rc;
    tt *= scale;
    ttb_table_where(t, r, 0, where, sizeof where);
    if (!(tt > prev))
      return ttb_fail(err, TTB_EINVAL, "%s: time %g s is not after the previous one, %g s: "
                      "times must increase", where, tt, prev);
    if (tt < 0.0 || tt > b->pb->runs[run].t_end * (1.0 + 1e-12))
      return ttb_fail(err, TTB_EINVAL, "%s: time %g s lies outside the run, [0, %g] s", where,
                      tt, b->pb->runs[run].t_end);
    if (!(w >= 0.0))
      return ttb_fail(err, TTB_EINVAL, "%s: negative weight %g",
                      ttb_table_where(t, r, cw, where, sizeof where), w);
    prev = tt;
    o.weight = w * d->weight;
    o.line = t->line[r];
    if ((rc = add_obs(b, &o, tt, err))) return rc;
  }
  (void)k;
  return 0;
}

static const ttb_fit_quantity *quantity(const ttb_fit_spec_data *d, const char *q) {
  int i;
  for (i = 0; i < d->nquantities; i++)
    if (strcmp(d->quantities[i].quantity, q) == 0) return &d->quantities[i];
  return NULL;
}

/* Without a quantities table: "<output>_max" is max |output|, "<output>_rms" its RMS. */
static int default_quantity(const ttb_model *m, const char *q, int *out, int *stat) {
  static const char *const suffix[] = {"_max", "_rms"};
  int s, i;
  size_t n = strlen(q);
  for (s = 0; s < 2; s++) {
    size_t sl = strlen(suffix[s]);
    if (n <= sl || strcmp(q + n - sl, suffix[s]) != 0) continue;
    for (i = 0; i < m->ny; i++)
      if (strlen(m->output_names[i]) == n - sl && strncmp(m->output_names[i], q, n - sl) == 0) {
        *out = i;
        *stat = s ? TTB_STAT_RMS : TTB_STAT_MAX_ABS;
        return 1;
      }
  }
  return 0;
}

static int ignored(const ttb_fit_spec_data *d, const char *col) {
  int i;
  for (i = 0; i < d->nignore; i++)
    if (strcmp(d->ignore[i], col) == 0) return 1;
  return 0;
}

/* Each column of a features table: what it does. */
enum { COL_OTHER, COL_QUANTITY, COL_VALUE, COL_WEIGHT, COL_TIME, COL_SELECT, COL_PARAM };

/* What column c of a curve's table does: the values (column y), the grid
   (column x: parameter param = scale x), a selected column (which sets the
   parameter it names), a parameter (named so, its unit aside), or nothing. */
static int curve_role(builder *b, const ttb_fit_spec_data *d, const ttb_table *t, int c,
                      int *role, int *pidx, double *pscale, ttb_error *err) {
  const ttb_model *m = b->pb->m;
  const ttb_fit_colmap *x = &d->columns[0];
  char name[256], where[512];
  int i, xp, rc;
  snprintf(name, sizeof name, "%.*s", (int)strcspn(t->header[c], " ["), t->header[c]);
  *role = COL_OTHER;
  *pscale = 1.0;
  *pidx = ttb_param_index(m, name);
  if ((rc = param_index(m, d->where, x->param, &xp, err))) return rc;
  if (c == ttb_table_column(t, d->column)) {
    *role = COL_VALUE;
    return 0;
  }
  for (i = 0; i < d->nselect; i++)
    if (strcmp(d->select[i].name, name) == 0) {
      *role = COL_SELECT, *pscale = d->select[i].value;
      return 0;
    }
  if (c == ttb_table_column(t, x->column)) *role = COL_PARAM, *pidx = xp, *pscale = x->scale;
  else if (*pidx >= 0 && *pidx != xp) *role = COL_PARAM;
  if (*role == COL_PARAM && fitted(b->pb, *pidx))
    return ttb_fail(err, TTB_EINVAL, "%s: sets parameter %s, which is fitted",
                    ttb_table_where(t, -1, c, where, sizeof where), m->param_names[*pidx]);
  return 0;
}

static int features(builder *b, int ds, const ttb_fit_spec_data *d, const ttb_table *t,
                    ttb_error *err) {
  const ttb_model *m = b->pb->m;
  int *role = calloc((size_t)t->ncol, sizeof(int)), *pidx = calloc((size_t)t->ncol, sizeof(int));
  double *pscale = calloc((size_t)t->ncol, sizeof(double));
  int c, i, rc = 0, cq = -1, cv = -1, cmsg;
  long r;
  char where[512];
  if (!role || !pidx || !pscale) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
    goto done;
  }
  for (c = 0; c < t->ncol && !rc; c++) {
    const char *h = t->header[c];
    pscale[c] = 1.0;
    if (d->curve) {
      if ((rc = curve_role(b, d, t, c, &role[c], &pidx[c], &pscale[c], err)) == 0 &&
          role[c] == COL_VALUE)
        cv = c;
    } else if (strcmp(h, "quantity") == 0) role[c] = COL_QUANTITY, cq = c;
    else if (strcmp(h, "value") == 0) role[c] = COL_VALUE, cv = c;
    else if (strcmp(h, "weight") == 0) role[c] = COL_WEIGHT;
    else if (strcmp(h, "time") == 0) role[c] = COL_TIME;
    else if (ignored(d, h)) role[c] = COL_OTHER;
    else {
      for (i = 0; i < d->nselect && strcmp(d->select[i].name, h) != 0; i++) {}
      if (i < d->nselect) {
        role[c] = COL_SELECT, pscale[c] = d->select[i].value;
        continue;
      }
      for (i = 0; i < d->ncolumns && strcmp(d->columns[i].column, h) != 0; i++) {}
      role[c] = COL_PARAM;
      if (i < d->ncolumns) pscale[c] = d->columns[i].scale;
      if ((pidx[c] = ttb_param_index(m, i < d->ncolumns ? d->columns[i].param : h)) < 0) {
        char s[300];
        const char *pn = i < d->ncolumns ? d->columns[i].param : h;
        rc = ttb_fail(err, TTB_EPARAM, "%s: model %s has no parameter '%s'%s (map the column "
                      "with columns = { %s = \"param\" } or ignore it, at %s)",
                      ttb_table_where(t, -1, c, where, sizeof where), m->name, pn,
                      ttb_did_you_mean(pn, m->param_names, m->np, NULL, s, sizeof s), h, d->where);
      } else if (fitted(b->pb, pidx[c])) {
        rc = ttb_fail(err, TTB_EINVAL, "%s: sets parameter %s, which is fitted",
                      ttb_table_where(t, -1, c, where, sizeof where), m->param_names[pidx[c]]);
      }
    }
  }
  for (i = 0; i < d->nselect && !rc; i++)
    if (ttb_table_column(t, d->select[i].name) < 0)
      rc = column(t, d, d->select[i].name, "select", &c, err);
  if (!rc && d->curve) rc = column(t, d, d->columns[0].column, "the grid, x", &c, err);
  if (!rc && d->curve) rc = column(t, d, d->column, "the statistic, y", &c, err);
  if (!rc && cq < 0 && !d->curve) rc = column(t, d, "quantity", "the quantity measured", &c, err);
  if (!rc && cv < 0) rc = column(t, d, "value", "the measured value", &c, err);
  for (i = 0; i < d->nquantities && !rc; i++) {
    int o;
    if ((rc = output_index(m, d->where, d->quantities[i].output, &o, err))) break;
    if (stat_of(d->quantities[i].stat) < 0)
      rc = ttb_fail(err, TTB_EINVAL, "%s quantity %s: unknown statistic '%s' (max_abs, max, min, "
                    "rms, at)", d->where, d->quantities[i].quantity, d->quantities[i].stat);
  }
  cmsg = cq >= 0 ? cq : cv; /* the column a row's message names */
  for (r = 0; r < t->nrow && !rc; r++) {
    int idx[MAX_SETS], n, keep = 1;
    double val[MAX_SETS], tt = NAN, w = 1.0, x;
    const char *qn = d->curve ? d->quantities[0].quantity : ttb_table_text(t, r, cq);
    const ttb_fit_quantity *q = d->curve ? &d->quantities[0] : quantity(d, qn);
    ttb_fit_obs o;
    memset(&o, 0, sizeof o);
    o.dataset = ds;
    if (d->nquantities) {
      if (!q) continue;
      output_index(m, d->where, q->output, &o.output, NULL);
      o.stat = (ttb_fit_stat)stat_of(q->stat);
      tt = q->time;
    } else {
      int s;
      if (!default_quantity(m, qn, &o.output, &s)) {
        rc = ttb_fail(err, TTB_EINVAL, "%s: quantity '%s' is not <output>_max or <output>_rms of "
                      "model %s; map it with quantities = { %s = { \"output\", \"stat\" } }",
                      ttb_table_where(t, r, cmsg, where, sizeof where), qn, m->name, qn);
        break;
      }
      o.stat = (ttb_fit_stat)s;
    }
    if ((rc = data_sets(b, d, idx, val, &n, err))) break;
    for (c = 0; c < t->ncol && !rc; c++) {
      if (role[c] == COL_OTHER || role[c] == COL_QUANTITY) continue;
      if ((rc = ttb_table_number(t, r, c, &x, err))) break;
      if (role[c] == COL_VALUE) o.value = x;
      else if (role[c] == COL_WEIGHT) w = x;
      else if (role[c] == COL_TIME) tt = x;
      else if (role[c] == COL_SELECT) {
        keep &= x == pscale[c];
        if (d->curve && pidx[c] >= 0 && n < MAX_SETS) idx[n] = pidx[c], val[n++] = x;
      }
      else if (n < MAX_SETS) idx[n] = pidx[c], val[n++] = x * pscale[c];
    }
    if (rc || !keep) continue;
    if ((rc = find_run(b, idx, val, n, d, &o.run, err))) break;
    if (o.stat == TTB_STAT_AT &&
        !(tt >= 0.0 && tt <= b->pb->runs[o.run].t_end * (1.0 + 1e-12))) {
      rc = ttb_fail(err, TTB_EINVAL, "%s: quantity %s: time %g s lies outside the run, [0, %g] s",
                    ttb_table_where(t, r, cmsg, where, sizeof where), qn, tt,
                    b->pb->runs[o.run].t_end);
      break;
    }
    o.weight = w * d->weight;
    if (d->relative) {
      if (!(o.value != 0.0)) {
        rc = ttb_fail(err, TTB_EINVAL, "%s: quantity %s: a relative residual needs a non-zero value",
                      ttb_table_where(t, r, cmsg, where, sizeof where), qn);
        break;
      }
      o.weight /= fabs(o.value);
    }
    o.line = t->line[r];
    rc = add_obs(b, &o, o.stat == TTB_STAT_AT ? tt : NAN, err);
  }
done:
  free(role);
  free(pidx);
  free(pscale);
  return rc;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Each run's output times: 0, the feature grid if needed, the observations' times. */
static int schedule(builder *b, int nout, ttb_error *err) {
  ttb_fit_problem *pb = b->pb;
  int r;
  long i, j, n;
  for (r = 0; r < pb->nruns; r++) {
    ttb_fit_run *run = &pb->runs[r];
    int feat = b->run_features[r];
    double tol = 1e-9 * run->t_end, *t, d, spacing = run->t_end / nout;
    long ngrid;
    if (!ttb_stepper_adaptive(pb->integ.method)) /* a fixed step must land on the grid */
      spacing = fmax(1.0, floor(spacing / pb->integ.dt + 0.5)) * pb->integ.dt;
    ngrid = feat ? (long)floor(run->t_end / spacing * (1.0 + 1e-12)) + 1 : 0;
    n = 1 + ngrid;
    for (i = 0; i < pb->nobs; i++) n += pb->obs[i].run == r && !isnan(b->obs_t[i]);
    if (!(t = run->t = malloc(sizeof(double) * (size_t)n)) ||
        !(run->grid = calloc((size_t)n, 1)))
      return ttb_fail(err, TTB_ENOMEM, "out of memory");
    n = 0;
    t[n++] = 0.0;
    for (i = 0; i < ngrid; i++) t[n++] = spacing * (double)i;
    for (i = 0; i < pb->nobs; i++)
      if (pb->obs[i].run == r && !isnan(b->obs_t[i])) t[n++] = b->obs_t[i];
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    for (i = 1, j = 0; i < n; i++)
      if (t[i] - t[j] > tol) t[++j] = t[i];
    run->nt = j + 1;
    for (i = 0; i < ngrid; i++) { /* flag the grid times */
      double tg = spacing * (double)i;
      long lo = 0, hi = run->nt - 1;
      while (lo < hi) {
        long mid = (lo + hi) / 2;
        if (t[mid] < tg - tol) lo = mid + 1;
        else hi = mid;
      }
      run->grid[lo] = 1;
    }
    for (i = 0; i < pb->nobs; i++) {
      ttb_fit_obs *o = &pb->obs[i];
      long lo = 0, hi = run->nt - 1;
      if (o->run != r || isnan(b->obs_t[i])) continue;
      while (lo < hi) {
        long mid = (lo + hi) / 2;
        if (t[mid] < b->obs_t[i] - tol) lo = mid + 1;
        else hi = mid;
      }
      o->it = lo;
    }
    /* one integration when every time is a multiple of the smallest spacing */
    d = run->t_end;
    for (i = 1; i < run->nt; i++) d = fmin(d, t[i] - t[i - 1]);
    run->out_dt = d;
    for (i = 1; i < run->nt && run->out_dt > 0.0; i++)
      if (fabs(t[i] / d - floor(t[i] / d + 0.5)) > 1e-6) run->out_dt = 0.0;
    if (!ttb_stepper_adaptive(pb->integ.method) &&
        fabs(d / pb->integ.dt - floor(d / pb->integ.dt + 0.5)) > 1e-9 * d / pb->integ.dt)
      run->out_dt = 0.0;
  }
  return 0;
}

/* The input profiles of the fit file, read and checked against the model. */
static int profiles(ttb_fit_problem *pb, const ttb_fit_spec *sp, ttb_error *err) {
  const ttb_model *m = pb->m;
  int i, k, rc;
  if (sp->ninputs && !(pb->profiles = calloc((size_t)sp->ninputs, sizeof *pb->profiles)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  for (i = 0; i < sp->ninputs; i++) {
    ttb_fit_profile *pr = &pb->profiles[i];
    char s[300], msg[TTB_ERROR_MAX];
    for (k = 0; k < m->ninput && strcmp(m->input_names[k], sp->inputs[i].name) != 0; k++) continue;
    if (k == m->ninput)
      return ttb_fail(err, TTB_EINVAL, "%s input: model %s has no input '%s'%s", sp->inputs_where,
                      m->name, sp->inputs[i].name, ttb_did_you_mean(sp->inputs[i].name,
                      m->input_names, m->ninput, " (it has none)", s, sizeof s));
    pr->input = m->input_names[k];
    if ((rc = ttb_profile_read(sp->inputs[i].file, pr->input, m->input_units[k], &pr->d, err))) {
      snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
      return ttb_fail(err, rc, "%s input: %s", sp->inputs_where, msg);
    }
    pb->nprofiles++;
  }
  return 0;
}

int ttb_fit_problem_attach(const ttb_fit_problem *pb, int r, ttb_instance *in, ttb_error *err) {
  const ttb_fit_run *run = &pb->runs[r];
  int i, rc;
  for (i = 0; i < pb->nprofiles; i++)
    if ((rc = ttb_instance_attach_samples(in, pb->profiles[i].input, &pb->profiles[i].d.s, err)))
      return rc;
  if (!run->rails) return 0;
  return ttb_rails_attach(run->rails, in, run->rails->g.seed, run->rails_from, run->rails_length,
                          err);
}

/* Run r's rails: its inputs given once, and the range it reads at the start values. */
static int rails_range(ttb_fit_problem *pb, const ttb_fit_spec *sp, ttb_instance *in, int r,
                       ttb_error *err) {
  ttb_fit_run *run = &pb->runs[r];
  int i, k, rc;
  if (!run->rails) return 0;
  for (k = 0; k < run->rails->nrails; k++)
    for (i = 0; i < pb->nprofiles; i++)
      if (strcmp(pb->profiles[i].input, run->rails->names[k]) == 0)
        return ttb_fail(err, TTB_EINVAL, "%s irregularity: input %s is also given by input { } "
                        "(%s)", run->rails_where, run->rails->names[k], sp->inputs_where);
  if ((rc = ttb_instance_update(in, err)) ||
      (rc = ttb_rails_range(run->rails, in, 0.0, run->t_end, &run->rails_from,
                            &run->rails_length, err))) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    return ttb_fail(err, rc, "%s irregularity: run (%s): %s", run->rails_where, run->label, msg);
  }
  return 0;
}

/* Run r's positions lie within its profiles and rails at parameters p (in
   holds p): 0, or TTB_EINVAL "<where> input|irregularity: run (<label>):
   ..." with where the line of its rails, else inputs_where. The inputs are
   detached again. */
static int run_coverage(const ttb_fit_problem *pb, int r, ttb_instance *in,
                        const char *inputs_where, ttb_error *err) {
  const ttb_fit_run *run = &pb->runs[r];
  int k, rc;
  if (!(rc = ttb_fit_problem_attach(pb, r, in, err)) && !(rc = ttb_instance_update(in, err)) &&
      (rc = ttb_instance_check_inputs(in, 0.0, run->t_end, err))) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    rc = ttb_fail(err, rc, "%s %s: run (%s): %s", run->rails ? run->rails_where : inputs_where,
                  run->rails ? "irregularity" : "input", run->label, msg);
  }
  for (k = 0; k < pb->m->ninput; k++) ttb_instance_attach(in, pb->m->input_names[k], NULL, NULL);
  return rc;
}

/* Every run's positions lie within its profiles, at the runs' start values
   (the rails' range found there). */
static int coverage(ttb_fit_problem *pb, const ttb_fit_spec *sp, ttb_error *err) {
  ttb_instance *in;
  int r, rc = 0;
  if (!(in = ttb_instance_new(pb->m, err))) return TTB_ENOMEM;
  for (r = 0; r < pb->nruns && !rc; r++) {
    if (!pb->nprofiles && !pb->runs[r].rails) continue;
    ttb_instance_set_params(in, pb->runs[r].p);
    if (!(rc = rails_range(pb, sp, in, r, err)))
      rc = run_coverage(pb, r, in, sp->inputs_where, err);
  }
  ttb_instance_free(in);
  return rc;
}

int ttb_fit_problem_check_result(const ttb_fit_problem *pb, const double *theta,
                                 ttb_error *err) {
  ttb_instance *in;
  double *p = malloc(sizeof(double) * (size_t)pb->m->np);
  int r, k, rc = 0;
  if (!p || !(in = ttb_instance_new(pb->m, err))) {
    free(p);
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  }
  for (r = 0; r < pb->nruns && !rc; r++) {
    if (!pb->nprofiles && !pb->runs[r].rails) continue;
    memcpy(p, pb->runs[r].p, sizeof(double) * (size_t)pb->m->np);
    for (k = 0; k < pb->nf; k++) p[pb->par[k].index] = ttb_fit_param_value(pb, k, theta[k]);
    ttb_instance_set_params(in, p);
    if ((rc = run_coverage(pb, r, in, pb->inputs_where, err))) {
      char msg[TTB_ERROR_MAX];
      snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
      rc = ttb_fail(err, rc, "at the fitted values: %s\nthe fit's runs there read their inputs "
                    "where they have no data: the result is not valid; lengthen the profiles or "
                    "bound the parameters (lower, upper)", msg);
    }
  }
  ttb_instance_free(in);
  free(p);
  return rc;
}

static int solver(ttb_fit_problem *pb, const ttb_fit_spec *sp, ttb_error *err) {
  ttb_integrate_defaults(&pb->integ);
  if (sp->method && !(pb->integ.method = ttb_stepper_find(sp->method)))
    return ttb_fail(err, TTB_EINVAL, "%s solver: unknown method '%s' (%s)", sp->solver_where,
                    sp->method, ttb_stepper_names());
  if (sp->linear_solver) {
    int ls = ttb_linear_solver_find(sp->linear_solver);
    if (ls < 0)
      return ttb_fail(err, TTB_EINVAL,
                      "%s solver: unknown linear_solver '%s' (auto, dense or sparse)", sp->solver_where,
                      sp->linear_solver);
    pb->integ.linear_solver = (ttb_linear_solver)ls;
  }
  pb->integ.max_order = sp->max_order;
  pb->integ.hht_alpha = sp->hht_alpha;
  pb->integ.dt = sp->dt;
  pb->integ.rtol = sp->rtol;
  pb->integ.atol = sp->atol;
  if (ttb_integrate_check(&pb->integ, err)) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    return ttb_fail(err, TTB_EINVAL, "%s solver: %s", sp->solver_where, msg);
  }
  pb->from_rest = sp->from_rest;
  pb->threads = sp->threads;
  pb->max_iterations = sp->max_iterations;
  pb->tolerance = sp->tolerance;
  pb->loss = sp->loss;
  pb->loss_scale = sp->loss_scale;
  return 0;
}

int ttb_fit_problem_build(const ttb_model *m, const ttb_fit_spec *spec, ttb_fit_problem *pb,
                          ttb_error *err) {
  builder b;
  int i, rc;
  memset(pb, 0, sizeof *pb);
  memset(&b, 0, sizeof b);
  pb->m = m;
  snprintf(pb->inputs_where, sizeof pb->inputs_where, "%s", spec->inputs_where);
  b.pb = pb;
  b.spec = spec;
  if (!(b.base = malloc(sizeof(double) * (size_t)(m->np + 1))) ||
      !(pb->data = calloc((size_t)spec->ndata, sizeof *pb->data))) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
    goto done;
  }
  if ((rc = solver(pb, spec, err)) || (rc = params(&b, err)) || (rc = profiles(pb, spec, err)))
    goto done;
  for (i = 0; i < spec->ndata && !rc; i++) {
    const ttb_fit_spec_data *d = &spec->data[i];
    ttb_fit_dataset *ds = &pb->data[i];
    ttb_table t;
    size_t len = strlen(d->file) + (d->output ? strlen(d->output) : 0) + TTB_RAILS_NAME + 64;
    pb->ndata++;
    ds->file = strdup(d->file);
    ds->label = malloc(len);
    ds->features = d->features;
    ds->relative = d->relative;
    if (!ds->file || !ds->label) {
      rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
      break;
    }
    if (d->rails)
      snprintf(ds->label, len, "%s (%s, rails %s seed %llu)", d->file,
               d->curve ? "curve" : d->features ? "features" : d->output,
               d->rails->g.spectrum.name, (unsigned long long)d->rails->g.seed);
    else
      snprintf(ds->label, len, "%s (%s)", d->file,
               d->curve ? "curve" : d->features ? "features" : d->output);
    if ((rc = ttb_table_read(d->file, &t, err))) {
      if (rc == TTB_EIO) {
        char msg[TTB_ERROR_MAX];
        snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
        ttb_fail(err, rc, "%s %s", d->where, msg);
      }
      break;
    }
    rc = d->features ? features(&b, i, d, &t, err) : history(&b, i, d, &t, err);
    if (!rc && !d->features) ds->output = pb->obs[pb->nobs - 1].output;
    ttb_table_free(&t);
  }
  if (!rc && pb->nobs == 0) rc = ttb_fail(err, TTB_EINVAL, "%s: the data sets select no "
                                          "observation", spec->file);
  if (!rc && pb->nobs < pb->nf)
    rc = ttb_fail(err, TTB_EINVAL, "%s: %ld observations for %d parameters", spec->file,
                  pb->nobs, pb->nf);
  if (!rc) rc = schedule(&b, spec->feature_outputs, err);
  if (!rc) rc = coverage(pb, spec, err);
done:
  free(b.base);
  free(b.obs_t);
  free(b.run_features);
  if (rc) ttb_fit_problem_free(pb);
  return rc;
}

void ttb_fit_problem_free(ttb_fit_problem *pb) {
  int i;
  for (i = 0; i < pb->nruns; i++) {
    free(pb->runs[i].p), free(pb->runs[i].key), free(pb->runs[i].label);
    free(pb->runs[i].t), free(pb->runs[i].grid);
    free(pb->runs[i].rails), free(pb->runs[i].rails_where);
  }
  for (i = 0; i < pb->ndata; i++) free(pb->data[i].file), free(pb->data[i].label);
  for (i = 0; i < pb->nprofiles; i++) ttb_profile_data_free(&pb->profiles[i].d);
  free(pb->profiles);
  free(pb->runs);
  free(pb->obs);
  free(pb->data);
  free(pb->par);
  memset(pb, 0, sizeof *pb);
}

double ttb_fit_param_value(const ttb_fit_problem *pb, int k, double theta_k) {
  return pb->par[k].log ? exp(theta_k) : theta_k;
}

void ttb_fit_theta_start(const ttb_fit_problem *pb, double *theta) {
  int k;
  for (k = 0; k < pb->nf; k++)
    theta[k] = pb->par[k].log ? log(pb->par[k].start) : pb->par[k].start;
}

void ttb_fit_theta_bounds(const ttb_fit_problem *pb, double *lower, double *upper) {
  int k;
  for (k = 0; k < pb->nf; k++) {
    const ttb_fit_param *p = &pb->par[k];
    lower[k] = p->log ? (p->lower > 0.0 ? log(p->lower) : -HUGE_VAL) : p->lower;
    upper[k] = p->log ? (isinf(p->upper) ? HUGE_VAL : log(p->upper)) : p->upper;
  }
}
