/*
 * ttb_main.c: the ttb command: run, list, info and modes over the runtime library.
 * Bad usage exits 2, a failure 1.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_fit.h"
#include "ttb_integrate.h"
#include "ttb_modes_cmd.h"
#include "ttb_registry.h"
#include "ttb_run.h"
#include "ttb_shipped.h"

static const char usage[] =
    "usage: ttb run MODEL [options]   integrate MODEL, write OUT/MODEL.csv, _summary.csv, .png\n"
    "       ttb fit FIT.lua [options] calibrate parameters (ttb fit --help)\n"
    "       ttb list                  list the shipped models\n"
    "       ttb info MODEL [--set N=V]  coordinates, parameters, outputs and reports of MODEL\n"
    "       ttb modes MODEL [options] natural frequencies about the static equilibrium\n"
    "       ttb --help\n"
    "MODEL is a shipped model's name or a model file NAME.lua (generated with ttbgen and\n"
    "cached in $XDG_CACHE_HOME/ttb; env TTB_GEN = ttbgen program, TTB_LIB = Lua library).\n"
    "run options:\n"
    "  --set NAME=VALUE   override a parameter (repeatable)\n"
    "  --set-file FILE    overrides from FILE, one name=value a line (e.g. ttb fit's result)\n"
    "  --method M         rk4 (fixed step, needs --dt) or dopri5 (adaptive, default)\n"
    "  --dt H             rk4 step; dopri5 first trial step [s]\n"
    "  --rtol R --atol A  dopri5 tolerances (default 1e-6, 1e-9)\n"
    "  --t-end T          end time [s] (default: the model's duration)\n"
    "  --out-dt D         output interval [s] (rk4: a multiple of --dt; default ~1000 rows)\n"
    "  --out DIR          output directory (default out/)\n"
    "  --from-rest        start from x = 0 instead of the static equilibrium\n"
    "  --plot A,B,...     outputs to plot (default all)\n"
    "modes options:\n"
    "  --set NAME=VALUE   override a parameter (repeatable)\n"
    "  --keep P,Q,...     only the coordinates matching these shell patterns (others held)\n"
    "  --count N          how many of the lowest modes to print (default 12)\n"
    "  --t T              time of the linearisation (default 0)\n";

/* Parses the run options in argv[0..argc) into o and the overrides into sets. */
static int parse_run(int argc, char **argv, ttb_run_opts *o, ttb_setlist *sets) {
  int i;
  for (i = 0; i < argc; i++) {
    const char *a = argv[i];
    double *num = NULL;
    if (strcmp(a, "--from-rest") == 0) {
      o->from_rest = 1;
      continue;
    }
    if (i + 1 >= argc || strncmp(a, "--", 2) != 0)
      return ttb_cli_usage(strncmp(a, "--", 2) == 0 ? "option %s needs a value"
                                                 : "unexpected argument '%s'",
                       a);
    if (strcmp(a, "--set") == 0)
      ttb_setlist_add(sets, argv[i + 1]);
    else if (strcmp(a, "--set-file") == 0) {
      if (ttb_setlist_read(sets, argv[i + 1])) return EXIT_FAILURE;
    }
    else if (strcmp(a, "--method") == 0) {
      if (!(o->integ.method = ttb_stepper_find(argv[i + 1])))
        return ttb_cli_usage("unknown method '%s' (rk4 or dopri5)", argv[i + 1]);
    } else if (strcmp(a, "--out") == 0)
      o->out_dir = argv[i + 1];
    else if (strcmp(a, "--plot") == 0)
      o->plot = argv[i + 1];
    else if (strcmp(a, "--dt") == 0)
      num = &o->integ.dt;
    else if (strcmp(a, "--rtol") == 0)
      num = &o->integ.rtol;
    else if (strcmp(a, "--atol") == 0)
      num = &o->integ.atol;
    else if (strcmp(a, "--t-end") == 0)
      num = &o->t_end;
    else if (strcmp(a, "--out-dt") == 0)
      num = &o->integ.out_dt;
    else
      return ttb_cli_usage("unknown option %s", a);
    if (num && ttb_cli_number(a, argv[i + 1], num)) return TTB_EXIT_USAGE;
    i++;
  }
  if (!ttb_stepper_adaptive(o->integ.method) && !(o->integ.dt > 0.0))
    return ttb_cli_usage("method %s needs a step size --dt", ttb_stepper_name(o->integ.method));
  return 0;
}

static int cmd_run(int argc, char **argv) {
  ttb_run_opts o;
  ttb_model_handle h;
  ttb_error err;
  ttb_setlist sets = {0};
  int rc;
  ttb_run_defaults(&o);
  if ((rc = parse_run(argc - 1, argv + 1, &o, &sets)) == 0) {
    o.sets = sets.items;
    o.nsets = sets.n;
    if (ttb_cli_open(argv[0], &h) != 0) {
      rc = EXIT_FAILURE;
    } else {
      if (ttb_run(h.model, &o, &err) != 0) {
        fprintf(stderr, "ttb: %s\n", err.msg);
        rc = EXIT_FAILURE;
      }
      ttb_model_close(&h);
    }
  }
  ttb_setlist_free(&sets);
  return rc;
}

