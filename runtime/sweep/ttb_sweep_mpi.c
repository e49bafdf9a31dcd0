/* ttb_sweep_mpi.c: a sweep's points over MPI ranks; with TTB_HAVE_MPI unset
   (CMake found no MPI) a single process that refuses a launcher's ranks. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sweep_mpi.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The launcher's variable, when set. */
static const char *launcher_env(void) {
  static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", NULL};
  int k;
  for (k = 0; vars[k]; k++)
    if (getenv(vars[k])) return vars[k];
  return NULL;
}

int ttb_sweep_mpi_launched(void) { return launcher_env() != NULL; }

#ifdef TTB_HAVE_MPI
#include <mpi.h>

#define TAG_WORK 1    /* worker -> rank 0: {kind, thread, point, statistics...} */
#define TAG_TEXT 2    /* worker -> rank 0: the message of a failure */
#define TAG_REPLY 100 /* + thread: rank 0 -> worker: the next point, or -1 */
#define POLL_MIN_NS 20000   /* rank 0 looks for messages this soon after one, */
#define POLL_MAX_NS 1000000 /* backing off to this while none comes */

enum { MSG_REQUEST, MSG_RESULT, MSG_FAIL, MSG_BYE };

static int running, rank, size = 1, local_size = 1, threads_ok;

