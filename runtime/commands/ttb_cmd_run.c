/* ttb_cmd_run.c: `ttb run MODEL [options]`, the run job (ttb_run.h) from the command line. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_run.h"

static const char head[] =
    "usage: ttb run MODEL [options]\n"
    "  integrates MODEL from its static equilibrium and writes OUT/MODEL.csv (every output\n"
    "  at every output time), OUT/MODEL_summary.csv (peaks, their times, RMS) and\n"
    "  OUT/MODEL.png (each curve decimated to the plot's pixel columns, peaks kept)\n";

/* --plot A,B,... into the ttb_run_opts *o: none is --no-plot. */
static int plot_option(void *o, const char *opt, const char *value) {
  ttb_run_opts *r = o;
  (void)opt;
  r->plot = value;
  r->no_plot = strcmp(value, "none") == 0;
  return 0;
}

int ttb_cmd_run(int argc, char **argv) {
  ttb_run_opts o;
  ttb_model_handle h;
  ttb_error err;
  ttb_setlist sets = {0}, inputs = {0}, modes = {0};
  ttb_cli_args margs = {0};
  const ttb_option options[] = {
      TTB_OPTION_LIST("--set", &sets, "  --set NAME=VALUE   override a parameter (repeatable)\n"),
      TTB_CLI_SET_FILE_OPTION(&sets),
      TTB_CLI_ARG_OPTION(&margs),
      TTB_CLI_INPUT_OPTION(&inputs),
      TTB_CLI_MODES_OPTION(&modes),
      TTB_CLI_INTEGRATE_OPTIONS(&o.integ, NULL, NULL),
      TTB_OPTION_NUMBER("--t-end", &o.t_end,
       "  --t-end T          end time [s] (default: the model's duration)\n"),
      TTB_CLI_OUT_OPTION(&o.out_dir, "  --out DIR          output directory (default out/)\n"),
      TTB_OPTION_FLAG("--from-rest", &o.from_rest,
       "  --from-rest        start from x = 0 instead of the static equilibrium\n"),
      TTB_OPTION_FLAG("--quasi-static", &o.quasi_static,
       "  --quasi-static     no integration: the static equilibrium at every output time\n"
       "                     (the loads where they are then, no inertia, no damping), the\n"
       "                     response a dynamic amplification factor divides by\n"),
      TTB_OPTION_CALL("--plot", &o, plot_option,
       "  --plot A,B,...     outputs to plot (default all; none: no plot)\n"),
      TTB_OPTION_FLAG("--no-plot", &o.no_plot,
       "  --no-plot          write no plot (an older MODEL.png in OUT is removed)\n"),
      TTB_OPTION_STRING("--comfort", &o.comfort,
       "  --comfort A,B,...  judge the passengers' comfort from these car-body vertical\n"
       "                     accelerations [m/s^2]: max |b| against EN 1990 Table A2.9 (1.0 very\n"
       "                     good, 1.3 good, 2.0 acceptable) and Sperling's ride index Wz with\n"
       "                     its grade, into OUT/MODEL_comfort.csv\n"),
  };
  int rc;
  if (ttb_options_help(argc, argv, head, options, TTB_OPTIONS(options), NULL)) return 0;
  if (argc < 1) return ttb_cli_usage("%s", "usage: ttb run MODEL [options]");
  ttb_run_defaults(&o);
  rc = ttb_options_parse(options, TTB_OPTIONS(options), argc - 1, argv + 1, NULL, 0);
  if (rc == 0 && ttb_integrate_check(&o.integ, &err)) rc = ttb_cli_usage("%s", err.msg);
  if (rc == 0) {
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
