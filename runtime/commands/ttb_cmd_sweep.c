/* ttb_cmd_sweep.c: `ttb sweep MODEL --vary ... [options]`, a parameter study
   (ttb_sweep.h, ttb_sweep_run.h) from the command line, alone or under mpirun. */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_sweep.h"
#include "ttb_sweep_montecarlo.h"
#include "ttb_sweep_mpi.h"
#include "ttb_sweep_plot.h"
#include "ttb_sweep_run.h"

#define CONFIRM_POINTS 10000L /* larger grids need --yes */
#define MONTECARLO_TABLE 12   /* groups printed; the file has them all */

static const char head[] =
    "usage: ttb sweep MODEL --vary NAME=VALUES [--vary ...] [options]\n"
    "  runs MODEL from its static equilibrium at every point of a grid (the product of the\n"
    "  --vary axes, the first varying fastest) and writes OUT/MODEL_sweep.csv (a row per\n"
    "  point: the varied values, then each statistic, units in the header) and\n"
    "  OUT/MODEL_sweep_<statistic>.png (each statistic against the first varied parameter,\n"
    "  one curve per value of the others)\n";
static const char tail[] =
    "  mpirun -n K ttb sweep ... shares the points among K ranks (rank 0 writes); on a\n"
    "  cluster: mpirun --hostfile HOSTS -n K ttb sweep ... (docs/sweep.md); every rank\n"
    "  must be given the same sweep (checked before any point runs)\n";

typedef struct args {
  const char *model, *out, *irregularity;
  int resume, no_plot, yes, threads, samples;
  double t_end;
  ttb_integrate_opts integ;
  ttb_setlist vary, collect, sets, inputs;
  ttb_cli_args margs; /* --arg */
} args;

/* --irregularity SPEC into the const char * *spec, once. */
static int irregularity_option(void *spec, const char *opt, const char *value) {
  (void)opt;
  if (*(const char **)spec) return ttb_cli_usage("%s", "--irregularity is given twice");
  *(const char **)spec = value;
  return 0;
}

/* --t-end T into the double *t_end: positive. */
static int t_end_option(void *t_end, const char *opt, const char *value) {
  if (ttb_cli_number(opt, value, t_end)) return TTB_EXIT_USAGE;
  if (!(*(double *)t_end > 0.0))
    return ttb_cli_usage("--t-end %s: the end time must be positive", value);
  return 0;
}

/* With help: 1 when argv holds --help (the usage printed), else 0. Without:
   the options of argv[1..argc) into a, and 0 or the exit status (printed). */
