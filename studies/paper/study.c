/* study.c: model instances, crossings (ttb_simulate) and modes of the studies. */
#include "study.h"

#include <stdlib.h>
#include <string.h>

#include "ttb_integrate.h"
#include "ttb_modes.h"
#include "ttb_names.h"
#include "ttb_simulate.h"

ttb_instance *study_instance(const ttb_model *m, const char *const *names, const double *values,
                             int n, int want_x0, ttb_error *err) {
  ttb_instance *in = ttb_instance_new(m, err);
  int k, rc = in ? 0 : TTB_ENOMEM;
  for (k = 0; rc == 0 && k < n; k++) rc = ttb_instance_set(in, names[k], values[k], err);
  if (rc == 0) rc = want_x0 ? ttb_instance_equilibrium(in, 0.0, err) : ttb_instance_update(in, err);
  if (rc == 0) return in;
  ttb_instance_free(in);
  return NULL;
}

int study_output(const ttb_model *m, const char *name, ttb_error *err) {
  int i = ttb_output_index(m, name);
  return i >= 0 ? i : ttb_fail(err, TTB_EINVAL, "model %s has no output %s", m->name, name);
}

/* The recorder of a crossing, set up by ttb_simulate's ready hook. */
typedef struct crossing {
  ttb_recorder *r;
  const int *cols;
  int ncol;
  double dt;
} crossing;

static int ready(void *ctx, const ttb_instance *in, const ttb_simulate_start *st,
                 ttb_error *err) {
  crossing *c = ctx;
  return ttb_recorder_init(c->r, in, c->cols, c->ncol, (long)(st->t_end / c->dt) + 2, err);
}

static int record(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  return ttb_recorder_output(((crossing *)ctx)->r, t, x, xdot, err);
}

int study_crossing(ttb_instance *in, double dt, const int *cols, int ncol, ttb_recorder *r,
                   ttb_error *err) {
  crossing c = {r, cols, ncol, dt};
  ttb_simulate_opts o;
  int rc;
  memset(r, 0, sizeof *r);
  ttb_simulate_defaults(&o);
  o.integ.method = ttb_rk4;
  o.integ.dt = dt;
  o.integ.out_every = 1;
  o.ready = ready;
  if ((rc = ttb_simulate(in, &o, record, &c, NULL, err))) ttb_recorder_free(r);
  return rc;
}

int study_kept_crossing(ttb_instance *in, double dt, const int *cols, int ncol,
                        const char *const *names, const char *const *units, ttb_history *kept,
                        ttb_summary_stat *stat, ttb_error *err) {
  ttb_recorder r;
  int rc = study_crossing(in, dt, cols, ncol, &r, err);
  if (rc) return rc;
  ttb_summary_compute(&r.rec, stat);
  *kept = r.rec; /* the recorder lets go of it */
  kept->names = names;
  kept->units = units;
  memset(&r.rec, 0, sizeof r.rec);
  ttb_recorder_free(&r);
  return 0;
}

int study_modes(const ttb_instance *in, const char *patterns, int *n, double *omega2,
                double *share, int *keep, ttb_error *err) {
  const ttb_model *m = in->model;
  int nq = m->nq, i, j, rc;
  double *phi = malloc(sizeof(double) * (size_t)nq * nq);
  double *M = malloc(sizeof(double) * (size_t)nq * nq);
  if (!phi || !M) {
    free(phi), free(M);
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  }
  *n = nq;
  for (i = 0; i < nq; i++) keep[i] = i;
  rc = patterns ? ttb_coords_matching(m, patterns, keep, err) : nq;
  if (rc >= 0) {
    *n = rc;
    rc = ttb_modes(m, in->p, in->w, 0.0, in->x0, keep, *n, omega2, phi, err);
  }
  if (rc == 0 && (rc = m->mass(0.0, in->x0, in->p, in->w, M)))
    rc = ttb_fail(err, TTB_EMODEL, "model %s: mass failed with code %d", m->name, rc);
  for (i = 0; rc == 0 && i < *n; i++) {
    double total = 0.0;
    for (j = 0; j < *n; j++) {
      double a = phi[*n * i + j];
      share[*n * i + j] = a * a * M[keep[j] + (long)keep[j] * nq];
      total += share[*n * i + j];
    }
    for (j = 0; j < *n; j++) share[*n * i + j] /= total > 0.0 ? total : 1.0;
  }
  free(phi), free(M);
  return rc;
}
