/* ttb_instance_inputs.c: a model instance's inputs: profiles attached, read
   from files, and checked to cover the positions the model reads. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_instance.h"
#include "ttb_names.h"
#include "ttb_profile.h"
#include "ttb_spline.h"

#define PROBE_TIMES 64      /* intervals of [t0, t1] the coverage check samples */
#define PROBE_FAR 1e9       /* [m]: how far beyond a profile the check looks */
#define PROBE_POINTS 4      /* knots of a probe table */

/* "file:line: " of the first (j = 0) or last sample of st, or "" without a file. */
static const char *where_sample(const ttb_input_store *st, long j, char *buf, size_t size) {
  if (!st->s.file) return "";
  snprintf(buf, size, "%s:%ld: ", st->s.file, j == 0 ? st->s.first_line : st->s.last_line);
  return buf;
}

static double position(const ttb_input_store *st, long j) {
  return st->s.x ? st->s.x[j] : st->x0 + (double)j * st->h;
}

/* st's checks: enough samples, positive spacing or increasing positions,
   finite values. */
static int check_store(const ttb_model *m, const char *name, const ttb_input_store *st,
                       ttb_error *err) {
  const ttb_samples *s = &st->s;
  char at[400];
  long j;
  if (s->n < 2)
    return ttb_fail(err, TTB_EINVAL, "%smodel %s: input %s needs at least two samples",
                    where_sample(st, 0, at, sizeof at), m->name, name);
  if (!s->x && !(st->h > 0 && isfinite(st->h) && isfinite(st->x0)))
    return ttb_fail(err, TTB_EINVAL, "model %s: input %s needs a positive spacing", m->name, name);
  for (j = 0; j < s->n; j++) {
    if (!isfinite(s->values[j]) || (s->x && !isfinite(s->x[j])))
      return ttb_fail(err, TTB_EINVAL, "model %s: input %s: sample %ld is not a finite number",
                      m->name, name, j);
    if (s->x && j > 0 && !(s->x[j] > s->x[j - 1]))
      return ttb_fail(err, TTB_EINVAL,
                      "model %s: input %s: position %ld (%.10g m) is not above the one before "
                      "(%.10g m)", m->name, name, j, s->x[j], s->x[j - 1]);
  }
  return 0;
}

/* Whether knots x[0..n) lie within 1e-9 of their mean spacing of a uniform grid. */
static int uniform(const double *x, long n, double *h) {
  long j;
  *h = (x[n - 1] - x[0]) / (double)(n - 1);
  for (j = 1; j < n - 1; j++)
    if (fabs(x[j] - (x[0] + (double)j * *h)) > 1e-9 * *h) return 0;
  return 1;
}

/* Input `name` = st (NULL: none), checked and copied. */
static int attach(ttb_instance *in, const char *name, const ttb_input_store *st,
                  ttb_error *err) {
  const ttb_model *m = in->model;
  ttb_input_store copy;
  double *values = NULL, *x = NULL;
  char *file = NULL;
  int k, rc;
  if ((k = ttb_input_index(m, name, err)) < 0) return k;
  if (st && (rc = check_store(m, name, st, err))) return rc;
  if (st) {
    copy = *st;
    if (st->s.x && uniform(st->s.x, st->s.n, &copy.h)) copy.x0 = st->s.x[0], copy.s.x = NULL;
    values = malloc(sizeof(double) * (size_t)st->s.n);
    x = copy.s.x ? malloc(sizeof(double) * (size_t)st->s.n) : NULL;
    file = st->s.file ? strdup(st->s.file) : NULL;
    if (!values || (copy.s.x && !x) || (st->s.file && !file)) {
      free(values);
      free(x);
      free(file);
      return ttb_fail(err, TTB_ENOMEM, "model %s: no memory for input %s", m->name, name);
    }
    memcpy(values, st->s.values, sizeof(double) * (size_t)st->s.n);
    if (x) memcpy(x, st->s.x, sizeof(double) * (size_t)st->s.n);
    copy.s.values = values, copy.s.x = x, copy.s.file = file;
  }
  free((double *)in->inputs[k].s.values);
  free((double *)in->inputs[k].s.x);
  free((char *)in->inputs[k].s.file);
  if (st) in->inputs[k] = copy;
  else memset(&in->inputs[k], 0, sizeof in->inputs[k]);
  in->updated = 0;
  return 0;
}

