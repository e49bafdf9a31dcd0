#define _XOPEN_SOURCE 700 /* M_PI */
/*
 * ttb_cmd_modes.c: `ttb modes`: the lowest natural frequencies of a model
 * about its static equilibrium at time t (or about q = 0 when it has none,
 * e.g. a free rigid-body motion), optionally of a subsystem (--keep), with the
 * coordinate that carries most of each mode's kinetic energy.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_instance.h"
#include "ttb_modes.h"

static const char head[] =
    "usage: ttb modes MODEL [options]\n"
    "  the lowest natural frequencies about the static equilibrium, with the coordinate\n"
    "  that carries most of each mode's kinetic energy; a mode with omega^2 < 0 (an\n"
    "  indefinite stiffness, e.g. a negative spring: the state is unstable) prints as\n"
    "  'unstable' with its growth rate sqrt(-omega^2), and a warning follows the table\n";

typedef struct modes_opts {
  ttb_setlist sets;
  int count;
  const char *keep;
  double t;
  ttb_cli_args args; /* --arg */
} modes_opts;

/* --count N into the int *count: 1 to 1e6. */
static int count_option(void *count, const char *opt, const char *value) {
  double n;
  if (ttb_cli_number(opt, value, &n) || !(n >= 1 && n <= 1e6))
    return ttb_cli_usage("--count expects a positive number, got '%s'", value);
  *(int *)count = (int)n;
  return 0;
}

/* Mode i of omega^2 om2 and shape phi: its frequency, or its growth rate
   when om2 is below `unstable` (ttb_modes_unstable_below); a rounding error
   of a zero frequency prints as 0. */
static void print_mode(const ttb_model *m, const int *keep, int n, const double *M,
                       const double *phi, int i, double om2, double unstable) {
  int best = 0, j, nq = m->nq;
  double share = 0, total = 0, w = sqrt(fabs(om2));
  char f[32], omega[48];
  for (j = 0; j < n; j++) {
    double e = phi[j] * phi[j] * M[keep[j] + keep[j] * nq];
    total += e;
    if (e > share) share = e, best = j;
  }
  if (om2 < unstable) {
    snprintf(f, sizeof f, "unstable");
    snprintf(omega, sizeof omega, "rate %.6g 1/s", w);
  } else {
    if (om2 < 0) w = 0;
    snprintf(f, sizeof f, "%.6g", w / (2 * M_PI));
    snprintf(omega, sizeof omega, "%.6g", w);
  }
  printf("  %4d   %-12s  %-14s  %s (%.0f%%)\n", i + 1, f, omega, m->coord_names[keep[best]],
         100 * share / (total > 0 ? total : 1));
}

static int report(ttb_instance *in, const modes_opts *o, ttb_error *err) {
  const ttb_model *m = in->model;
  int nq = m->nq, n, i, unstable, rc = TTB_ENOMEM;
  int *keep = malloc(sizeof(int) * (size_t)nq);
  double *om2 = malloc(sizeof(double) * (size_t)nq);
  double *phi = malloc(sizeof(double) * (size_t)nq * (size_t)nq);
  double *M = malloc(sizeof(double) * (size_t)nq * (size_t)nq);
  const char *about = "static equilibrium";
  if (!keep || !om2 || !phi || !M) {
    ttb_fail(err, TTB_ENOMEM, "modes of %s: out of memory", m->name);
    goto done;
  }
  n = nq;
  for (i = 0; i < nq; i++) keep[i] = i;
  if (o->keep && (rc = n = ttb_coords_matching(m, o->keep, keep, err)) < 0) goto done;
  if ((rc = ttb_instance_update(in, err))) goto done;
  if (ttb_instance_equilibrium(in, o->t, NULL) != 0) {
    memset(in->x0, 0, sizeof(double) * (size_t)m->nx);
    about = "q = 0 (no static equilibrium)";
  }
  if ((rc = ttb_modes(m, in->p, in->w, o->t, in->x0, keep, n, om2, phi, err))) goto done;
  if ((rc = m->mass(o->t, in->x0, in->p, in->w, M))) {
    rc = ttb_fail(err, TTB_EMODEL, "model %s: mass failed with code %d", m->name, rc);
    goto done;
  }
  printf("%s: %d coordinates%s, about the %s at t = %g s\n", m->name, n,
         o->keep ? " kept" : "", about, o->t);
  printf("  mode   f [Hz]        omega [rad/s]   dominant coordinate (share of kinetic energy)\n");
  for (i = 0; i < n && i < o->count; i++)
    print_mode(m, keep, n, M, phi + (size_t)n * (size_t)i, i, om2[i],
               ttb_modes_unstable_below(n, om2));
  unstable = ttb_modes_unstable(n, om2);
  if (unstable)
    printf("warning: the stiffness there is indefinite: %d mode%s with omega^2 < 0, whose "
           "motion grows like exp(rate t) instead of oscillating; the %s is unstable (is a "
           "stiffness negative?)\n",
           unstable, unstable == 1 ? "" : "s", about);
  rc = 0;
done:
  free(keep), free(om2), free(phi), free(M);
  return rc;
}

int ttb_cmd_modes(int argc, char **argv) {
  modes_opts o = {0};
  const ttb_option options[] = {
      TTB_OPTION_LIST("--set", &o.sets, "  --set NAME=VALUE   override a parameter (repeatable)\n"),
      TTB_CLI_ARG_OPTION(&o.args),
      TTB_OPTION_STRING("--keep", &o.keep,
       "  --keep P,Q,...     only the coordinates matching these shell patterns (others held)\n"),
      TTB_OPTION_CALL("--count", &o.count, count_option,
       "  --count N          how many of the lowest modes to print (default 12)\n"),
      TTB_OPTION_NUMBER("--t", &o.t,
       "  --t T              time of the linearisation (default 0)\n"),
  };
  ttb_model_handle h;
  ttb_instance *in = NULL;
  ttb_error err;
  int i, rc;
  if (ttb_options_help(argc, argv, head, options, TTB_OPTIONS(options), NULL)) return 0;
  if (argc < 1) return ttb_cli_usage("%s", "usage: ttb modes MODEL [options]");
  o.count = 12;
  rc = ttb_options_parse(options, TTB_OPTIONS(options), argc - 1, argv + 1, NULL, 0);
  if (rc == 0 && ttb_cli_open_args(argv[0], &o.args, &h) != 0) rc = EXIT_FAILURE;
  if (rc) {
    ttb_setlist_free(&o.sets);
    return rc;
  }
  rc = !(in = ttb_instance_new(h.model, &err));
  for (i = 0; !rc && i < o.sets.n; i++) rc = ttb_instance_assign(in, o.sets.items[i], &err);
  if (!rc) rc = report(in, &o, &err);
  if (rc) fprintf(stderr, "ttb: %s\n", err.msg);
  ttb_instance_free(in);
  ttb_setlist_free(&o.sets);
  ttb_model_close(&h);
  return rc ? EXIT_FAILURE : 0;
}
