/*
 * ttb_spawn.h: starting the programs ttb needs (ttbgen, the C compiler,
 * gnuplot) from an argument vector, never through a shell, so that no path
 * or name can be read as a command. A child leads a process group of its
 * own and is sent SIGTERM when the process that started it dies
 * (PR_SET_PDEATHSIG), even by SIGKILL; ttb_spawn_kill_children (called from
 * the signal handlers of ttb_interrupt.h) sends SIGTERM to the whole group of
 * every child still running, so that what a child started in turn (the C
 * compiler's cc1 and as) dies with it. So a killed ttb leaves no generator
 * spinning: ttbgen, told by SIGTERM, ends its compiler's group and removes its
 * temporaries before it dies.
 */
#ifndef TTB_SPAWN_H
#define TTB_SPAWN_H

#include <stdio.h>
#include <sys/types.h>

#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_child {
  pid_t pid;
  FILE *in; /* the child's standard input when asked for, else NULL */
} ttb_child;

/* Starts argv[0] (looked up on the PATH when it holds no '/') with argv
   (NULL-terminated). Its standard output and error go to the file log (created
   0600, truncated; NULL: inherited); with want_stdin its standard input is a
   pipe at c->in, else /dev/null. */
int ttb_spawn(ttb_child *c, char *const argv[], const char *log, int want_stdin,
              ttb_error *err);

/* Closes c->in and waits for the child: 0 when it exited with status 0, else
   TTB_EGEN with "<what> failed (exit status N)" or "was killed by signal N". */
int ttb_spawn_wait(ttb_child *c, const char *what, ttb_error *err);

/* ttb_spawn_wait calling tick(ctx) about every 0.1 s while the child runs
   and once after it ended (tick NULL: ttb_spawn_wait), e.g. to pass on the
   progress a child writes into its log. */
int ttb_spawn_wait_ticking(ttb_child *c, const char *what, void (*tick)(void *ctx), void *ctx,
                           ttb_error *err);

/* Sends SIGTERM to the process group of every child still running
   (async-signal-safe). */
void ttb_spawn_kill_children(void);

#ifdef __cplusplus
}
#endif
#endif
