/*
 * ttb_sweep_run.h: running every point of a sweep (ttb_sweep.h) on the
 * cores of this machine and, in a program started by mpirun, on every MPI
 * rank (ttb_sweep_mpi.h), with its result file.
 *
 * Points are handed out one at a time, in grid order, to whichever thread or
 * rank is free (they may differ 60 times in cost); each point's run is the
 * same computation wherever it runs, so the results do not depend on the
 * number of threads or ranks. Rank 0 collects them and writes the file
 * (ttb_sweep_file.h): rows appended as points finish, the whole file in grid
 * order at the end, so an interrupted sweep can be resumed and still ends
 * with the same file.
 */
#ifndef TTB_SWEEP_RUN_H
#define TTB_SWEEP_RUN_H

#include <stdio.h>

#include "ttb_sweep.h"

typedef struct ttb_sweep_run_opts {
  const char *path; /* the result file; NULL: none */
  int resume;       /* keep the rows of a file of the same sweep, run the others */
  int threads;      /* worker threads of this process; 0: its share of the cores
                       (all of them, or cores / ranks on this node under MPI) */
  int progress;     /* a progress line on standard error (points, rate, time left) */
  FILE *log;        /* notes: rows kept, a partial line dropped; NULL: none */
} ttb_sweep_run_opts;

typedef struct ttb_sweep_report {
  int writer;       /* 1 on the process that holds the results (rank 0) */
  int ranks, threads; /* MPI ranks (1 without), worker threads of this process */
  long kept, run;   /* points kept from the file, points run now (all ranks) */
  double seconds;   /* wall time of the run */
} ttb_sweep_report;

/* Defaults: no file, no resume, threads 0, no progress line, no log. */
void ttb_sweep_run_defaults(ttb_sweep_run_opts *o);

/*
 * Runs the points of s and, on the writer, fills results[i nstats + k] with
 * statistic k of point i (npoints x nstats values; may be NULL when only the
 * file is wanted). The first failure stops the sweep: no new point is
 * started, its message names the point; the rows done stay in the file. On
 * a rank other than 0 a point's failure is reported by rank 0 and this call
 * returns 0; a failure to set up is returned on every rank.
 */
int ttb_sweep_run(const ttb_sweep *s, const ttb_sweep_run_opts *o, double *results,
                  ttb_sweep_report *rep, ttb_error *err);

#endif
