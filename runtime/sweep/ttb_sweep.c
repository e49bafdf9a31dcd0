/* ttb_sweep.c: a sweep's grid and statistics from their text, and one point's run
   (its parameters through ttb_instance_set_index, its crossing by ttb_simulate). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sweep.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_names.h"
#include "ttb_params.h"
#include "ttb_number.h"
#include "ttb_recorder.h"
#include "ttb_simulate.h"
#include "ttb_sperling.h"

#define EXACT_DIGITS 15 /* decimal grids are exact up to this many digits */

static const char *const kind_names[TTB_SWEEP_NKINDS] = {
    "max_abs", "max", "min", "rms", "t_max_abs", "t_max", "t_min", "sperling"};

int ttb_sweep_init(ttb_sweep *s, const ttb_model *m, const char *const *sets, int nsets,
                   ttb_error *err) {
  size_t len = 1;
  int i, rc = 0;
  memset(s, 0, sizeof *s);
  s->m = m;
  s->npoints = 1;
  s->seed_axis = -1;
  ttb_integrate_defaults(&s->integ);
  for (i = 0; i < m->np; i++) len += strlen(m->param_names[i]) + 28;
  s->base = malloc(sizeof(double) * (size_t)(m->np + 1));
  s->set = calloc((size_t)m->np + 1, 1);
  s->overrides = malloc(len);
  if (!s->base || !s->set || !s->overrides) {
    ttb_sweep_free(s);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for model %s", m->name);
  }
  ttb_params_defaults(m, s->base);
  for (i = 0; i < nsets && rc == 0; i++) {
    int k = (int)strcspn(sets[i], "=");
    char name[256];
    if ((rc = ttb_params_set(m, s->base, sets[i], err))) break;
    snprintf(name, sizeof name, "%.*s", k, sets[i]);
    s->set[ttb_param_index(m, name)] = 1;
  }
  if (rc) {
    ttb_sweep_free(s);
    return rc;
  }
  s->overrides[0] = '\0';
  for (i = 0, len = 0; i < m->np; i++)
    if (s->set[i]) {
      char num[32];
      len += (size_t)sprintf(s->overrides + len, "%s%s=%s", len ? ", " : "", m->param_names[i],
                             ttb_number_text(s->base[i], num, sizeof num));
    }
  return 0;
}

void ttb_sweep_free(ttb_sweep *s) {
  int a;
  for (a = 0; a < s->naxes; a++) free(s->axes[a].factors), free(s->axes[a].text);
  for (a = 0; a < s->ninputs; a++) free(s->inputs[a].name), ttb_profile_data_free(&s->inputs[a].d);
  free(s->inputs);
  free(s->rails);
  free(s->base);
  free(s->set);
  free(s->overrides);
  free(s->stats);
  free(s->cols);
  memset(s, 0, sizeof *s);
}

/* ---- axes ---- */

/* The decimals of the decimal literal t (digits after the point less the
   exponent, at least 0), or -1 when t is not one or has too many digits to be
   counted exactly. */
static int decimals(const char *t) {
  int digits = 0, frac = 0, expo = 0, point = 0;
  if (*t == '+' || *t == '-') t++;
  for (; isdigit((unsigned char)*t) || (*t == '.' && !point); t++) {
    if (*t == '.') point = 1;
    else digits++, frac += point;
  }
  if (*t == 'e' || *t == 'E') expo = atoi(t + 1);
  if (digits > EXACT_DIGITS || frac - expo > EXACT_DIGITS) return -1;
  return frac - expo > 0 ? frac - expo : 0;
}

/* A finite number filling text[0..len), for the spec's message. */
static int number(const char *spec, const char *text, size_t len, double *v, ttb_error *err) {
  char buf[128];
  if (len == 0) return ttb_fail(err, TTB_EINVAL, "--vary %s: an empty value", spec);
  if (len >= sizeof buf) len = sizeof buf - 1;
  memcpy(buf, text, len);
  buf[len] = '\0';
  if (ttb_number(buf, v))
    return ttb_fail(err, TTB_EINVAL, "--vary %s: '%s' is not a finite number", spec, buf);
  return 0;
}

