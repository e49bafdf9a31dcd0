/*
 * ttb_sweep_mpi.h: a sweep over MPI ranks (Open MPI), in the same ttb
 * program that runs alone: MPI starts only when the process was started by
 * an MPI launcher, which the environment tells before MPI_Init
 * (OMPI_COMM_WORLD_SIZE from mpirun, PMIX_RANK or PMI_SIZE from srun and
 * other launchers). Built without MPI, ttb refuses to run under a launcher
 * with more than one rank rather than run the whole sweep on each.
 *
 * The distribution: rank 0 keeps the points; a thread of every other rank
 * asks it for one point at a time (two requests in flight, so the next point
 * is there when one finishes), sends each point's statistics back with the
 * next request, and signs off when rank 0 has none left. Rank 0's own threads
 * take points directly; its main thread answers the others, polling (from
 * 20 us after a message, backing off to 1 ms) rather than blocking in MPI,
 * which would spin on a core the workers need.
 */
#ifndef TTB_SWEEP_MPI_H
#define TTB_SWEEP_MPI_H

#include <stdint.h>

#include "ttb_status.h"
#include "ttb_sweep_job.h"

/* 1 when an MPI launcher started this process (see above). */
int ttb_sweep_mpi_launched(void);

/* Starts MPI when launched (a no-op otherwise). TTB_EINVAL when launched
   with several ranks into a ttb built without MPI. */
int ttb_sweep_mpi_start(ttb_error *err);
void ttb_sweep_mpi_stop(void);

/* This process's rank, the number of ranks, the ranks on this node; 0, 1, 1
   when MPI is not running. */
int ttb_sweep_mpi_rank(void);
int ttb_sweep_mpi_size(void);
int ttb_sweep_mpi_local_size(void);
/* 1 when several threads of a rank may call MPI (MPI_THREAD_MULTIPLE). */
int ttb_sweep_mpi_threads_ok(void);

/* On every rank: 0 when no rank failed (failed = 0 everywhere), else 1 + the
   lowest failing rank. */
int ttb_sweep_mpi_agree(int failed);
/* The sum of v over ranks 1 .. size - 1, on rank 0 (0 elsewhere). */
int ttb_sweep_mpi_sum_others(int v);
/* On every rank: -1 when v is rank 0's v on every rank, else the lowest
   rank whose v differs (v: the hash of a rank's sweep). */
int ttb_sweep_mpi_differs(uint64_t v);

/* Rank 0's main thread: answers the other ranks' j->remote worker threads
   until each has signed off. */
void ttb_sweep_mpi_serve(ttb_sweep_job *j);
/* Worker thread k of a rank other than 0: runs the points rank 0 hands out. */
void ttb_sweep_mpi_work(ttb_sweep_job *j, int k);

#endif