static int cmd_list(void) {
  const ttb_model *const *s;
  if (!ttb_shipped_models[0]) puts("no shipped models (ttb run FILE.lua generates one)");
  for (s = ttb_shipped_models; *s; s++)
    printf("%-20s %3d coordinates %3d parameters %3d outputs  %s\n", (*s)->name, (*s)->nq,
           (*s)->np, (*s)->ny, (*s)->source);
  return 0;
}

static const char *mass_kind(ttb_mass_kind k) {
  switch (k) {
  case TTB_MASS_CONSTANT: return "constant";
  case TTB_MASS_TIME: return "time-dependent (low-rank update)";
  case TTB_MASS_STATE: return "state-dependent";
  }
  return "unknown";
}

static int nnz(const ttb_sparsity *s) { return s ? s->colind[s->ncol] : -1; }

static int cmd_info(int argc, char **argv) {
  ttb_model_handle h;
  const ttb_model *m;
  const char **sets = malloc(sizeof *sets * (size_t)(argc + 1));
  double *p, *r;
  int i, nsets = 0;
  double t_end;
  for (i = 1; i < argc; i += 2) {
    if (strcmp(argv[i], "--set") != 0 || i + 1 >= argc) {
      free(sets);
      return ttb_cli_usage("%s", "usage: ttb info MODEL [--set NAME=VALUE]...");
    }
    sets[nsets++] = argv[i + 1];
  }
  if (ttb_cli_open(argv[0], &h) != 0) {
    free(sets);
    return EXIT_FAILURE;
  }
  m = h.model;
  p = malloc(sizeof(double) * (size_t)(m->np + 1));
  r = malloc(sizeof(double) * (size_t)(m->nreport + 1));
  if (ttb_cli_params(m, sets, nsets, p) != 0) {
    free(sets), free(p), free(r);
    ttb_model_close(&h);
    return EXIT_FAILURE;
  }
  printf("model %s\n  source %s\n  hash   %s\n", m->name, m->source, m->hash);
  printf("  sizes  nq %d, nx %d, np %d, nfit %d, ny %d, nwork %d\n", m->nq, m->nx, m->np,
         m->nfit, m->ny, m->nwork);
  printf("  mass   %s", mass_kind(m->mass_kind));
  if (m->mass_kind == TTB_MASS_TIME) printf(", rank %d", m->mass_rank);
  printf("\n  nonzeros dF/dx %d, dg/dq %d\n", nnz(m->jac_x_sparsity), nnz(m->stiff_sparsity));
  if (m->duration && m->duration(p, &t_end) == 0) printf("  duration %g s\n", t_end);
  printf("coordinates:\n");
  for (i = 0; i < m->nq; i++) printf("  %-20s [%s]\n", m->coord_names[i], m->coord_units[i]);
  printf("parameters:\n");
  for (i = 0; i < m->np; i++) {
    int fit = 0, k;
    for (k = 0; k < m->nfit; k++) fit |= m->fit_params[k] == i;
    printf("  %-20s = %-12g [%s]%s  %s\n", m->param_names[i], p[i],
           m->param_units[i], fit ? " (fit)" : "", m->param_descr[i]);
  }
  printf("outputs:\n");
  for (i = 0; i < m->ny; i++)
    printf("  %-20s [%s]%s\n", m->output_names[i], m->output_units[i],
           m->output_relative[i] ? "  relative to t = 0" : "");
  if (m->ninput) printf("inputs (zero unless given a profile):\n");
  for (i = 0; i < m->ninput; i++) printf("  %-20s [%s]\n", m->input_names[i], m->input_units[i]);
  if (m->nreport && m->reports(p, r) == 0) {
    printf("reports:\n");
    for (i = 0; i < m->nreport; i++)
      printf("  %-20s = %-12.6g [%s]\n", m->report_names[i], r[i], m->report_units[i]);
  }
  free(sets), free(p), free(r);
  ttb_model_close(&h);
  return 0;
}

int main(int argc, char **argv) {
  const char *cmd = argc > 1 ? argv[1] : NULL;
  if (!cmd) return ttb_cli_usage("%s", "missing command");
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
    fputs(usage, stdout);
    return 0;
  }
  if (strcmp(cmd, "list") == 0) {
    if (argc != 2) return ttb_cli_usage("%s", "list takes no arguments");
    return cmd_list();
  }
  if (strcmp(cmd, "info") == 0) {
    if (argc < 3) return ttb_cli_usage("%s", "usage: ttb info MODEL [--set NAME=VALUE]...");
    return cmd_info(argc - 2, argv + 2);
  }
  if (strcmp(cmd, "modes") == 0) {
    if (argc < 3) return ttb_cli_usage("%s", "usage: ttb modes MODEL [options]");
    return ttb_cmd_modes(argc - 2, argv + 2);
  }
  if (strcmp(cmd, "run") == 0) {
    if (argc < 3) return ttb_cli_usage("%s", "usage: ttb run MODEL [options]");
    return cmd_run(argc - 2, argv + 2);
  }
  if (strcmp(cmd, "fit") == 0) return ttb_fit_main(argc - 2, argv + 2);
  return ttb_cli_usage("unknown command '%s'", cmd);
}