/* The values of range "a:b:step" (text[0..len)) into ax, its step in *step. */
static int range(const char *spec, const char *text, size_t len, ttb_sweep_axis *ax,
                 double *step_out, ttb_error *err) {
  const char *c1 = memchr(text, ':', len);
  const char *c2 = c1 ? memchr(c1 + 1, ':', len - (size_t)(c1 + 1 - text)) : NULL;
  double a, b, step, count, scale;
  int da, ds, rc;
  long k;
  if (!c2 || memchr(c2 + 1, ':', len - (size_t)(c2 + 1 - text)))
    return ttb_fail(err, TTB_EINVAL, "--vary %s: a range is a:b:step (three numbers)", spec);
  if ((rc = number(spec, text, (size_t)(c1 - text), &a, err)) ||
      (rc = number(spec, c1 + 1, (size_t)(c2 - c1 - 1), &b, err)) ||
      (rc = number(spec, c2 + 1, len - (size_t)(c2 + 1 - text), &step, err)))
    return rc;
  if (!(step > 0.0))
    return ttb_fail(err, TTB_EINVAL, "--vary %s: the step must be positive, not %g", spec, step);
  if (b < a)
    return ttb_fail(err, TTB_EINVAL, "--vary %s: the range runs backwards (%g > %g): write it "
                    "from the smaller value up", spec, a, b);
  count = floor((b - a) / step * (1.0 + 1e-12) + 1e-9) + 1.0;
  if (!(count <= (double)TTB_SWEEP_MAX_POINTS))
    return ttb_fail(err, TTB_EINVAL, "--vary %s: %.3g values, more than the %ld a sweep can "
                    "hold", spec, count, TTB_SWEEP_MAX_POINTS);
  ax->n = (long)count;
  *step_out = step;
  if (!(ax->factors = malloc(sizeof(double) * (size_t)ax->n)))
    return ttb_fail(err, TTB_ENOMEM, "--vary %s: out of memory", spec);
  da = decimals(text), ds = decimals(c2 + 1);
  scale = pow(10.0, da > ds ? da : ds);
  if (da >= 0 && ds >= 0 && fabs(a * scale) + fabs(b * scale) + fabs(step * scale) < 0x1p52) {
    double ia = floor(a * scale + 0.5), is = floor(step * scale + 0.5); /* exact integers */
    for (k = 0; k < ax->n; k++) ax->factors[k] = (ia + (double)k * is) / scale;
  } else {
    for (k = 0; k < ax->n; k++) ax->factors[k] = a + (double)k * step;
  }
  return 0;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The values of list "v1,v2,..." (text[0..len)) into ax, each once. */
static int list(const char *spec, const char *text, size_t len, ttb_sweep_axis *ax,
                ttb_error *err) {
  const char *p = text, *end = text + len;
  double *sorted;
  long n = 1, k;
  int rc = 0;
  for (k = 0; k < (long)len; k++) n += text[k] == ',';
  ax->factors = malloc(sizeof(double) * (size_t)n);
  sorted = malloc(sizeof(double) * (size_t)n);
  if (!ax->factors || !sorted) rc = ttb_fail(err, TTB_ENOMEM, "--vary %s: out of memory", spec);
  for (k = 0; rc == 0 && k < n; k++) {
    const char *comma = memchr(p, ',', (size_t)(end - p));
    const char *stop = comma ? comma : end;
    rc = number(spec, p, (size_t)(stop - p), &ax->factors[k], err);
    p = stop + 1;
  }
  if (rc == 0) {
    memcpy(sorted, ax->factors, sizeof(double) * (size_t)n);
    qsort(sorted, (size_t)n, sizeof *sorted, cmp_double);
    for (k = 1; rc == 0 && k < n; k++)
      if (sorted[k] == sorted[k - 1])
        rc = ttb_fail(err, TTB_EINVAL, "--vary %s: the value %g is given twice", spec, sorted[k]);
  }
  free(sorted);
  ax->n = n;
  return rc;
}

/* The canonical text of ax ("NAME=a:last:step*REPORT" for a range of the
   given step, "NAME=v1,v2" for a list), its numbers in their shortest form;
   NULL when out of memory. */
static char *axis_text(const ttb_sweep *s, const ttb_sweep_axis *ax, double step) {
  const char *report = ax->report >= 0 ? s->m->report_names[ax->report] : "";
  size_t size = strlen(ax->name) + strlen(report) + 32 * (size_t)ax->n + 100;
  char num[32], *text = malloc(size);
  size_t n;
  long k;
  if (!text) return NULL;
  n = (size_t)snprintf(text, size, "%s=", ax->name);
  if (step > 0.0) {
    n += (size_t)snprintf(text + n, size - n, "%s:",
                          ttb_number_text(ax->factors[0], num, sizeof num));
    n += (size_t)snprintf(text + n, size - n, "%s:",
                          ttb_number_text(ax->factors[ax->n - 1], num, sizeof num));
    n += (size_t)snprintf(text + n, size - n, "%s", ttb_number_text(step, num, sizeof num));
  } else {
    for (k = 0; k < ax->n; k++)
      n += (size_t)snprintf(text + n, size - n, "%s%s", k ? "," : "",
                            ttb_number_text(ax->factors[k], num, sizeof num));
  }
  snprintf(text + n, size - n, "%s%s", *report ? "*" : "", report);
  return text;
}

/* ax->scale = report `name` at the base parameters. */
static int report_scale(const ttb_sweep *s, const char *spec, const char *name,
                        ttb_sweep_axis *ax, ttb_error *err) {
  ttb_instance *in = ttb_instance_new(s->m, err);
  int rc;
  if (!in) return TTB_ENOMEM;
  ttb_instance_set_params(in, s->base);
  rc = ttb_instance_report(in, name, &ax->scale, err);
  ttb_instance_free(in);
  if (rc) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    return ttb_fail(err, rc, "--vary %s: %s (ttb info %s lists them)", spec, msg, s->m->name);
  }
  ax->report = ttb_report_index(s->m, name);
  if (!isfinite(ax->scale))
    return ttb_fail(err, TTB_EINVAL, "--vary %s: report %s is %g at the base parameters", spec,
                    name, ax->scale);
  return 0;
}