int ttb_sweep_mpi_start(ttb_error *err) {
  int provided, ls;
  const char *local = getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  if (running || !ttb_sweep_mpi_launched()) return 0;
  if (MPI_Init_thread(NULL, NULL, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS)
    return ttb_fail(err, TTB_EINVAL, "MPI_Init failed (started by a launcher: %s is set)",
                    launcher_env());
  running = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  threads_ok = provided >= MPI_THREAD_MULTIPLE;
  ls = local ? atoi(local) : 1;
  local_size = ls > 0 ? ls : 1;
  return 0;
}

void ttb_sweep_mpi_stop(void) {
  if (running) MPI_Finalize();
  running = 0;
}

int ttb_sweep_mpi_rank(void) { return rank; }
int ttb_sweep_mpi_size(void) { return size; }
int ttb_sweep_mpi_local_size(void) { return local_size; }
int ttb_sweep_mpi_threads_ok(void) { return threads_ok; }

int ttb_sweep_mpi_agree(int failed) {
  int mine = failed ? rank : size, first = size;
  if (!running) return failed ? 1 : 0;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return first < size ? first + 1 : 0;
}

int ttb_sweep_mpi_sum_others(int v) {
  int mine = rank > 0 ? v : 0, sum = 0;
  if (!running) return 0;
  MPI_Reduce(&mine, &sum, 1, MPI_INT, MPI_SUM, 0, MPI_COMM_WORLD);
  return rank == 0 ? sum : 0;
}

int ttb_sweep_mpi_differs(uint64_t v) {
  uint64_t v0 = v;
  int mine, first = size;
  if (!running) return -1;
  MPI_Bcast(&v0, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  mine = v0 != v ? rank : size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return first < size ? first : -1;
}

static void reply(int to, int thread, long point) {
  MPI_Send(&point, 1, MPI_LONG, to, TAG_REPLY + thread, MPI_COMM_WORLD);
}

void ttb_sweep_mpi_serve(ttb_sweep_job *j) {
  const int n = 3 + j->s->nstats;
  double *msg = malloc(sizeof(double) * (size_t)n);
  struct timespec nap = {0, POLL_MIN_NS};
  int byes = 0;
  while (msg && byes < j->remote) {
    MPI_Status st;
    int flag, kind, thread;
    MPI_Iprobe(MPI_ANY_SOURCE, TAG_WORK, MPI_COMM_WORLD, &flag, &st);
    if (!flag) { /* a blocking receive would spin on a core the workers need */
      nanosleep(&nap, NULL);
      nap.tv_nsec = nap.tv_nsec * 2 < POLL_MAX_NS ? nap.tv_nsec * 2 : POLL_MAX_NS;
      continue;
    }
    nap.tv_nsec = POLL_MIN_NS;
    MPI_Recv(msg, n, MPI_DOUBLE, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD, &st);
    kind = (int)msg[0], thread = (int)msg[1];
    if (kind == MSG_RESULT) ttb_sweep_job_deliver(j, (long)msg[2], msg + 3);
    if (kind == MSG_RESULT || kind == MSG_REQUEST) {
      reply(st.MPI_SOURCE, thread, ttb_sweep_job_next(j));
    } else if (kind == MSG_FAIL) {
      ttb_error err;
      MPI_Recv(err.msg, TTB_ERROR_MAX, MPI_CHAR, st.MPI_SOURCE, TAG_TEXT, MPI_COMM_WORLD, &st);
      err.msg[TTB_ERROR_MAX - 1] = '\0';
      err.status = (int)msg[2];
      ttb_sweep_job_fail(j, &err);
    } else {
      byes++;
    }
  }
  free(msg);
}

/* Sends {kind, thread, point, stats} to rank 0. */
static void tell(double *msg, int n, int kind, int thread, double point) {
  msg[0] = kind, msg[1] = thread, msg[2] = point;
  MPI_Send(msg, n, MPI_DOUBLE, 0, TAG_WORK, MPI_COMM_WORLD);
}

void ttb_sweep_mpi_work(ttb_sweep_job *j, int k) {
  const int n = 3 + j->s->nstats;
  double *msg = malloc(sizeof(double) * (size_t)n);
  ttb_error err;
  ttb_instance *in = ttb_instance_new(j->s->m, &err);
  long point;
  int inflight = 2, rc;
  if (!msg || !in) { /* nothing asked yet: sign off */
    free(msg);
    ttb_instance_free(in);
    msg = calloc(3, sizeof(double));
    if (msg) tell(msg, 3, MSG_BYE, k, 0);
    free(msg);
    return;
  }
  memset(msg, 0, sizeof(double) * (size_t)n);
  tell(msg, n, MSG_REQUEST, k, 0);
  tell(msg, n, MSG_REQUEST, k, 0); /* one in reserve: the next point is there when one ends */
  for (;;) {
    MPI_Recv(&point, 1, MPI_LONG, 0, TAG_REPLY + k, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    inflight--;
    if (point < 0) break;
    if ((rc = ttb_sweep_point(j->s, in, point, msg + 3, &err))) {
      tell(msg, n, MSG_FAIL, k, rc);
      MPI_Send(err.msg, (int)strlen(err.msg) + 1, MPI_CHAR, 0, TAG_TEXT, MPI_COMM_WORLD);
      ttb_sweep_job_fail(j, &err);
      break;
    }
    tell(msg, n, MSG_RESULT, k, (double)point);
    inflight++;
  }
  for (; inflight > 0; inflight--)
    MPI_Recv(&point, 1, MPI_LONG, 0, TAG_REPLY + k, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  tell(msg, n, MSG_BYE, k, 0);
  ttb_instance_free(in);
  free(msg);
}

#else /* no MPI: one process */

int ttb_sweep_mpi_start(ttb_error *err) {
  const char *n = getenv("OMPI_COMM_WORLD_SIZE");
  if (!n) n = getenv("PMI_SIZE");
  if (ttb_sweep_mpi_launched() && (!n || atoi(n) != 1))
    return ttb_fail(err, TTB_EINVAL, "started by an MPI launcher (%s is set), but this ttb was "
                    "built without MPI: install libopenmpi-dev and rebuild, or run it without "
                    "mpirun", launcher_env());
  return 0;
}

void ttb_sweep_mpi_stop(void) {}
int ttb_sweep_mpi_rank(void) { return 0; }
int ttb_sweep_mpi_size(void) { return 1; }
int ttb_sweep_mpi_local_size(void) { return 1; }
int ttb_sweep_mpi_threads_ok(void) { return 0; }
int ttb_sweep_mpi_agree(int failed) { return failed ? 1 : 0; }
int ttb_sweep_mpi_sum_others(int v) { return 0 * v; }
int ttb_sweep_mpi_differs(uint64_t v) { return (int)(0 * v) - 1; }
void ttb_sweep_mpi_serve(ttb_sweep_job *j) { (void)j; }
void ttb_sweep_mpi_work(ttb_sweep_job *j, int k) { (void)j, (void)k; }

#endif
