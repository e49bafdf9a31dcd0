#define _POSIX_C_SOURCE 200809L
#include "ttb_cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ttb_params.h"
#include "ttb_shipped.h"

int ttb_cli_usage(const char *fmt, const char *arg) {
  fputs("ttb: ", stderr);
  fprintf(stderr, fmt, arg);
  fputs("\n(ttb --help for usage)\n", stderr);
  return TTB_EXIT_USAGE;
}

int ttb_cli_number(const char *opt, const char *s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !isfinite(*v)) {
    fprintf(stderr, "ttb: %s expects a number, got '%s'\n", opt, s);
    return -1;
  }
  return 0;
}

int ttb_cli_open(const char *arg, ttb_model_handle *h) {
  ttb_error err;
  if (ttb_model_open(arg, ttb_shipped_models, h, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return -1;
  }
  if (h->generated) fprintf(stderr, "ttb: generated %s\n", h->so_path);
  return 0;
}

int ttb_cli_params(const ttb_model *m, const char *const *sets, int nsets, double *p) {
  ttb_error err;
  int i;
  ttb_params_defaults(m, p);
  for (i = 0; i < nsets; i++)
    if (ttb_params_set(m, p, sets[i], &err)) {
      fprintf(stderr, "ttb: %s\n", err.msg);
      return -1;
    }
  return 0;
}
