/* ttb_cmd_run.c: `ttb run MODEL [options]`, the run job (ttb_run.h) from the command line. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_run.h"

static const char usage[] =
    "usage: ttb run MODEL [options]\n"
    "  integrates MODEL from its static equilibrium and writes OUT/MODEL.csv (every output\n"
    "  at every output time), OUT/MODEL_summary.csv (peaks, their times, RMS) and\n"
    "  OUT/MODEL.png (each curve decimated to the plot's pixel columns, peaks kept)\n"
    "  --set NAME=VALUE   override a parameter (repeatable)\n"
    "  --set-file FILE    overrides from FILE (a regular file), one name=value a line\n"
    "                     (e.g. ttb fit's result)\n"
    TTB_CLI_ARG_USAGE
    TTB_CLI_INPUT_USAGE
    TTB_CLI_MODES_USAGE
    TTB_CLI_INTEGRATE_USAGE
    "  --t-end T          end time [s] (default: the model's duration)\n"
    "  --out DIR          output directory (default out/)\n"
    "  --from-rest        start from x = 0 instead of the static equilibrium\n"
    "  --quasi-static     no integration: the static equilibrium at every output time\n"
    "                     (the loads where they are then, no inertia, no damping), the\n"
    "                     response a dynamic amplification factor divides by\n"
    "  --plot A,B,...     outputs to plot (default all; none: no plot)\n"
    "  --no-plot          write no plot (an older MODEL.png in OUT is removed)\n"
    "  --comfort A,B,...  judge the passengers' comfort from these car-body vertical\n"
    "                     accelerations [m/s^2]: max |b| against EN 1990 Table A2.9 (1.0 very\n"
    "                     good, 1.3 good, 2.0 acceptable) and Sperling's ride index Wz with\n"
    "                     its grade, into OUT/MODEL_comfort.csv\n";

/* Parses the run options in argv[0..argc) into o, the overrides into sets
   the input profiles into inputs, the modal bridges into modes and the
   model's arguments into margs. */
static int parse(int argc, char **argv, ttb_run_opts *o, ttb_setlist *sets, ttb_setlist *inputs,
                 ttb_setlist *modes, ttb_cli_args *margs) {
  ttb_error err;
  int i, used;
  for (i = 0; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--from-rest") == 0 || strcmp(a, "--no-plot") == 0 ||
        strcmp(a, "--quasi-static") == 0) {
      *(a[2] == 'f' ? &o->from_rest : a[2] == 'n' ? &o->no_plot : &o->quasi_static) = 1;
      continue;
    }
    if (i + 1 >= argc || strncmp(a, "--", 2) != 0)
      return ttb_cli_usage(strncmp(a, "--", 2) == 0 ? "option %s needs a value"
                                                    : "unexpected argument '%s'",
                           a);
    if ((used = ttb_cli_integrate_option(a, argv[i + 1], &o->integ)) == TTB_EXIT_USAGE ||
        (!used && (used = ttb_cli_input_option(a, argv[i + 1], inputs, modes)) == TTB_EXIT_USAGE) ||
        (!used && (used = ttb_cli_arg_option(a, argv[i + 1], margs)) == TTB_EXIT_USAGE))
      return used;
    if (used)
      ;  /* an integration, input or argument option */
    else if (strcmp(a, "--set") == 0)
      ttb_setlist_add(sets, argv[i + 1]);
    else if (strcmp(a, "--set-file") == 0) {
      if (ttb_setlist_read(sets, argv[i + 1])) return EXIT_FAILURE;
    } else if (strcmp(a, "--out") == 0) {
      if (!(o->out_dir = ttb_cli_folder(a, argv[i + 1]))) return TTB_EXIT_USAGE;
    }
    else if (strcmp(a, "--plot") == 0) {
      o->plot = argv[i + 1];
      o->no_plot = strcmp(o->plot, "none") == 0;
    }
    else if (strcmp(a, "--comfort") == 0)
      o->comfort = argv[i + 1];
    else if (strcmp(a, "--t-end") == 0) {
      if (ttb_cli_number(a, argv[i + 1], &o->t_end)) return TTB_EXIT_USAGE;
    } else
      return ttb_cli_usage("unknown option %s", a);
    i++;
  }
  if (ttb_integrate_check(&o->integ, &err)) return ttb_cli_usage("%s", err.msg);
  return 0;
}

int ttb_cmd_run(int argc, char **argv) {
  ttb_run_opts o;
  ttb_model_handle h;
  ttb_error err;
  ttb_setlist sets = {0}, inputs = {0}, modes = {0};
  ttb_cli_args margs = {0};
  int rc;
  if (ttb_cli_help(argc, argv, usage)) return 0;
  if (argc < 1) return ttb_cli_usage("%s", "usage: ttb run MODEL [options]");
  ttb_run_defaults(&o);
  if ((rc = parse(argc - 1, argv + 1, &o, &sets, &inputs, &modes, &margs)) == 0) {
    o.sets = sets.items;
    o.nsets = sets.n;
    o.inputs = inputs.items;
    o.ninputs = inputs.n;
    o.modes = modes.items;
    o.nmodes = modes.n;
    if (ttb_cli_open_args(argv[0], &margs, &h) != 0) {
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
  ttb_setlist_free(&inputs);
  ttb_setlist_free(&modes);
  return rc;
}
