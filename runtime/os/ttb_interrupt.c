/* ttb_interrupt.c: clean up and die on SIGINT, SIGTERM and SIGHUP. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_interrupt.h"

#include <signal.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_spawn.h"

static void on_signal(int sig) {
  ttb_spawn_kill_children();
  ttb_cleanup_run();
  signal(sig, SIG_DFL);
  raise(sig);
}

void ttb_interrupt_install(void) {
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction sa;
  unsigned i;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++) sigaction(sigs[i], &sa, NULL);
}
