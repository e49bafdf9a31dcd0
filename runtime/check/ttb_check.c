/* ttb_check.c: the EN 1991-2 dynamic check of a bridge against HSLM-A (ttb_check.h). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_sweep.h"
#include "ttb_sweep_run.h"

#define STATIC_STEPS 2000      /* train positions per span in the static crossing */
#define FE_STATIC_MODES 25     /* sine modes of a finite-element deck's static deflection */
#define FE_PER_HALF_WAVE 4     /* elements per half-wave of the top mode */
static const double PI = 3.14159265358979323846;

void ttb_check_defaults(ttb_check_opts *o) {
  memset(o, 0, sizeof *o);
  ttb_integrate_defaults(&o->integ);
  o->integ.rtol = 1e-4;
}

int ttb_check_resonances(double n0, double D, double lo, double hi, double *v, int max) {
  int i, n = 0;
  for (i = 1; n < max && n0 * D / i >= lo; i++)
    if (n0 * D / i <= hi) v[n++] = n0 * D / i;
  return n;
}

/* The deck's modes in the model: its coordinates deck_q<i> (ttb.en1991.hslm_span). */
static int deck_modes(const ttb_model *m) {
  int i, n = 0;
  for (i = 0; i < m->nq; i++) n += strncmp(m->coord_names[i], "deck_q", 6) == 0;
  return n;
}

int ttb_check_elements(const ttb_bridge *b, int *n, ttb_error *err) {
  double f_max;
  int modes = ttb_en_modes(b->span, b->EI, b->mass, &f_max);
  *n = b->elements > 0 ? b->elements : FE_PER_HALF_WAVE * modes;
  if (*n > TTB_CHECK_ELEMENTS_MAX)
    return ttb_fail(err, TTB_EINVAL, "%s: n_0 = %.3g Hz: the %d modes up to %.3g Hz need %d "
                    "elements, more than %d", b->where, ttb_en_frequency(1, b->span, b->EI, b->mass),
                    modes, f_max, *n, TTB_CHECK_ELEMENTS_MAX);
  return 0;
}

/* The value of m's structural argument name, NaN when it has none. */
static double model_arg(const ttb_model *m, const char *name) {
  for (int i = 0; i < m->narg; i++)
    if (strcmp(m->arg_names[i], name) == 0) return m->arg_values[i];
  return NAN;
}

/* The finite-element deck: m laid out for b, its Rayleigh damping through n_0
   and the top mode at zeta, and the lowest damping ratio of the modes between. */
static int fe_deck(const ttb_bridge *b, const ttb_model *m, ttb_check_result *r,
                   ttb_error *err) {
  double w1 = 2.0 * PI * r->n0, w2 = 2.0 * PI * ttb_en_frequency(r->modes, b->span, b->EI, b->mass);
  int rc;
  r->fe_deck = 1;
  if ((rc = ttb_check_elements(b, &r->elements, err))) return rc;
  if (model_arg(m, "SPAN") != b->span || model_arg(m, "ELEMENTS") != r->elements)
    return ttb_fail(err, TTB_EINVAL, "%s: model %s is not laid out for a span of %g m in %d "
                    "elements (open models/hslm_fe_bridge.lua with --arg SPAN and ELEMENTS)",
                    b->where, m->name, b->span, r->elements);
  if (b->coupled)
    return ttb_fail(err, TTB_EINVAL, "%s: a deck of finite elements is checked with moving "
                    "forces only, not coupled vehicles", b->where);
  r->rayleigh_a = 2.0 * r->zeta * w1 * w2 / (w1 + w2);
  r->rayleigh_b = 2.0 * r->zeta / (w1 + w2);
  r->zeta_low = r->zeta, r->zeta_low_mode = 1;
  for (int i = 2; i < r->modes; i++) {
    double w = 2.0 * PI * ttb_en_frequency(i, b->span, b->EI, b->mass);
    double z = r->rayleigh_a / (2.0 * w) + r->rayleigh_b * w / 2.0;
    if (z < r->zeta_low) r->zeta_low = z, r->zeta_low_mode = i;
  }
  return 0;
}

