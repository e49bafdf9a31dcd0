#define _XOPEN_SOURCE 700 /* M_PI */
/*
 * ttb_modes_cmd.c: `ttb modes`: the lowest natural frequencies of a model
 * about its static equilibrium at time t (or about q = 0 when it has none,
 * e.g. a free rigid-body motion), optionally of a subsystem (--keep), with the
 * coordinate that carries most of each mode's kinetic energy.
 */
#include "ttb_modes_cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_modes.h"
#include "ttb_static.h"
#include "ttb_work.h"

typedef struct modes_opts {
  const char **sets;
  int nsets, count;
  const char *keep;
  double t;
} modes_opts;

static int parse(int argc, char **argv, modes_opts *o) {
  int i;
  double count;
  for (i = 1; i < argc; i += 2) {
    const char *a = argv[i];
    if (i + 1 >= argc) return ttb_cli_usage("option %s needs a value", a);
    if (strcmp(a, "--set") == 0) o->sets[o->nsets++] = argv[i + 1];
    else if (strcmp(a, "--keep") == 0) o->keep = argv[i + 1];
    else if (strcmp(a, "--t") == 0) {
      if (ttb_cli_number(a, argv[i + 1], &o->t)) return TTB_EXIT_USAGE;
    } else if (strcmp(a, "--count") == 0) {
      if (ttb_cli_number(a, argv[i + 1], &count) || count < 1)
        return ttb_cli_usage("--count expects a positive number, got '%s'", argv[i + 1]);
      o->count = (int)count;
    } else
      return ttb_cli_usage("unknown option %s", a);
  }
  return 0;
}

static int report(const ttb_model *m, const double *p, const modes_opts *o) {
  ttb_error err;
  int nq = m->nq, n, i, j, rc = EXIT_FAILURE;
  int *keep = malloc(sizeof(int) * nq);
  double *q = calloc(nq, sizeof(double)), *x = calloc(2 * nq, sizeof(double));
  double *om2 = malloc(sizeof(double) * nq), *phi = malloc(sizeof(double) * nq * nq);
  double *M = malloc(sizeof(double) * nq * nq), *w = ttb_work_new(m, p, NULL, &err);
  const char *about = "static equilibrium";
  if (!w) goto fail;
  n = nq;
  for (i = 0; i < nq; i++) keep[i] = i;
  if (o->keep && (n = ttb_coords_matching(m, o->keep, keep, &err)) < 0) goto fail;
  if (ttb_initial_state(m, p, w, o->t, x, &err) == 0) memcpy(q, x, sizeof(double) * nq);
  else about = "q = 0 (no static equilibrium)";
  if (ttb_modes(m, p, w, o->t, q, keep, n, om2, phi, &err) || m->mass(o->t, q, p, w, M)) goto fail;
  printf("%s: %d coordinates%s, about the %s at t = %g s\n", m->name, n,
         o->keep ? " kept" : "", about, o->t);
  printf("  mode   f [Hz]        omega [rad/s]   dominant coordinate (share of kinetic energy)\n");
  for (i = 0; i < n && i < o->count; i++) {
    int best = 0;
    double share = 0, total = 0;
    for (j = 0; j < n; j++) {
      double e = phi[n * i + j] * phi[n * i + j] * M[keep[j] + keep[j] * nq];
      total += e;
      if (e > share) share = e, best = j;
    }
    printf("  %4d   %-12.6g  %-14.6g  %s (%.0f%%)\n", i + 1, sqrt(fabs(om2[i])) / (2 * M_PI) * (om2[i] < 0 ? -1 : 1),
           sqrt(fabs(om2[i])), m->coord_names[keep[best]], 100 * share / (total > 0 ? total : 1));
  }
  rc = 0;
fail:
  if (rc) fprintf(stderr, "ttb: %s\n", err.msg);
  free(keep), free(q), free(x), free(om2), free(phi), free(M), free(w);
  return rc;
}

int ttb_cmd_modes(int argc, char **argv) {
  modes_opts o = {0};
  ttb_model_handle h;
  double *p;
  int rc;
  o.sets = malloc(sizeof(char *) * (size_t)(argc + 1));
  o.count = 12;
  if ((rc = parse(argc, argv, &o)) != 0 || (rc = ttb_cli_open(argv[0], &h) != 0)) {
    free(o.sets);
    return rc ? rc : EXIT_FAILURE;
  }
  p = malloc(sizeof(double) * (size_t)(h.model->np + 1));
  rc = ttb_cli_params(h.model, o.sets, o.nsets, p) ? EXIT_FAILURE : report(h.model, p, &o);
  free(p);
  free(o.sets);
  ttb_model_close(&h);
  return rc;
}