/* What axis `name` varies: a parameter, or with rails the seed. */
static int axis_parameter(const ttb_sweep *s, const char *spec, const char *name,
                          ttb_sweep_axis *ax, ttb_error *err) {
  const ttb_model *m = s->m;
  ax->param = ttb_param_index(m, name);
  if (strcmp(name, "seed") == 0 && s->rails) {
    if (ax->param >= 0)
      return ttb_fail(err, TTB_EINVAL, "--vary %s: model %s has a parameter called seed, and with "
                      "--irregularity seed is the rails' seed: rename the parameter", spec, m->name);
    if (s->rails->has_seed)
      return ttb_fail(err, TTB_EINVAL, "--vary %s: the seed is also given in --irregularity "
                      "(seed=%llu); drop one", spec, (unsigned long long)s->rails->g.seed);
    ax->param = TTB_SWEEP_SEED, ax->name = "seed", ax->unit = "1";
    return 0;
  }
  if (ax->param < 0) {
    char msg[TTB_ERROR_MAX];
    if (strcmp(name, "seed") == 0)
      return ttb_fail(err, TTB_EPARAM, "--vary %s: a seed draws random rails, and none are given: "
                      "add --irregularity SPECTRUM (ttb sweep --help)", spec);
    ttb_unknown_param(err, m, name);
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    return ttb_fail(err, TTB_EPARAM, "--vary %s: %s", spec, msg);
  }
  ax->name = m->param_names[ax->param], ax->unit = m->param_units[ax->param];
  return 0;
}

/* The seed axis' values: whole numbers from 0 to 2^53. */
static int seeds(const char *spec, const ttb_sweep_axis *ax, ttb_error *err) {
  long j;
  for (j = 0; j < ax->n; j++)
    if (!(ax->factors[j] >= 0 && ax->factors[j] <= TTB_SWEEP_MAX_SEED &&
          ax->factors[j] == floor(ax->factors[j])))
      return ttb_fail(err, TTB_EINVAL, "--vary %s: a seed is a whole number from 0 to 2^53, not "
                      "%.17g", spec, ax->factors[j]);
  return 0;
}

static int colons(const char *text, size_t len) {
  int n = 0;
  size_t k;
  for (k = 0; k < len; k++) n += text[k] == ':';
  return n;
}