/* The bridge's numbers that need no simulation. */
static int numbers(const ttb_bridge *b, const ttb_hslm_train *trains, const ttb_model *m,
                   ttb_check_result *r, ttb_error *err) {
  int j, rc;
  r->n0 = ttb_en_frequency(1, b->span, b->EI, b->mass);
  r->modes = ttb_en_modes(b->span, b->EI, b->mass, &r->f_max);
  if (!b->fe_deck && r->modes > deck_modes(m))
    return ttb_fail(err, TTB_EINVAL, "%s: n_0 = %.3g Hz: the modes up to %.3g Hz are %d, more "
                    "than the %d of models/ttb/en1991/hslm_span.lua, which needs n_0 of at least 1.2 Hz",
                    b->where, r->n0, r->f_max, r->modes, deck_modes(m));
  r->zeta_table = ttb_en_damping(b->structure, b->span);
  r->dzeta = ttb_en_extra_damping(b->span);
  r->zeta = r->zeta_table + r->dzeta;
  if (b->fe_deck && (rc = fe_deck(b, m, r, err))) return rc;
  r->phi2 = ttb_en_phi2(b->span);
  r->phi3 = ttb_en_phi3(b->span);
  r->phi = b->careful_track ? r->phi2 : r->phi3;
  r->acc_limit = ttb_en_acceleration_limit(b->ballasted);
  r->y_lm71 = ttb_en_lm71_midspan(b->span, b->EI);
  for (j = 0; j < TTB_HSLM_TRAINS; j++) {
    double P[TTB_HSLM_MAX_AXLES];
    int k;
    for (k = 0; k < trains[j].naxles; k++) P[k] = trains[j].P;
    r->y_stat[j] = ttb_en_static_crossing(b->span, b->EI, b->fe_deck ? FE_STATIC_MODES : r->modes,
                                          trains[j].x, P,
                                          trains[j].naxles, b->span / STATIC_STEPS);
  }
  return 0;
}

#define DECK_STATS 4 /* acc_q1, acc_mid, acc_q3, disp_mid; then max_abs and sperling per car */

/* The sweep of the check: bridge parameters set, speeds varied, and trains
   (the parameter train of the moving-force model) unless the model is one train. */
static int define(const ttb_bridge *b, const ttb_model *m, const ttb_check_result *r,
                  const ttb_check_opts *o, ttb_sweep *s, ttb_error *err) {
  static const char *const stats[DECK_STATS] = {"acc_q1:max_abs", "acc_mid:max_abs",
                                                "acc_q3:max_abs", "disp_mid:max_abs"};
  char sets[5][64], speeds[128], spec[TTB_SWEEP_TEXT];
  const char *set_ptrs[5];
  int k, rc, nsets = b->fe_deck ? 4 : 5;
  snprintf(sets[0], sizeof sets[0], "EI=%.17g", b->EI);
  snprintf(sets[1], sizeof sets[1], "mu=%.17g", b->mass);
  if (b->fe_deck) { /* the span is the model's argument SPAN */
    snprintf(sets[2], sizeof sets[2], "a=%.17g", r->rayleigh_a);
    snprintf(sets[3], sizeof sets[3], "b=%.17g", r->rayleigh_b);
  } else {
    snprintf(sets[2], sizeof sets[2], "L=%.17g", b->span);
    snprintf(sets[3], sizeof sets[3], "zeta=%.17g", r->zeta);
    snprintf(sets[4], sizeof sets[4], "modes=%d", r->modes);
  }
  for (k = 0; k < nsets; k++) set_ptrs[k] = sets[k];
  if ((rc = ttb_sweep_init(s, m, set_ptrs, nsets, err))) return rc;
  s->integ = o->integ;
  if (b->fe_deck && !o->user_method) s->integ.method = ttb_stepper_find("bdf");
  if (!o->user_atol) { /* a modal amplitude of the top mode whose acceleration is
                           1e-3 of the limit (bench_check: 1e-4 of the peaks); of a
                           finite-element deck, that deflection at a node */
    double w = 2.0 * PI * ttb_en_frequency(r->modes, b->span, b->EI, b->mass);
    s->integ.atol = 1e-3 * r->acc_limit / (w * w) * (b->fe_deck ? 1.0 : sqrt(b->span / 2.0));
  }
  snprintf(speeds, sizeof speeds, "v=%.10g:%.10g:%.10g", b->lowest_speed / 3.6,
           1.2 * b->line_speed / 3.6, b->speed_step / 3.6);
  if ((rc = ttb_sweep_vary(s, speeds, err)) ||
      (!b->coupled && (rc = ttb_sweep_vary(s, "train=1:10:1", err))))
    return rc;
  for (k = 0; k < DECK_STATS; k++)
    if ((rc = ttb_sweep_collect(s, stats[k], err))) return rc;
  for (k = 0; b->coupled && k < m->ny; k++) { /* car<k>_acc: every car body */
    const char *name = m->output_names[k];
    size_t n = strlen(name);
    if (strncmp(name, "car", 3) != 0 || n < 7 || strcmp(name + n - 4, "_acc") != 0) continue;
    snprintf(spec, sizeof spec, "%s:max_abs", name);
    if ((rc = ttb_sweep_collect(s, spec, err))) return rc;
    snprintf(spec, sizeof spec, "%s:sperling", name);
    if ((rc = ttb_sweep_collect(s, spec, err))) return rc;
  }
  return 0;
}

static void peak(ttb_check_peak *p, double value, int train, double speed) {
  if (value > p->value) p->value = value, p->train = train, p->speed = speed;
}