int ttb_instance_attach(ttb_instance *in, const char *name, const ttb_profile *pr,
                        ttb_error *err) {
  ttb_input_store st;
  memset(&st, 0, sizeof st);
  if (pr) st.x0 = pr->x0, st.h = pr->h, st.s.n = pr->n, st.s.values = pr->values;
  return attach(in, name, pr ? &st : NULL, err);
}

int ttb_instance_attach_samples(ttb_instance *in, const char *name, const ttb_samples *s,
                                ttb_error *err) {
  ttb_input_store st;
  memset(&st, 0, sizeof st);
  if (s) st.s = *s;
  return attach(in, name, s ? &st : NULL, err);
}

int ttb_instance_attach_shape(ttb_instance *in, const char *name, const ttb_samples *s,
                              ttb_error *err) {
  ttb_input_store st;
  memset(&st, 0, sizeof st);
  st.s = *s;
  st.zero_beyond = 1;
  return attach(in, name, &st, err);
}

int ttb_instance_attach_file(ttb_instance *in, const char *name, const char *path,
                             ttb_error *err) {
  ttb_profile_data d;
  int k, rc;
  if ((k = ttb_input_index(in->model, name, err)) < 0) return k;
  if ((rc = ttb_profile_read(path, name, in->model->input_units[k], &d, err))) {
    if (rc == TTB_EIO && err) {
      char msg[TTB_ERROR_MAX];
      snprintf(msg, sizeof msg, "%s", err->msg);
      ttb_fail(err, rc, "input %s: %s", name, msg);
    }
    return rc;
  }
  rc = ttb_instance_attach_samples(in, name, &d.s, err);
  ttb_profile_data_free(&d);
  return rc;
}

int ttb_instance_input_assign(ttb_instance *in, const char *assignment, ttb_error *err) {
  const char *eq = strchr(assignment, '=');
  char name[256];
  if (!eq || eq == assignment || !eq[1] || (size_t)(eq - assignment) >= sizeof name)
    return ttb_fail(err, TTB_EINVAL, "input '%.200s': expected NAME=FILE, e.g. zeta_R=rails.csv",
                    assignment);
  snprintf(name, sizeof name, "%.*s", (int)(eq - assignment), assignment);
  return ttb_instance_attach_file(in, name, eq + 1, err);
}

long ttb_instance_input_range(const ttb_instance *in, int k, double *first, double *last) {
  const ttb_input_store *st = &in->inputs[k];
  if (!st->s.n) return 0;
  *first = position(st, 0);
  *last = position(st, st->s.n - 1);
  return st->s.n;
}

/* ---- where the model reads an input ---- */

/* The model evaluated with input k's table replaced: at two states, its rhs
   and outputs (and their return codes) per time, for the reference table
   (zero everywhere) and for probes. */
typedef struct probe {
  const ttb_instance *in;
  int k;
  double *w, *tab;       /* in->w with a probe table for input k at tab */
  double *state[2];      /* x0 and a fixed small state */
  double *ref, *cur;     /* per state: rc, xdot (nx), y (ny) */
  long len;              /* doubles per state in ref, cur */
  double t;              /* the time of ref */
} probe;

/* tab = 1 + u + u^2 (u from lo) on [lo, hi), zero elsewhere (beyond
   hi + 2 the spline is zero anyway): ζ, ζ' and ζ'' all non-zero where marked. */
static void probe_table(double *tab, double lo, double hi, int marked) {
  const double knots[PROBE_POINTS] = {lo, hi, hi + 1, hi + 2}, zero[PROBE_POINTS] = {0};
  double *c = tab + 5 + 2 * PROBE_POINTS; /* the first interval's c0..c3 (ttb_spline.h) */
  ttb_spline_build_knots(knots, zero, PROBE_POINTS, tab);
  c[0] = c[1] = c[2] = marked ? 1.0 : 0.0;
}