int ttb_sweep_vary(ttb_sweep *s, const char *spec, ttb_error *err) {
  const char *eq = strchr(spec, '='), *values, *star;
  ttb_sweep_axis ax;
  char name[256], unit_step[128];
  double step = 0.0;
  size_t len;
  int a, rc;
  memset(&ax, 0, sizeof ax);
  ax.report = -1;
  ax.scale = 1.0;
  if (!eq || eq == spec || (size_t)(eq - spec) >= sizeof name)
    return ttb_fail(err, TTB_EINVAL, "--vary %s: expected NAME=a:b:step or NAME=v1,v2,...", spec);
  if (s->naxes == TTB_SWEEP_MAX_AXES)
    return ttb_fail(err, TTB_EINVAL, "--vary %s: at most %d parameters can be varied", spec,
                    TTB_SWEEP_MAX_AXES);
  snprintf(name, sizeof name, "%.*s", (int)(eq - spec), spec);
  if ((rc = axis_parameter(s, spec, name, &ax, err))) return rc;
  for (a = 0; a < s->naxes; a++)
    if (s->axes[a].param == ax.param)
      return ttb_fail(err, TTB_EINVAL, "--vary %s: %s is varied twice", spec, name);
  if (ax.param >= 0 && s->set[ax.param])
    return ttb_fail(err, TTB_EINVAL, "--vary %s: %s is also given by --set; drop one", spec, name);
  values = eq + 1;
  star = strchr(values, '*');
  len = star ? (size_t)(star - values) : strlen(values);
  if (len == 0) return ttb_fail(err, TTB_EINVAL, "--vary %s: no values", spec);
  if (star && ax.param == TTB_SWEEP_SEED)
    return ttb_fail(err, TTB_EINVAL, "--vary %s: seeds take no report", spec);
  if (star && (rc = report_scale(s, spec, star + 1, &ax, err))) return rc;
  if (ax.param == TTB_SWEEP_SEED && colons(values, len) == 1 && len + 3 < sizeof unit_step) {
    snprintf(unit_step, sizeof unit_step, "%.*s:1", (int)len, values); /* seeds a:b step 1 */
    values = unit_step, len += 2;
  }
  rc = memchr(values, ':', len) ? range(spec, values, len, &ax, &step, err)
                                : list(spec, values, len, &ax, err);
  if (rc == 0 && ax.param == TTB_SWEEP_SEED) rc = seeds(spec, &ax, err);
  if (rc == 0 && !((double)s->npoints * (double)ax.n <= (double)TTB_SWEEP_MAX_POINTS))
    rc = ttb_fail(err, TTB_EINVAL, "--vary %s: the grid would have %.3g points, more than the "
                  "%ld a sweep can hold", spec, (double)s->npoints * (double)ax.n,
                  TTB_SWEEP_MAX_POINTS);
  if (rc == 0 && !(ax.text = axis_text(s, &ax, step)))
    rc = ttb_fail(err, TTB_ENOMEM, "--vary %s: out of memory", spec);
  if (rc) {
    free(ax.factors);
    return rc;
  }
  s->npoints *= ax.n;
  if (ax.param == TTB_SWEEP_SEED) s->seed_axis = s->naxes;
  s->axes[s->naxes++] = ax;
  s->prepared = 0;
  return 0;
}

long ttb_sweep_index(const ttb_sweep *s, long i, int a) {
  int k;
  for (k = 0; k < a; k++) i /= s->axes[k].n;
  return i % s->axes[a].n;
}

double ttb_sweep_value(const ttb_sweep *s, int a, long j) {
  return s->axes[a].factors[j] * s->axes[a].scale;
}

/* " unit" for a unit worth writing, else "". */
static const char *unit_suffix(const char *unit, char *buf, size_t size) {
  if (!unit || !*unit || strcmp(unit, "1") == 0 || strcmp(unit, "-") == 0) return "";
  snprintf(buf, size, " %s", unit);
  return buf;
}

const char *ttb_sweep_label(const ttb_sweep *s, long i, int from, char *buf, size_t size) {
  return ttb_sweep_label_except(s, i, from, -1, buf, size);
}

