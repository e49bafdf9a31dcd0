/*
 * ttb_cli.h: what the ttb subcommands share: usage errors (exit 2), numbers
 * from arguments, opening a model by name or file, parameters from --set.
 */
#ifndef TTB_CLI_H
#define TTB_CLI_H
#include "ttb_registry.h"

#define TTB_EXIT_USAGE 2

/* Prints "ttb: <fmt with arg>" and the --help hint; returns TTB_EXIT_USAGE. */
int ttb_cli_usage(const char *fmt, const char *arg);
/* Parses a finite number for option opt; prints and returns -1 on failure. */
int ttb_cli_number(const char *opt, const char *s, double *v);
/* Opens a shipped model or a model file; prints and returns -1 on failure. */
int ttb_cli_open(const char *arg, ttb_model_handle *h);
/* Defaults with the "name=value" overrides applied; prints and returns -1
   on a bad override. p has room for m->np values. */
int ttb_cli_params(const ttb_model *m, const char *const *sets, int nsets, double *p);

#endif