static int parse(int argc, char **argv, args *a, int help) {
  const ttb_option options[] = {
      TTB_OPTION_LIST("--vary", &a->vary,
       "  --vary NAME=a:b:step   values a, a + step, ... up to b (decimals exact)\n"
       "  --vary NAME=v1,v2,...  a list\n"
       "  --vary NAME=...*REPORT the values times a report of MODEL (ttb info), evaluated once at\n"
       "                     the base parameters (defaults and --set), not at each point:\n"
       "                     --vary v=0.05:3:0.01*vcr_R2 sweeps mu = v / vcr_R2\n"),
      TTB_OPTION_LIST("--collect", &a->collect,
       "  --collect OUTPUT:STAT  a statistic over each run (repeatable): max_abs, max, min, rms,\n"
       "                     t_max_abs, t_max, t_min (times of the extremes), sperling (Sperling's\n"
       "                     ride index Wz of an acceleration in m/s^2); OUTPUT:STAT@POS is\n"
       "                     the value of output POS at the extreme (e.g. daf:max_abs@x1_over_L);\n"
       "                     default: max_abs and rms of every output\n"),
      TTB_OPTION_LIST("--set", &a->sets,
       "  --set NAME=VALUE   override a parameter at every point (repeatable)\n"),
      TTB_CLI_ARG_OPTION(&a->margs),
      TTB_CLI_INPUT_OPTION(&a->inputs),
      TTB_OPTION_TEXT("                     (the same profile at every point)\n"),
      TTB_OPTION_CALL("--irregularity", &a->irregularity, irregularity_option,
       "  --irregularity SPECTRUM[,KEY=VALUE...]  random rails at every point, made from the\n"
       "                     point's seed: the spectra and options of ttb irregularity (see its\n"
       "                     --help) as KEY=VALUE: amplitude, band=A:B, dx, correlation, from,\n"
       "                     length, seed, names=R[,L] (last); e.g. paper, german-high,band=2:80.\n"
       "                     Without from and length the rails cover what every point's run\n"
       "                     reads; a seed's rails are the same at every point\n"
       "  --vary seed=a:b:1  with --irregularity: the seed axis (whole numbers 0 to 2^53), a\n"
       "                     Monte Carlo: OUT/MODEL_montecarlo.csv has, per combination of the\n"
       "                     other axes, each statistic's mean, standard deviation and 95 %\n"
       "                     quantile over the seeds, OUT/MODEL_montecarlo_<statistic>.png them\n"
       "                     against the first other axis of several values (else a histogram)\n"),
      TTB_CLI_SET_FILE_OPTION(&a->sets),
      TTB_CLI_INTEGRATE_OPTIONS(&a->integ, NULL, NULL),
      TTB_OPTION_TEXT("                     (each point's run chooses its own steps with dopri5)\n"),
      TTB_OPTION_WHOLE("--samples", &a->samples, 2, 1e9,
       "  --samples N        statistics sampled at every step and, with dopri5, between steps\n"
       "                     so that samples are at most 1/N of a run apart (for a crossing, a\n"
       "                     spatial resolution); default: at every step (or every --out-dt);\n"
       "                     extremes are refined between samples\n"),
      TTB_OPTION_CALL("--t-end", &a->t_end, t_end_option,
       "  --t-end T          end every run at T [s] (default: the model's duration at the point)\n"),
      TTB_CLI_OUT_OPTION(&a->out, "  --out DIR          output directory (default out/)\n"),
      TTB_OPTION_WHOLE("--threads", &a->threads, 1, 256,
       "  --threads N        worker threads (default: every core; under mpirun the cores of a\n"
       "                     node are shared by its ranks)\n"),
      TTB_OPTION_FLAG("--resume", &a->resume,
       "  --resume           keep the rows of an interrupted run of the same sweep in the CSV\n"
       "                     and run only the missing points\n"),
      TTB_OPTION_FLAG("--no-plot", &a->no_plot, "  --no-plot          no PNG files\n"),
      TTB_OPTION_FLAG("--yes", &a->yes,
       "  --yes              run a grid of more than 10000 points\n"),
  };
  ttb_error err;
  int rc;
  if (help) return ttb_options_help(argc, argv, head, options, TTB_OPTIONS(options), tail);
  if ((rc = ttb_options_parse(options, TTB_OPTIONS(options), argc - 1, argv + 1, NULL, 0)))
    return rc;
  if (a->vary.n == 0)
    return ttb_cli_usage("%s", "nothing to sweep: give --vary NAME=a:b:step or NAME=v1,v2,...");
  if (ttb_integrate_check(&a->integ, &err)) return ttb_cli_usage("%s", err.msg);
  return 0;
}

/* The grid and the statistics of a into s; prints and returns the exit status. */
static int define(const args *a, const ttb_model *m, ttb_sweep *s) {
  ttb_error err;
  int k, rc = ttb_sweep_init(s, m, a->sets.items, a->sets.n, &err);
  if (rc) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  s->integ = a->integ;
  s->t_end = a->t_end;
  s->samples = a->samples;
  if (a->irregularity) rc = ttb_sweep_irregularity(s, a->irregularity, &err);
  for (k = 0; rc == 0 && k < a->inputs.n; k++) rc = ttb_sweep_input(s, a->inputs.items[k], &err);
  for (k = 0; rc == 0 && k < a->vary.n; k++) rc = ttb_sweep_vary(s, a->vary.items[k], &err);
  for (k = 0; rc == 0 && k < a->collect.n; k++)
    rc = ttb_sweep_collect(s, a->collect.items[k], &err);
  if (rc == 0 && a->collect.n == 0) rc = ttb_sweep_collect_all(s, &err);
  if (rc == 0 && s->npoints > CONFIRM_POINTS && !a->yes) {
    fprintf(stderr, "ttb: the grid has %ld points, more than %ld: check the --vary ranges, or "
            "pass --yes to run them all\n", s->npoints, CONFIRM_POINTS);
    return EXIT_FAILURE;
  }
  if (rc == 0) rc = ttb_sweep_prepare(s, &err);
  if (rc) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  return 0;
}