const char *ttb_sweep_label_except(const ttb_sweep *s, long i, int from, int except, char *buf,
                                   size_t size) {
  size_t n = 0;
  int a;
  buf[0] = '\0';
  for (a = from; a < s->naxes && n < size; a++) {
    const ttb_sweep_axis *ax = &s->axes[a];
    long j = ttb_sweep_index(s, i, a);
    char u[64], num[32];
    const char *unit = unit_suffix(ax->unit, u, sizeof u);
    if (a == except) continue;
    if (ax->report >= 0)
      n += (size_t)snprintf(buf + n, size - n, "%s%s = %g %s = %g%s", n ? ", " : "",
                            ax->name, ax->factors[j], s->m->report_names[ax->report],
                            ttb_sweep_value(s, a, j), unit);
    else
      n += (size_t)snprintf(buf + n, size - n, "%s%s = %s%s", n ? ", " : "", ax->name,
                            ttb_number_text(ax->factors[j], num, sizeof num), unit);
  }
  return buf;
}

/* ---- statistics ---- */

static int output_named(const ttb_model *m, const char *spec, const char *name, int *out,
                        ttb_error *err) {
  char tail[TTB_DID_YOU_MEAN_MAX];
  if ((*out = ttb_output_index(m, name)) >= 0) return 0;
  return ttb_fail(err, TTB_EINVAL, "--collect %s: model %s has no output '%s'%s", spec, m->name,
                  name, ttb_did_you_mean(name, m->output_names, m->ny, NULL, tail, sizeof tail));
}

/* The column of output o among the recorded ones, added when new. */
static int column_of(ttb_sweep *s, int o) {
  int c;
  for (c = 0; c < s->ncols; c++)
    if (s->cols[c] == o) return c;
  s->cols[s->ncols] = o;
  return s->ncols++;
}

int ttb_sweep_collect(ttb_sweep *s, const char *spec, ttb_error *err) {
  const ttb_model *m = s->m;
  const char *colon = strchr(spec, ':'), *at;
  char name[256], kind[64];
  ttb_sweep_stat st, *grown;
  int k, rc;
  memset(&st, 0, sizeof st);
  st.at = -1;
  if (!colon || colon == spec || (size_t)(colon - spec) >= sizeof name)
    return ttb_fail(err, TTB_EINVAL, "--collect %s: expected OUTPUT:STAT, e.g. car_disp:max_abs",
                    spec);
  snprintf(name, sizeof name, "%.*s", (int)(colon - spec), spec);
  at = strchr(colon + 1, '@');
  snprintf(kind, sizeof kind, "%.*s", at ? (int)(at - colon - 1) : (int)strlen(colon + 1),
           colon + 1);
  if ((rc = output_named(m, spec, name, &st.output, err))) return rc;
  for (k = 0; k < TTB_SWEEP_NKINDS && strcmp(kind, kind_names[k]) != 0; k++) {}
  if (k == TTB_SWEEP_NKINDS)
    return ttb_fail(err, TTB_EINVAL, "--collect %s: unknown statistic '%s' (max_abs, max, min, "
                    "rms, t_max_abs, t_max, t_min, sperling; OUTPUT:max_abs@POS for the value of output "
                    "POS at the peak)", spec, kind);
  st.kind = (ttb_sweep_kind)k;
  if (at) {
    if (st.kind > TTB_SWEEP_MIN)
      return ttb_fail(err, TTB_EINVAL, "--collect %s: @ reads an output at an extreme: use it "
                      "with max_abs, max or min", spec);
    if ((rc = output_named(m, spec, at + 1, &st.at, err))) return rc;
  }
  snprintf(st.name, sizeof st.name, "%s:%s%s%s", name, kind, at ? "@" : "", at ? at + 1 : "");
  st.unit = at ? m->output_units[st.at]
               : st.kind == TTB_SWEEP_SPERLING ? "1"
               : st.kind >= TTB_SWEEP_T_MAX_ABS ? "s" : m->output_units[st.output];
  if (st.kind == TTB_SWEEP_SPERLING && strcmp(m->output_units[st.output], "m/s^2") != 0)
    return ttb_fail(err, TTB_EINVAL, "--collect %s: sperling is the ride index of an "
                    "acceleration in m/s^2, and %s is in %s", spec, name, m->output_units[st.output]);
  for (k = 0; k < s->nstats; k++)
    if (strcmp(s->stats[k].name, st.name) == 0)
      return ttb_fail(err, TTB_EINVAL, "--collect %s: collected twice", spec);
  if (!s->cols && !(s->cols = malloc(sizeof(int) * (size_t)(m->ny + 1))))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  if (!(grown = realloc(s->stats, sizeof *grown * (size_t)(s->nstats + 1))))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  s->stats = grown;
  st.col = column_of(s, st.output);
  st.at_col = st.at >= 0 ? column_of(s, st.at) : -1;
  s->stats[s->nstats++] = st;
  return 0;
}

