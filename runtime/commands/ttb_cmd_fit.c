/* ttb_cmd_fit.c: `ttb fit FIT.lua`, calibration (runtime/fit) from the command line. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_fit.h"
#include "ttb_fit_eval.h"
#include "ttb_fit_report.h"
#include "ttb_registry.h"
#include "ttb_sandbox.h"
#include "ttb_shipped.h"

static const char head[] =
    "usage: ttb fit FIT.lua [--out DIR] [--threads N] [--check-gradient] [--quiet]\n"
    "                       [--arg NAME=VALUE]...\n"
    "  fits the parameters named in FIT.lua (docs/fit.md describes the file) and writes\n"
    "  DIR/<fit>_fit.txt (name=value, for `ttb run MODEL $(sed 's/^/--set /' FILE | grep -v '#')`),\n"
    "  DIR/<fit>_residuals.csv and DIR/<fit>_fit.png (default DIR: out)\n";
static const char tail[] =
    "  A model with finite-element substructures (fe.track, fe.beam) is fitted in its vehicle's\n"
    "  and couplings' parameters (a substructure's own are refused when it is generated);\n"
    "  use solver { method = \"bdf\" } (sparse KLU) or rk4 for it.\n"
    "  A time history's columns must be in s and in its output's unit. When the runs at the\n"
    "  fitted values read an input beyond its profile, the report is printed, not written,\n"
    "  and the exit status is 1.\n"
    TTB_SANDBOX_HELP;

static int check_gradient(const ttb_fit_problem *pb) {
  double *theta = malloc(sizeof(double) * (size_t)pb->nf * 2), *rel;
  ttb_error err;
  int rc;
  if (!theta) return 1;
  rel = theta + pb->nf;
  ttb_fit_theta_start(pb, theta);
  rc = ttb_fit_check_gradient(pb, theta, 1e-5, rel, stdout, &err);
  if (rc) fprintf(stderr, "ttb: %s\n", err.msg);
  free(theta);
  return rc ? 1 : 0;
}

int ttb_cmd_fit(int argc, char **argv) {
  const char *file = NULL, *out_dir = "out";
  int threads = -1, gradient = 0, quiet = 0, rc = 1;
  ttb_cli_args margs = {0};
  const ttb_option options[] = {
      TTB_OPTION_FLAG("--check-gradient", &gradient,
       "  --check-gradient  compare the sensitivities with central differences of whole runs\n"
       "                    at the start values, then stop\n"),
      TTB_CLI_ARG_OPTION(&margs),
      TTB_CLI_OUT_OPTION(&out_dir, NULL),
      TTB_OPTION_WHOLE("--threads", &threads, 0, 256, NULL),
      TTB_OPTION_FLAG("--quiet", &quiet, NULL),
  };
  ttb_fit_spec spec;
  ttb_fit_problem pb;
  ttb_fit_result res;
  ttb_model_handle h;
  ttb_error err;
  char name[256];
  FILE *log;
  if (ttb_options_help(argc, argv, head, options, TTB_OPTIONS(options), tail)) return 0;
  if ((rc = ttb_options_parse(options, TTB_OPTIONS(options), argc, argv, &file, 1))) return rc;
  rc = 1;
  if (!file) return ttb_cli_usage("%s", "name the fit file: ttb fit FIT.lua");
  if (ttb_cli_plain_path("the fit file", file)) return TTB_EXIT_USAGE;
  log = quiet ? NULL : stdout;
  if (ttb_fit_spec_load(file, &spec, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    ttb_fit_spec_free(&spec);
    return 1;
  }
  if (ttb_model_open_args(spec.model, margs.v, margs.n, ttb_shipped_models, &h, &err)) {
    fprintf(stderr, "ttb: %s %s\n", spec.model_where, err.msg);
    ttb_fit_spec_free(&spec);
    return 1;
  }
  if (ttb_fit_problem_build(h.model, &spec, &pb, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    goto close;
  }
  if (threads >= 0) pb.threads = threads;
  ttb_cli_stem(file, name, sizeof name);
  if (log)
    fprintf(log, "%s: model %s, %d parameters, %ld observations in %d data sets, %d runs\n",
            file, h.model->name, pb.nf, pb.nobs, pb.ndata, pb.nruns);
  if (gradient) {
    rc = check_gradient(&pb);
  } else if (ttb_fit_solve(&pb, log, &res, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
  } else {
    ttb_fit_report_print(stdout, &pb, &res, quiet ? 0 : 40);
    if (ttb_fit_problem_check_result(&pb, res.theta, &err) ||
        ttb_fit_report_write(out_dir, name, &pb, &res, log, &err))
      fprintf(stderr, "ttb: %s\n", err.msg);
    else
      rc = 0;
    ttb_fit_result_free(&res);
  }
  ttb_fit_problem_free(&pb);
close:
  ttb_model_close(&h);
  ttb_fit_spec_free(&spec);
  return rc;
}
