/* ttb_spawn.c: fork and exec with an argument vector, a log file and an optional pipe (Linux). */
#define _GNU_SOURCE
#include "ttb_spawn.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define MAX_CHILDREN 64

static volatile pid_t children[MAX_CHILDREN]; /* running children, 0: free slot */

static void remember(pid_t pid, pid_t was) {
  int i;
  for (i = 0; i < MAX_CHILDREN; i++)
    if (__sync_bool_compare_and_swap(&children[i], was, pid)) return;
}

void ttb_spawn_kill_children(void) {
  int i;
  for (i = 0; i < MAX_CHILDREN; i++)
    if (children[i] > 0) kill(-children[i], SIGTERM);
}

/* In the child: lead a process group of its own, die with the parent,
   redirect, exec; never returns. */
static void child(char *const argv[], const char *log, int in_fd, pid_t parent) {
  int fd;
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(127); /* the parent is gone already */
  if (in_fd < 0) in_fd = open("/dev/null", O_RDONLY);
  if (in_fd >= 0 && in_fd != 0) dup2(in_fd, 0), close(in_fd);
  if (log) {
    fd = open(log, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) _exit(126);
    dup2(fd, 1);
    dup2(fd, 2);
  }
  execvp(argv[0], argv);
  _exit(127);
}

int ttb_spawn(ttb_child *c, char *const argv[], const char *log, int want_stdin,
              ttb_error *err) {
  int pfd[2] = {-1, -1};
  pid_t parent = getpid();
  c->pid = -1;
  c->in = NULL;
  if (want_stdin && pipe2(pfd, O_CLOEXEC) != 0)
    return ttb_fail(err, TTB_EGEN, "cannot start %s: %s", argv[0], strerror(errno));
  c->pid = fork();
  if (c->pid < 0) {
    int e = errno;
    if (want_stdin) close(pfd[0]), close(pfd[1]);
    return ttb_fail(err, TTB_EGEN, "cannot start %s: %s", argv[0], strerror(e));
  }
  if (c->pid == 0) child(argv, log, want_stdin ? pfd[0] : -1, parent);
  setpgid(c->pid, c->pid); /* as the child does: whichever runs first */
  remember(c->pid, 0);
  if (want_stdin) {
    close(pfd[0]);
    if (!(c->in = fdopen(pfd[1], "w"))) close(pfd[1]);
  }
  return 0;
}

int ttb_spawn_wait(ttb_child *c, const char *what, ttb_error *err) {
  return ttb_spawn_wait_ticking(c, what, NULL, NULL, err);
}

int ttb_spawn_wait_ticking(ttb_child *c, const char *what, void (*tick)(void *ctx), void *ctx,
                           ttb_error *err) {
  const struct timespec interval = {0, 100000000L}; /* 0.1 s */
  int status;
  pid_t got;
  if (c->in) fclose(c->in), c->in = NULL;
  while ((got = waitpid(c->pid, &status, tick ? WNOHANG : 0)) <= 0) {
    if (got < 0 && errno != EINTR) {
      remember(0, c->pid);
      return ttb_fail(err, TTB_EGEN, "waiting for %s: %s", what, strerror(errno));
    }
    if (got == 0) tick(ctx), nanosleep(&interval, NULL);
  }
  remember(0, c->pid);
  if (tick) tick(ctx);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    return ttb_fail(err, TTB_EGEN, "%s could not be started (not found or not executable)", what);
  if (WIFEXITED(status))
    return ttb_fail(err, TTB_EGEN, "%s failed (exit status %d)", what, WEXITSTATUS(status));
  return ttb_fail(err, TTB_EGEN, "%s was killed by signal %d", what, WTERMSIG(status));
}
