/* ttb_sweep_run.c: a sweep's points over threads and MPI ranks, its file and progress. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sweep_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ttb_hash.h"
#include "ttb_parallel.h"
#include "ttb_sweep_file.h"
#include "ttb_sweep_job.h"
#include "ttb_sweep_mpi.h"

#define PROGRESS_EVERY 0.25 /* seconds between progress lines */

void ttb_sweep_run_defaults(ttb_sweep_run_opts *o) { memset(o, 0, sizeof *o); }

long ttb_sweep_job_next(ttb_sweep_job *j) {
  long i = -1;
  pthread_mutex_lock(&j->lock);
  if (!j->failed && j->next < j->npending) i = j->pending[j->next++];
  pthread_mutex_unlock(&j->lock);
  return i;
}

void ttb_sweep_job_fail(ttb_sweep_job *j, const ttb_error *err) {
  pthread_mutex_lock(&j->lock);
  if (!j->failed) {
    j->failed = 1;
    j->err = *err;
  }
  pthread_mutex_unlock(&j->lock);
}

/* "1 min 5 s", "12 s" */
static const char *duration(double sec, char *buf, size_t size) {
  if (sec >= 60.0) snprintf(buf, size, "%.0f min %02.0f s", floor(sec / 60.0), fmod(sec, 60.0));
  else snprintf(buf, size, "%.0f s", sec);
  return buf;
}

/* The progress line (lock held). */
static void progress(ttb_sweep_job *j, int last) {
  double now = ttb_now(), rate;
  char left[32];
  if (!j->o->progress || (!last && now - j->shown < PROGRESS_EVERY)) return;
  j->shown = now;
  rate = j->ndone / fmax(now - j->t0, 1e-9);
  fprintf(stderr, "\rttb sweep: %ld/%ld points, %.1f points/s, %s left   ", j->ndone,
          j->npending, rate,
          duration(rate > 0.0 ? (double)(j->npending - j->ndone) / rate : 0.0, left, sizeof left));
  if (last) fputc('\n', stderr);
  fflush(stderr);
}

void ttb_sweep_job_deliver(ttb_sweep_job *j, long i, const double *stats) {
  const ttb_sweep *s = j->s;
  char *row = ttb_sweep_file_row(s, i, stats);
  ttb_error err;
  pthread_mutex_lock(&j->lock);
  if (j->results) memcpy(j->results + i * s->nstats, stats, sizeof(double) * (size_t)s->nstats);
  if (!row) {
    pthread_mutex_unlock(&j->lock);
    ttb_fail(&err, TTB_ENOMEM, "out of memory for the rows");
    ttb_sweep_job_fail(j, &err);
    return;
  }
  free(j->rows[i]);
  j->rows[i] = row;
  j->ndone++;
  if (j->fd >= 0 && ttb_sweep_file_append(j->fd, j->o->path, row, &err)) {
    pthread_mutex_unlock(&j->lock);
    ttb_sweep_job_fail(j, &err);
    return;
  }
  progress(j, 0);
  pthread_mutex_unlock(&j->lock);
}

/* A worker thread of this process: points from j (or, on rank 0's thread 0,
   the other ranks' requests). */
static void worker(void *ctx, int k) {
  ttb_sweep_job *j = ctx;
  ttb_instance *in;
  double *stats;
  ttb_error err;
  long i;
  if (k == 0 && j->serve) {
    ttb_sweep_mpi_serve(j);
    return;
  }
  if (ttb_sweep_mpi_rank() > 0) {
    ttb_sweep_mpi_work(j, k);
    return;
  }
  in = ttb_instance_new(j->s->m, &err);
  stats = malloc(sizeof(double) * (size_t)(j->s->nstats + 1));
  if (!in || !stats) {
    ttb_fail(&err, TTB_ENOMEM, "out of memory for a worker thread");
    ttb_sweep_job_fail(j, &err);
  }
  while (in && stats && (i = ttb_sweep_job_next(j)) >= 0) {
    if (ttb_sweep_point(j->s, in, i, stats, &err)) {
      ttb_sweep_job_fail(j, &err);
      break;
    }
    ttb_sweep_job_deliver(j, i, stats);
  }
  ttb_instance_free(in);
  free(stats);
}

