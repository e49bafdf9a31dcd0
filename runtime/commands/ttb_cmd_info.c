/* ttb_cmd_info.c: `ttb info MODEL`, what a model declares, and its reports. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_instance.h"
#include "ttb_names.h"

#define INFO_USAGE "usage: ttb info MODEL [--set NAME=VALUE]... [--arg NAME=VALUE]..."
static const char head[] =
    INFO_USAGE "\n"
    "  prints the sizes, mass-matrix kind, structural arguments (with the values it\n"
    "  was generated with), coordinates, parameters (with overrides), outputs, inputs\n"
    "  and reports (quantities of the parameters) of MODEL; a run of 50 or more\n"
    "  coordinates without a meaning (a substructure's DOFs) by its ends\n";

static int nnz(const ttb_sparsity *s) { return s ? s->colind[s->ncol] : -1; }

/* Coordinate i's meaning ("" when none). */
static const char *descr(const ttb_model *m, int i) {
  return m->coord_descr && m->coord_descr[i] ? m->coord_descr[i] : "";
}

/* A run of this many coordinates without a meaning (a finite-element
   substructure's DOFs, rail_w_0, rail_theta_0, ...) is listed by its first
   and last three. */
#define LONG_RUN 50

static void print(const ttb_instance *in, const double *r) {
  const ttb_model *m = in->model;
  double t_end;
  int i, k;
  printf("model %s\n  source %s\n  hash   %s\n", m->name, m->source, m->hash);
  printf("  sizes  nq %d, nx %d, np %d, nfit %d, ny %d, nwork %d\n", m->nq, m->nx, m->np,
         m->nfit, m->ny, m->nwork);
  printf("  mass   %s", ttb_mass_kind_name(m->mass_kind));
  if (m->mass_kind == TTB_MASS_TIME) printf(" (low-rank update, rank %d)", m->mass_rank);
  printf("\n  nonzeros dF/dx %d, dg/dq %d\n", nnz(m->jac_x_sparsity), nnz(m->stiff_sparsity));
  if (m->duration && m->duration(in->p, &t_end) == 0) printf("  duration %g s\n", t_end);
  if (m->narg) printf("arguments (structural: --arg NAME=VALUE generates the model again):\n");
  for (i = 0; i < m->narg; i++)
    printf("  %-20s = %-12.17g  %s\n", m->arg_names[i], m->arg_values[i], m->arg_descr[i]);
  printf("coordinates:\n");
  for (i = 0; i < m->nq; i++) {
    /* a long run without meanings (a substructure's DOFs): its ends only */
    int run = 0;
    while (i + run < m->nq && !*descr(m, i + run)) run++;
    if (run >= LONG_RUN) {
      for (k = 0; k < 3; k++) printf("  %-20s [%s]\n", m->coord_names[i + k], m->coord_units[i + k]);
      printf("  ... %d more ...\n", run - 6);
      for (k = run - 3; k < run; k++)
        printf("  %-20s [%s]\n", m->coord_names[i + k], m->coord_units[i + k]);
      i += run - 1;
      continue;
    }
    printf("  %-20s [%s]  %s\n", m->coord_names[i], m->coord_units[i], descr(m, i));
  }
  printf("parameters:\n");
  for (i = 0; i < m->np; i++) {
    int fit = 0;
    for (k = 0; k < m->nfit; k++) fit |= m->fit_params[k] == i;
    printf("  %-20s = %-12g [%s]%s  %s\n", m->param_names[i], in->p[i], m->param_units[i],
           fit ? " (fit)" : "", m->param_descr[i]);
  }
  printf("outputs:\n");
  for (i = 0; i < m->ny; i++)
    printf("  %-20s [%s]%s\n", m->output_names[i], m->output_units[i],
           m->output_relative[i] ? "  relative to t = 0" : "");
  if (m->ninput)
    printf("inputs (functions of the position x [m]; zero unless given: --input NAME=FILE.csv):\n");
  for (i = 0; i < m->ninput; i++)
    printf("  %-20s [%s]  %s\n", m->input_names[i], m->input_units[i],
           m->input_descr ? m->input_descr[i] : "");
  if (r) {
    printf("reports:\n");
    for (i = 0; i < m->nreport; i++)
      printf("  %-20s = %-12.6g [%s]\n", m->report_names[i], r[i], m->report_units[i]);
  }
}

int ttb_cmd_info(int argc, char **argv) {
  ttb_model_handle h;
  ttb_instance *in;
  ttb_error err;
  double *r = NULL;
  ttb_cli_args margs = {0};
  ttb_setlist sets = {0};
  const ttb_option options[] = {
      TTB_OPTION_LIST("--set", &sets, "  --set NAME=VALUE   override a parameter (repeatable)\n"),
      TTB_CLI_ARG_OPTION(&margs),
  };
  int i, rc = EXIT_FAILURE;
  if (ttb_options_help(argc, argv, head, options, TTB_OPTIONS(options), NULL)) return 0;
  if (argc < 1) return ttb_cli_usage("%s", INFO_USAGE);
  if ((i = ttb_options_parse(options, TTB_OPTIONS(options), argc - 1, argv + 1, NULL, 0))) {
    ttb_setlist_free(&sets);
    return i;
  }
  if (ttb_cli_open_args(argv[0], &margs, &h) != 0) {
    ttb_setlist_free(&sets);
    return EXIT_FAILURE;
  }
  if (!(in = ttb_instance_new(h.model, &err))) goto fail;
  for (i = 0; i < sets.n; i++)
    if (ttb_instance_assign(in, sets.items[i], &err)) goto fail;
  if (h.model->nreport) {
    if (!(r = malloc(sizeof(double) * (size_t)h.model->nreport))) goto fail;
    if (h.model->reports(in->p, r)) free(r), r = NULL;
  }
  print(in, r);
  rc = 0;
fail:
  if (rc) fprintf(stderr, "ttb: %s\n", err.msg);
  ttb_setlist_free(&sets);
  free(r);
  ttb_instance_free(in);
  ttb_model_close(&h);
  return rc;
}