/* The envelopes and their extremes of train tr from its rows of the sweep's results. */
static void evaluate(const ttb_sweep *s, const double *rows, int tr, ttb_check_result *r) {
  double top = 0.0;
  long j;
  int k;
  for (j = 0; j < r->nspeeds; j++) {
    const double *st = rows + j * s->nstats;
    double a = st[0] > st[1] ? st[0] : st[1], v = r->speeds[j];
    long at = tr * r->nspeeds + j;
    if (st[2] > a) a = st[2];
    r->acc[at] = a;
    r->disp[at] = st[3];
    peak(&r->acc_max, a, tr, v);
    peak(&r->disp_max, st[3], tr, v);
    peak(&r->factor_max, st[3] / r->y_stat[tr], tr, v);
    if (st[3] / r->y_stat[tr] > top) top = st[3] / r->y_stat[tr];
    if (!r->coupled) continue;
    r->body[at] = r->wz[at] = 0.0;
    for (k = DECK_STATS; k + 1 < s->nstats; k += 2) {
      if (st[k] > r->body[at]) r->body[at] = st[k];
      if (st[k + 1] > r->wz[at]) r->wz[at] = st[k + 1];
    }
    peak(&r->body_max, r->body[at], tr, v);
    peak(&r->wz_max, r->wz[at], tr, v);
  }
  if (top * r->y_stat[tr] > r->dyn_deflection) r->dyn_deflection = top * r->y_stat[tr], r->dyn_train = tr;
}

int ttb_check_train_path(const char *path, const ttb_hslm_train *tr, char *buf, size_t size) {
  size_t n = strlen(path);
  if (n > 4 && strcmp(path + n - 4, ".csv") == 0) n -= 4;
  return snprintf(buf, size, "%.*s_%s.csv", (int)n, path, tr->name) >= (int)size;
}

/* One sweep: model m over the speeds (and the trains, for hslm_bridge), its
   rows from the first train's on into results. */
static int sweep(const ttb_bridge *b, const ttb_model *m, const ttb_check_opts *o,
                 const char *path, ttb_check_result *r, ttb_sweep *s, double **results,
                 ttb_error *err) {
  ttb_sweep_run_opts ro;
  ttb_sweep_report rep;
  int rc;
  if ((rc = define(b, m, r, o, s, err))) return rc;
  if (!(*results = malloc(sizeof(double) * (size_t)(s->npoints * s->nstats))))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the check of %s", b->file);
  ttb_sweep_run_defaults(&ro);
  ro.path = path;
  ro.resume = o->resume;
  ro.threads = o->threads;
  if ((rc = ttb_sweep_run(s, &ro, *results, &rep, err))) return rc;
  r->seconds += rep.seconds;
  r->threads = rep.threads;
  return 0;
}

/* The result arrays for n speeds. */
static int allocate(const ttb_bridge *b, long n, ttb_check_result *r, ttb_error *err) {
  size_t cells = (size_t)(n * TTB_HSLM_TRAINS);
  r->nspeeds = n;
  r->speeds = malloc(sizeof(double) * (size_t)n);
  r->acc = malloc(sizeof(double) * cells);
  r->disp = malloc(sizeof(double) * cells);
  if (r->coupled) {
    r->body = malloc(sizeof(double) * cells);
    r->wz = malloc(sizeof(double) * cells);
  }
  if (!r->speeds || !r->acc || !r->disp || (r->coupled && (!r->body || !r->wz)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the check of %s", b->file);
  return 0;
}

int ttb_check_run(const ttb_bridge *b, const ttb_hslm_train *trains,
                  const ttb_model *const *models, const ttb_check_opts *o, ttb_check_result *r,
                  ttb_error *err) {
  long j;
  int tr, rc = 0, nsweeps = b->coupled ? TTB_HSLM_TRAINS : 1;
  memset(r, 0, sizeof *r);
  r->coupled = b->coupled;
  if ((rc = numbers(b, trains, models[0], r, err))) return rc;
  for (tr = 0; rc == 0 && tr < nsweeps; tr++) {
    ttb_sweep s;
    double *results = NULL;
    char path[4096];
    const char *file = o->sweep_path;
    memset(&s, 0, sizeof s);
    if (file && b->coupled && ttb_check_train_path(file, &trains[tr], path, sizeof path))
      rc = ttb_fail(err, TTB_EINVAL, "%s: the path is too long", file);
    else if (file && b->coupled)
      file = path;
    if (rc == 0) rc = sweep(b, models[tr], o, file, r, &s, &results, err);
    if (rc == 0 && !r->speeds) {
      rc = allocate(b, s.axes[0].n, r, err);
      for (j = 0; rc == 0 && j < r->nspeeds; j++) r->speeds[j] = ttb_sweep_value(&s, 0, j);
    }
    for (j = 0; rc == 0 && j < (b->coupled ? 1 : TTB_HSLM_TRAINS); j++)
      evaluate(&s, results + j * r->nspeeds * s.nstats, b->coupled ? tr : (int)j, r);
    free(results);
    ttb_sweep_free(&s);
  }
  if (rc) ttb_check_free(r);
  return rc;
}

void ttb_check_free(ttb_check_result *r) {
  free(r->speeds);
  free(r->acc);
  free(r->disp);
  free(r->body);
  free(r->wz);
  r->speeds = r->acc = r->disp = r->body = r->wz = NULL;
}