/* The writer's part of the set-up: the file (resumed rows) and the pending points. */
static int prepare(ttb_sweep_job *j, ttb_sweep_report *rep, ttb_error *err) {
  const ttb_sweep *s = j->s;
  long i;
  int rc = 0;
  if (!(j->rows = calloc((size_t)s->npoints, sizeof *j->rows)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for %ld rows", s->npoints);
  if (j->o->path &&
      (rc = ttb_sweep_file_open(s, j->o->path, j->o->resume, j->rows, j->results, &rep->kept,
                                &j->fd, j->o->log, err)))
    return rc;
  if (rep->kept && j->o->log)
    fprintf(j->o->log, "%s: %ld of %ld points done before, %ld to run\n", j->o->path,
            rep->kept, s->npoints, s->npoints - rep->kept);
  for (i = 0; i < s->npoints; i++)
    if (!j->rows[i]) j->pending[j->npending++] = i;
  return 0;
}

/* The threads of this process: its share of the cores unless told. */
static int thread_count(const ttb_sweep_run_opts *o) {
  int n = o->threads > 0 ? o->threads : ttb_cores() / ttb_sweep_mpi_local_size();
  if (n < 1) n = 1;
  if (ttb_sweep_mpi_rank() > 0 && n > 1 && !ttb_sweep_mpi_threads_ok()) n = 1;
  return n;
}

/* Across ranks: every rank runs this sweep, the one rank 0 writes (the same
   model, grid, overrides, inputs, integrator and statistics: its file
   header), or TTB_EINVAL naming the first that does not; a rank started with
   other arguments would mix its rows in, or read beyond a shorter axis. */
static int same_sweep(const ttb_sweep *s, ttb_error *err) {
  char *header = ttb_sweep_file_header(s);
  uint64_t h = header ? ttb_hash_bytes(TTB_HASH_START, header, strlen(header)) : 0;
  int other;
  free(header);
  if ((other = ttb_sweep_mpi_differs(h)) < 0) return 0;
  return ttb_fail(err, TTB_EINVAL, "MPI rank %d was started with another sweep than rank 0's "
                  "(its model, grid, --set, inputs, integration options or statistics differ, "
                  "or it ran out of memory): start every rank with the same arguments", other);
}

/* Across ranks: every one set up, or the failure named on rank 0. */
static int agree(int rc, ttb_error *err) {
  int bad = ttb_sweep_mpi_agree(rc != 0);
  if (bad && rc == 0)
    rc = ttb_fail(err, TTB_EINVAL, "MPI rank %d could not set up the sweep (its message is "
                  "above)", bad - 1);
  return rc;
}

int ttb_sweep_run(const ttb_sweep *s, const ttb_sweep_run_opts *o, double *results,
                  ttb_sweep_report *rep, ttb_error *err) {
  ttb_sweep_job j;
  int rank = ttb_sweep_mpi_rank(), rc = 0;
  long i;
  memset(rep, 0, sizeof *rep);
  memset(&j, 0, sizeof j);
  j.s = s, j.o = o, j.fd = -1, j.results = rank == 0 ? results : NULL;
  rep->writer = rank == 0;
  rep->ranks = ttb_sweep_mpi_size();
  rep->threads = thread_count(o);
  if (s->nstats < 1) rc = ttb_fail(err, TTB_EINVAL, "the sweep collects no statistic");
  else if (!(j.pending = malloc(sizeof(long) * (size_t)s->npoints)))
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory for %ld points", s->npoints);
  else if (rank == 0)
    rc = prepare(&j, rep, err);
  if (rep->ranks > 1) {
    rc = agree(rc, err);
    if (rc == 0) rc = same_sweep(s, err);
    j.remote = ttb_sweep_mpi_sum_others(rep->threads);
    j.serve = rank == 0;
  }
  if (rc == 0) {
    pthread_mutex_init(&j.lock, NULL);
    j.t0 = j.shown = ttb_now();
    ttb_parallel_threads(worker, &j, rep->threads + j.serve);
    pthread_mutex_destroy(&j.lock);
    rep->seconds = ttb_now() - j.t0;
    rep->run = j.ndone;
    if (rank == 0) progress(&j, 1);
  }
  if (j.fd >= 0) close(j.fd);
  if (rc == 0 && j.failed && rank == 0) {
    *err = j.err;
    rc = err->status ? err->status : TTB_EINVAL;
  }
  if (rc == 0 && rank == 0 && o->path) rc = ttb_sweep_file_finish(s, o->path, j.rows, err);
  for (i = 0; j.rows && i < s->npoints; i++) free(j.rows[i]);
  free(j.rows);
  free(j.pending);
  return rc;
}