/* Evaluates the model at time t at both states into out. */
static void evaluate(const probe *pb, double t, double *out) {
  const ttb_model *m = pb->in->model;
  int s;
  for (s = 0; s < 2; s++) {
    double *o = out + s * pb->len, *xdot = o + 1, *y = xdot + m->nx;
    memset(o, 0, sizeof(double) * (size_t)pb->len);
    o[0] = m->rhs(t, pb->state[s], pb->in->p, pb->w, xdot);
    if (o[0] == 0 && m->ny > 0) o[0] = m->outputs(t, pb->state[s], xdot, pb->in->p, pb->w, y);
  }
}

/* Whether the model reads input k at some position in [lo, hi) at time t. */
static int reads_in(probe *pb, double t, double lo, double hi) {
  if (!(lo < hi)) return 0;
  if (pb->t != t) {
    probe_table(pb->tab, lo, hi, 0);
    evaluate(pb, t, pb->ref);
    pb->t = t;
  }
  probe_table(pb->tab, lo, hi, 1);
  evaluate(pb, t, pb->cur);
  return memcmp(pb->ref, pb->cur, sizeof(double) * 2 * (size_t)pb->len) != 0;
}

static void probe_free(probe *pb) {
  free(pb->w);
  free(pb->state[0]);
  free(pb->ref);
}

static int probe_init(probe *pb, const ttb_instance *in, int k, ttb_error *err) {
  const ttb_model *m = in->model;
  long i;
  memset(pb, 0, sizeof *pb);
  pb->in = in, pb->k = k, pb->t = NAN;
  pb->len = 1 + m->nx + m->ny;
  pb->w = malloc(sizeof(double) * (size_t)(in->nw + TTB_SPLINE_KNOTS_SIZE(PROBE_POINTS)));
  pb->state[0] = malloc(sizeof(double) * 2 * (size_t)m->nx);
  pb->ref = malloc(sizeof(double) * 4 * (size_t)pb->len);
  if (!pb->w || !pb->state[0] || !pb->ref) {
    probe_free(pb);
    return ttb_fail(err, TTB_ENOMEM, "model %s: out of memory checking input %s", m->name,
                    m->input_names[k]);
  }
  memcpy(pb->w, in->w, sizeof(double) * (size_t)in->nw);
  pb->tab = pb->w + in->nw;
  pb->w[m->input_base + k] = (double)in->nw;
  pb->state[1] = pb->state[0] + m->nx;
  memcpy(pb->state[0], in->x0, sizeof(double) * (size_t)m->nx);
  for (i = 0; i < m->nx; i++) pb->state[1][i] = 1e-3 * sin(1.7 * (double)i + 0.3);
  pb->cur = pb->ref + 2 * pb->len;
  return 0;
}

/* The lowest (hi_side = 0) or highest position read in [lo, hi] at t, known
   to hold one, to 1e-9 m (relative beyond 1 m). */
static double extreme(probe *pb, double t, double lo, double hi, int hi_side) {
  int it;
  for (it = 0; it < 200 && hi - lo > 1e-9 * fmax(1.0, fabs(lo) + fabs(hi)); it++) {
    double mid = lo + (hi - lo) / 2;
    int below = reads_in(pb, t, hi_side ? mid : lo, hi_side ? hi : mid);
    if (hi_side ? below : !below) lo = mid;
    else hi = mid;
  }
  return lo + (hi - lo) / 2;
}

