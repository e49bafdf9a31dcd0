/* study.c: model set-up, crossings, modes and the parallel loop of the studies. */
#define _POSIX_C_SOURCE 200809L
#include "study.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ttb_integrate.h"
#include "ttb_modes.h"
#include "ttb_params.h"
#include "ttb_recorder.h"
#include "ttb_static.h"
#include "ttb_work.h"

int study_problem_init(study_problem *pb, const ttb_model *m, const char *const *names,
                       const double *values, int n, int want_x0, ttb_error *err) {
  int k, rc;
  memset(pb, 0, sizeof *pb);
  pb->m = m;
  pb->p = malloc(sizeof(double) * (size_t)(m->np + 1));
  pb->x0 = calloc((size_t)m->nx + 1, sizeof(double));
  if (!pb->p || !pb->x0) {
    study_problem_free(pb);
    return ttb_fail(err, TTB_ENOMEM, "model %s: out of memory", m->name);
  }
  ttb_params_defaults(m, pb->p);
  for (k = 0; k < n; k++) {
    int i = ttb_param_index(m, names[k]);
    if (i < 0) {
      study_problem_free(pb);
      return ttb_fail(err, TTB_EPARAM, "model %s has no parameter %s", m->name, names[k]);
    }
    pb->p[i] = values[k];
  }
  rc = 0;
  if (!(pb->w = ttb_work_new(m, pb->p, NULL, err)))
    rc = err ? err->status : TTB_EMODEL;
  else if (m->duration && (k = m->duration(pb->p, &pb->t_end)))
    rc = ttb_fail(err, TTB_EMODEL, "model %s: duration failed with code %d", m->name, k);
  else if (want_x0)
    rc = ttb_initial_state(m, pb->p, pb->w, 0.0, pb->x0, err);
  if (rc) study_problem_free(pb);
  return rc;
}

void study_problem_free(study_problem *pb) {
  free(pb->p);
  free(pb->w);
  free(pb->x0);
  memset(pb, 0, sizeof *pb);
}

int study_index(const ttb_model *m, char kind, const char *name, ttb_error *err) {
  const char *const *names = kind == 'r' ? m->report_names : m->output_names;
  int i, n = kind == 'r' ? m->nreport : m->ny;
  for (i = 0; i < n; i++)
    if (strcmp(names[i], name) == 0) return i;
  return ttb_fail(err, TTB_EINVAL, "model %s has no %s %s", m->name,
                  kind == 'r' ? "report" : "output", name);
}

int study_report(const study_problem *pb, const char *name, double *value, ttb_error *err) {
  const ttb_model *m = pb->m;
  double *r;
  int i = study_index(m, 'r', name, err), rc;
  if (i < 0) return i;
  if (!(r = malloc(sizeof(double) * (size_t)m->nreport)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  if ((rc = m->reports(pb->p, r)))
    rc = ttb_fail(err, TTB_EMODEL, "model %s: reports failed with code %d", m->name, rc);
  else
    *value = r[i];
  free(r);
  return rc;
}

int study_crossing(const study_problem *pb, double dt, const int *cols, int ncol,
                   ttb_recorder *r, ttb_error *err) {
  ttb_integrate_opts o;
  int rc;
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.dt = dt;
  o.out_every = 1;
  if ((rc = ttb_recorder_init(r, pb->m, pb->p, pb->w, cols, ncol, (long)(pb->t_end / dt) + 2,
                              err)))
    return rc;
  rc = ttb_integrate(pb->m, pb->p, pb->w, 0.0, pb->x0, pb->t_end, &o, ttb_recorder_output, r,
                     NULL, err);
  if (rc) ttb_recorder_free(r);
  return rc;
}

int study_thin(const ttb_record *in, long every, const char *const *names,
               const char *const *units, ttb_record *out, ttb_error *err) {
  long i;
  int rc;
  if (every < 1) every = 1;
  if ((rc = ttb_record_init(out, in->ncol, names ? names : in->names, units ? units : in->units,
                            in->nrow / every + 2, err)))
    return rc;
  for (i = 0; i < in->nrow; i += every)
    if ((rc = ttb_record_append(out, TTB_RECORD_AT(in, i, -1), &TTB_RECORD_AT(in, i, 0), err)))
      return rc;
  if (in->nrow > 0 && (in->nrow - 1) % every != 0)
    rc = ttb_record_append(out, TTB_RECORD_AT(in, in->nrow - 1, -1),
                           &TTB_RECORD_AT(in, in->nrow - 1, 0), err);
  return rc;
}

int study_modes(const study_problem *pb, const char *patterns, int *n, double *omega2,
                double *share, int *keep, ttb_error *err) {
  const ttb_model *m = pb->m;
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
    rc = ttb_modes(m, pb->p, pb->w, 0.0, pb->x0, keep, *n, omega2, phi, err);
  }
  if (rc == 0 && (rc = m->mass(0.0, pb->x0, pb->p, pb->w, M)))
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

typedef struct pool {
  study_job job;
  void *ctx;
  int n, next, failed_at, status;
  ttb_error *err;
  pthread_mutex_t lock;
} pool;

static void *worker(void *arg) {
  pool *pl = arg;
  ttb_error err;
  for (;;) {
    int i, rc;
    pthread_mutex_lock(&pl->lock);
    i = pl->failed_at < pl->n ? pl->n : pl->next++; /* stop after a failure */
    pthread_mutex_unlock(&pl->lock);
    if (i >= pl->n) return NULL;
    ttb_error_clear(&err);
    if (!(rc = pl->job(pl->ctx, i, &err))) continue;
    pthread_mutex_lock(&pl->lock);
    if (i < pl->failed_at) {
      pl->failed_at = i;
      pl->status = rc;
      if (pl->err) *pl->err = err;
    }
    pthread_mutex_unlock(&pl->lock);
  }
}

int study_parallel(study_job job, void *ctx, int n, int nthreads, ttb_error *err) {
  pthread_t th[64];
  pool pl;
  int k, started = 0;
  pl.job = job, pl.ctx = ctx, pl.n = n, pl.next = 0, pl.failed_at = n, pl.status = 0;
  pl.err = err;
  pthread_mutex_init(&pl.lock, NULL);
  if (nthreads > 64) nthreads = 64;
  for (k = 1; k < nthreads && k < n; k++)
    if (pthread_create(&th[started], NULL, worker, &pl) == 0) started++;
  worker(&pl); /* this thread works too */
  for (k = 0; k < started; k++) pthread_join(th[k], NULL);
  pthread_mutex_destroy(&pl.lock);
  return pl.status;
}

int study_cores(void) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int)n : 1;
}

double study_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