int ttb_sweep_collect_all(ttb_sweep *s, ttb_error *err) {
  int i, k, rc;
  for (i = 0; i < s->m->ny; i++)
    for (k = 0; k < 2; k++) {
      char spec[TTB_SWEEP_TEXT];
      snprintf(spec, sizeof spec, "%s:%s", s->m->output_names[i], k ? "rms" : "max_abs");
      if ((rc = ttb_sweep_collect(s, spec, err))) return rc;
    }
  return 0;
}

/* ---- one point ---- */

typedef struct collector {
  const ttb_sweep *s;
  ttb_recorder r;
  ttb_summary_stat *sum; /* per recorded column */
  double *at, *t_at;     /* per statistic: POS at its extreme, and the extreme's time */
  double *rows;          /* the recorded columns at the two output times before this one */
  double t_rows[2];
  int trace_wanted;      /* a sperling statistic is collected */
  double *trace;         /* sperling: (t, y) of each statistic's output at every sample */
  long ntrace, cap;      /* samples kept (the same for every statistic), room */
} collector;

/* Keeps the sample at t of every sperling statistic's output (for its spectrum). */
static int trace(collector *c, double t, ttb_error *err) {
  const int n = c->s->nstats;
  int k;
  if (c->ntrace == c->cap) {
    long cap = c->cap ? 2 * c->cap : 4096;
    double *grown = realloc(c->trace, sizeof(double) * (size_t)(cap * (n + 1)));
    if (!grown) return ttb_fail(err, TTB_ENOMEM, "out of memory for a sperling statistic");
    c->trace = grown, c->cap = cap;
  }
  c->trace[c->ntrace * (n + 1)] = t;
  for (k = 0; k < n; k++)
    c->trace[c->ntrace * (n + 1) + 1 + k] =
        c->s->stats[k].kind == TTB_SWEEP_SPERLING ? c->r.row[c->s->stats[k].col] : 0.0;
  c->ntrace++;
  return 0;
}

/* Sperling's Wz of statistic k from its kept samples. */
static int sperling(const collector *c, int k, double *wz, ttb_error *err) {
  const long stride = c->s->nstats + 1;
  return ttb_sperling_index_at(c->trace, c->trace + 1 + k, c->ntrace, stride, wz, err);
}

static double extreme_time(const ttb_summary_stat *u, ttb_sweep_kind k) {
  return k == TTB_SWEEP_MAX_ABS ? u->t_max_abs : k == TTB_SWEEP_MAX ? u->t_max : u->t_min;
}

/* Column col at time te of the last three output times (the latest in
   c->r.row), linearly between the two around it. */
static double column_at(const collector *c, int col, double te, double t) {
  const int n = c->s->ncols;
  const double *older = c->rows, *old = c->rows + n, *now = c->r.row;
  const double *a = te >= c->t_rows[1] ? old : older, *b = te >= c->t_rows[1] ? now : old;
  double ta = te >= c->t_rows[1] ? c->t_rows[1] : c->t_rows[0];
  double tb = te >= c->t_rows[1] ? t : c->t_rows[1];
  if (c->r.count < 3 || !(tb > ta)) return c->r.row[col];
  return a[col] + (b[col] - a[col]) * (te - ta) / (tb - ta);
}

