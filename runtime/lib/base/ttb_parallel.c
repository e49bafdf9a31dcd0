/* ttb_parallel.c: a pool of threads over job indices, the core count, the clock. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_parallel.h"

#include <pthread.h>
#include <time.h>
#include <unistd.h>

#define MAX_THREADS 256

typedef struct pool {
  ttb_job job;
  void *ctx;
  int n, next, failed_at, status;
  ttb_error *err;
  pthread_mutex_t lock;
} pool;

static void worker(void *arg, int k) {
  pool *pl = arg;
  ttb_error err;
  (void)k;
  for (;;) {
    int i, rc;
    pthread_mutex_lock(&pl->lock);
    i = pl->failed_at < pl->n ? pl->n : pl->next++; /* stop after a failure */
    pthread_mutex_unlock(&pl->lock);
    if (i >= pl->n) return;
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

int ttb_parallel(ttb_job job, void *ctx, int n, int nthreads, ttb_error *err) {
  pool pl;
  pl.job = job, pl.ctx = ctx, pl.n = n, pl.next = 0, pl.failed_at = n, pl.status = 0;
  pl.err = err;
  if (nthreads <= 0) nthreads = ttb_cores();
  pthread_mutex_init(&pl.lock, NULL);
  ttb_parallel_threads(worker, &pl, nthreads < n ? nthreads : n);
  pthread_mutex_destroy(&pl.lock);
  return pl.status;
}

typedef struct thread_arg {
  ttb_thread_fn fn;
  void *ctx;
  int k;
} thread_arg;

static void *thread_main(void *p) {
  thread_arg *a = p;
  a->fn(a->ctx, a->k);
  return NULL;
}

int ttb_parallel_threads(ttb_thread_fn fn, void *ctx, int nthreads) {
  pthread_t th[MAX_THREADS];
  thread_arg args[MAX_THREADS];
  int k, started = 0;
  if (nthreads > MAX_THREADS) nthreads = MAX_THREADS;
  for (k = 1; k < nthreads; k++) {
    args[started].fn = fn, args[started].ctx = ctx, args[started].k = k;
    if (pthread_create(&th[started], NULL, thread_main, &args[started]) != 0) break;
    started++;
  }
  fn(ctx, 0); /* this thread works too */
  for (k = 0; k < started; k++) pthread_join(th[k], NULL);
  return started + 1 < nthreads ? TTB_ENOMEM : 0;
}

int ttb_cores(void) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int)n : 1;
}

double ttb_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