/* The Monte Carlo over the seed axis of the results: file, table, plots. */
static int montecarlo(const args *a, const ttb_sweep *s, const double *results, ttb_error *err) {
  ttb_montecarlo mc;
  char path[4096];
  int rc;
  snprintf(path, sizeof path, "%s/%s_montecarlo.csv", a->out, s->m->name);
  if ((rc = ttb_montecarlo_compute(s, results, &mc, err))) return rc;
  ttb_montecarlo_print(s, &mc, MONTECARLO_TABLE, stdout);
  if ((rc = ttb_montecarlo_write(s, &mc, path, err)) == 0) {
    printf("wrote %s\n", path);
    fflush(stdout);
    if (!a->no_plot) rc = ttb_montecarlo_plot(s, &mc, a->out, s->m->name, stdout, err);
  }
  ttb_montecarlo_free(&mc);
  return rc;
}

/* Runs s, writes its file and plots; the exit status. */
static int sweep(const args *a, const ttb_sweep *s) {
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  ttb_error err;
  char path[4096], spec[TTB_RAILS_TEXT];
  double *results = NULL;
  int rank = ttb_sweep_mpi_rank(), rc;
  snprintf(path, sizeof path, "%s/%s_sweep.csv", a->out, s->m->name);
  ttb_sweep_run_defaults(&o);
  o.path = path;
  o.resume = a->resume;
  o.threads = a->threads;
  o.progress = rank == 0 && isatty(STDERR_FILENO);
  o.log = rank == 0 ? stderr : NULL;
  if (rank == 0 && s->rails)
    printf("random rails %s over x = %g to %g m, %s\n",
           ttb_rails_text(s->rails, spec, sizeof spec), s->rails_from,
           s->rails_from + s->rails_length, s->seed_axis >= 0 ? "from each point's seed"
                                                            : "the same at every point"),
        fflush(stdout);
  if (rank == 0 && (!a->no_plot || s->seed_axis >= 0) &&
      !(results = malloc(sizeof(double) * (size_t)(s->npoints * s->nstats))))
    fprintf(stderr, "ttb: warning: no memory to keep the results: no %s\n",
            s->seed_axis >= 0 ? "Monte Carlo" : "plots");
  rc = ttb_sweep_run(s, &o, results, &rep, &err);
  if (rc == 0 && rank == 0) {
    printf("%s: %ld points (%ld kept, %ld run) in %.2f s on %d thread%s x %d rank%s\n",
           s->m->name, s->npoints, rep.kept, rep.run, rep.seconds, rep.threads,
           rep.threads > 1 ? "s" : "", rep.ranks, rep.ranks > 1 ? "s" : "");
    printf("wrote %s\n", path);
    fflush(stdout);
    if (results && s->seed_axis >= 0) rc = montecarlo(a, s, results, &err);
    else if (results && !a->no_plot) rc = ttb_sweep_plot(s, results, a->out, s->m->name, stdout, &err);
  }
  if (rc) {
    if (ttb_sweep_mpi_size() > 1) fprintf(stderr, "ttb (rank %d): %s\n", rank, err.msg);
    else fprintf(stderr, "ttb: %s\n", err.msg);
  }
  free(results);
  return rc ? EXIT_FAILURE : 0;
}

int ttb_cmd_sweep(int argc, char **argv) {
  args a;
  ttb_model_handle h;
  ttb_sweep s;
  ttb_error err;
  int rc, saved = -1;
  memset(&a, 0, sizeof a);
  a.out = "out";
  ttb_integrate_defaults(&a.integ);
  if (parse(argc, argv, &a, 1)) return 0;
  if (argc < 1) return ttb_cli_usage("%s", "usage: ttb sweep MODEL --vary NAME=VALUES [options]");
  if (ttb_sweep_mpi_start(&err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  if (ttb_sweep_mpi_rank() > 0) { /* the same mistakes are reported once, by rank 0 */
    int null = open("/dev/null", O_WRONLY);
    saved = dup(STDERR_FILENO);
    if (null >= 0) dup2(null, STDERR_FILENO), close(null);
  }
  rc = parse(argc, argv, &a, 0);
  if (rc == 0 && (rc = ttb_cli_open_args(argv[0], &a.margs, &h)) != 0) rc = EXIT_FAILURE;
  else if (rc == 0) {
    rc = define(&a, h.model, &s);
    if (saved >= 0) dup2(saved, STDERR_FILENO), close(saved), saved = -1;
    if (rc == 0) rc = sweep(&a, &s);
    ttb_sweep_free(&s);
    ttb_model_close(&h);
  }
  if (saved >= 0) dup2(saved, STDERR_FILENO), close(saved);
  ttb_setlist_free(&a.sets);
  ttb_setlist_free(&a.inputs);
  ttb_setlist_free(&a.vary);
  ttb_setlist_free(&a.collect);
  ttb_sweep_mpi_stop();
  return rc;
}