/* Each output time: the running summaries, and POS where an extreme moved. */
static int collect_output(void *ctx, double t, const double *x, const double *xdot,
                          ttb_error *err) {
  collector *c = ctx;
  const int n = c->s->ncols;
  int k, rc = ttb_recorder_output(&c->r, t, x, xdot, err);
  for (k = 0; rc == 0 && k < c->s->nstats; k++) {
    const ttb_sweep_stat *st = &c->s->stats[k];
    double te = st->at >= 0 ? extreme_time(&c->sum[st->col], st->kind) : 0.0;
    if (st->at >= 0 && (c->r.count == 1 || te != c->t_at[k]))
      c->at[k] = column_at(c, st->at_col, te, t), c->t_at[k] = te;
  }
  if (rc == 0 && c->trace_wanted) rc = trace(c, t, err);
  memmove(c->rows, c->rows + n, sizeof(double) * (size_t)n);
  memcpy(c->rows + n, c->r.row, sizeof(double) * (size_t)n);
  c->t_rows[0] = c->t_rows[1];
  c->t_rows[1] = t;
  return rc;
}

static double stat_value(const collector *c, int k) {
  const ttb_sweep_stat *st = &c->s->stats[k];
  const ttb_summary_stat *u = &c->sum[st->col];
  if (st->at >= 0) return c->at[k];
  switch (st->kind) {
  case TTB_SWEEP_MAX_ABS: return u->max_abs;
  case TTB_SWEEP_MAX: return u->max;
  case TTB_SWEEP_MIN: return u->min;
  case TTB_SWEEP_RMS: return u->rms;
  case TTB_SWEEP_T_MAX_ABS: return u->t_max_abs;
  case TTB_SWEEP_T_MAX: return u->t_max;
  default: return u->t_min;
  }
}

int ttb_sweep_set_point(const ttb_sweep *s, ttb_instance *in, long i, ttb_error *err) {
  int a, rc;
  ttb_instance_set_params(in, s->base);
  for (a = 0; a < s->naxes; a++)
    if (s->axes[a].param >= 0 &&
        (rc = ttb_instance_set_index(in, s->axes[a].param,
                                     ttb_sweep_value(s, a, ttb_sweep_index(s, i, a)), err)))
      return rc;
  return 0;
}

/* The run of point i into c (its recorder set up here): one crossing
   (ttb_simulate), every step recorded, at least s->samples samples. */
static int run_point(const ttb_sweep *s, ttb_instance *in, long i, collector *c,
                     ttb_error *err) {
  ttb_simulate_opts o;
  int rc;
  if ((rc = ttb_sweep_set_point(s, in, i, err)) || (rc = ttb_sweep_attach(s, in, i, err)) ||
      (rc = ttb_recorder_init_summary(&c->r, in, s->cols, s->ncols, c->sum, err)))
    return rc;
  ttb_simulate_defaults(&o);
  o.integ = s->integ;
  o.t_end = s->t_end;
  o.samples = s->samples;
  rc = ttb_simulate(in, &o, collect_output, c, NULL, err);
  ttb_recorder_finish(&c->r);
  ttb_recorder_free(&c->r);
  return rc;
}

int ttb_sweep_point(const ttb_sweep *s, ttb_instance *in, long i, double *stats,
                    ttb_error *err) {
  collector c;
  int k, rc;
  memset(&c, 0, sizeof c);
  c.s = s;
  c.sum = malloc(sizeof *c.sum * (size_t)(s->ncols + 1));
  c.at = calloc(2 * (size_t)s->nstats + 1, sizeof(double));
  c.t_at = c.at ? c.at + s->nstats : NULL;
  c.rows = calloc(2 * (size_t)s->ncols + 1, sizeof(double));
  for (k = 0; k < s->nstats; k++) c.trace_wanted |= s->stats[k].kind == TTB_SWEEP_SPERLING;
  rc = c.sum && c.at && c.rows ? run_point(s, in, i, &c, err)
                               : ttb_fail(err, TTB_ENOMEM, "out of memory");
  for (k = 0; rc == 0 && k < s->nstats; k++)
    rc = s->stats[k].kind == TTB_SWEEP_SPERLING ? sperling(&c, k, &stats[k], err)
                                                : (stats[k] = stat_value(&c, k), 0);
  if (rc && err) {
    char msg[TTB_ERROR_MAX], label[512];
    snprintf(msg, sizeof msg, "%s", err->msg);
    ttb_fail(err, rc, "point %ld (%s): %s", i + 1, ttb_sweep_label(s, i, 0, label, sizeof label),
             msg);
  }
  free(c.sum);
  free(c.at);
  free(c.rows);
  free(c.trace);
  return rc;
}