int ttb_instance_input_span(const ttb_instance *in, int k, double t0, double t1, int *read,
                            double *lo, double *hi, ttb_error *err) {
  probe pb;
  int s, rc;
  if (k < 0 || k >= in->model->ninput)
    return ttb_fail(err, TTB_EINVAL, "model %s has no input %d", in->model->name, k);
  if ((rc = probe_init(&pb, in, k, err))) return rc;
  *read = 0, *lo = *hi = NAN;
  for (s = 0; s <= PROBE_TIMES; s++) {
    double t = t1 > t0 ? t0 + (t1 - t0) * s / PROBE_TIMES : t0;
    if (reads_in(&pb, t, -PROBE_FAR, PROBE_FAR)) {
      double a = extreme(&pb, t, -PROBE_FAR, PROBE_FAR, 0);
      double b = extreme(&pb, t, -PROBE_FAR, PROBE_FAR, 1);
      if (!*read || a < *lo) *lo = a;
      if (!*read || b > *hi) *hi = b;
      *read = 1;
    }
    if (t1 <= t0) break;
  }
  probe_free(&pb);
  return 0;
}

int ttb_instance_input_reach(const ttb_instance *in, int k, double t, int *read, double *lo,
                             double *hi, ttb_error *err) {
  return ttb_instance_input_span(in, k, t, t, read, lo, hi, err);
}

/* The message of an input read beyond its profile [a, b]: lo at t_lo (below
   a) and/or hi at t_hi (above b), NAN for a side within. */
static int beyond(const ttb_instance *in, int k, double a, double b, double lo, double t_lo,
                  double hi, double t_hi, double t0, double t1, ttb_error *err) {
  const ttb_model *m = in->model;
  const ttb_input_store *st = &in->inputs[k];
  char msg[TTB_ERROR_MAX], at[400];
  int n = 0;
  if (!isnan(lo))
    n += snprintf(msg + n, sizeof msg - (size_t)n, "%sthe profile of input %s starts at x = %.6g m, "
                  "but model %s reads it from x = %.6g m (at t = %.6g s)",
                  where_sample(st, 0, at, sizeof at), m->input_names[k], a, m->name, lo, t_lo);
  if (!isnan(hi) && n < (int)sizeof msg)
    n += snprintf(msg + n, sizeof msg - (size_t)n, "%s%sthe profile of input %s ends at x = %.6g m, "
                  "but model %s reads it up to x = %.6g m (at t = %.6g s)", n ? "\n" : "",
                  where_sample(st, 1, at, sizeof at), m->input_names[k], b, m->name, hi,
                  t_hi);
  if (n < (int)sizeof msg)
    snprintf(msg + n, sizeof msg - (size_t)n, "\nthe profile must cover every position the run "
             "reads, t = %.6g to %.6g s: lengthen it, or shorten the run", t0, t1);
  return ttb_fail(err, TTB_EINVAL, "%s", msg);
}

int ttb_instance_check_inputs(const ttb_instance *in, double t0, double t1, ttb_error *err) {
  const ttb_model *m = in->model;
  int k, s, rc;
  if (!in->updated)
    return ttb_fail(err, TTB_EINVAL, "model %s: check the inputs after ttb_instance_update",
                    m->name);
  for (k = 0; k < m->ninput; k++) {
    const ttb_input_store *st = &in->inputs[k];
    double a, b, lo = NAN, hi = NAN, t_lo = 0, t_hi = 0;
    probe pb;
    if (!st->s.n || st->zero_beyond) continue;
    a = position(st, 0), b = position(st, st->s.n - 1);
    if ((rc = probe_init(&pb, in, k, err))) return rc;
    for (s = 0; s <= PROBE_TIMES; s++) {
      double t = t1 > t0 ? t0 + (t1 - t0) * s / PROBE_TIMES : t0;
      if (reads_in(&pb, t, a - PROBE_FAR, a)) {
        double x = extreme(&pb, t, a - PROBE_FAR, a, 0);
        if (isnan(lo) || x < lo) lo = x, t_lo = t;
      }
      if (reads_in(&pb, t, nextafter(b, INFINITY), b + PROBE_FAR)) {
        double x = extreme(&pb, t, b, b + PROBE_FAR, 1);
        if (isnan(hi) || x > hi) hi = x, t_hi = t;
      }
      if (t1 <= t0) break;
    }
    probe_free(&pb);
    if (!isnan(lo) || !isnan(hi)) return beyond(in, k, a, b, lo, t_lo, hi, t_hi, t0, t1, err);
  }
  return 0;
}
