/*
 * ttb_sweep_job.h: what the threads and the MPI ranks of a running sweep
 * share (internal to ttb_sweep_run.c and ttb_sweep_mpi.c): the points still
 * to hand out, and, on the writer, the results, the rows and the file.
 */
#ifndef TTB_SWEEP_JOB_H
#define TTB_SWEEP_JOB_H

#include <pthread.h>

#include "ttb_sweep_run.h"

typedef struct ttb_sweep_job {
  const ttb_sweep *s;
  const ttb_sweep_run_opts *o;
  pthread_mutex_t lock;
  long *pending, npending, next; /* the points to run, in grid order; the next one */
  long ndone;                    /* delivered in this run */
  double *results;               /* writer: npoints x nstats, or NULL */
  char **rows;                   /* writer: the row of each point done, or NULL */
  int fd;                        /* writer: the result file, or -1 */
  int failed;                    /* the sweep stops: no point is handed out */
  ttb_error err;                 /* the first failure */
  int serve;                     /* MPI rank 0: thread 0 answers the other ranks */
  int remote;                    /* MPI rank 0: worker threads on the other ranks */
  double t0, shown;              /* start, last progress line */
} ttb_sweep_job;

/* The next point to run, or -1 when none is left or the sweep failed. */
long ttb_sweep_job_next(ttb_sweep_job *j);

/* Point i is done with statistics stats (writer): kept, its row written. */
void ttb_sweep_job_deliver(ttb_sweep_job *j, long i, const double *stats);

/* The sweep failed with err (the first failure is kept). */
void ttb_sweep_job_fail(ttb_sweep_job *j, const ttb_error *err);

#endif
