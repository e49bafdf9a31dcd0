/*
 * ttb_interrupt.h: what the programs do when they are interrupted (SIGINT,
 * SIGTERM, SIGHUP): remove every temporary they have open (ttb_cleanup_run:
 * half-written results, cache entries in the making), stop their children
 * (ttb_spawn_kill_children), then die of the signal as they would have.
 */
#ifndef TTB_INTERRUPT_H
#define TTB_INTERRUPT_H

#ifdef __cplusplus
extern "C" {
#endif

void ttb_interrupt_install(void);

#ifdef __cplusplus
}
#endif
#endif
