/* ttb_cmd_check.c: `ttb check BRIDGE.lua [options]`, the EN 1991-2 dynamic check of a
   bridge against the HSLM-A trains (ttb_check.h, ttb_check_report.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_check.h"
#include "ttb_check_report.h"
#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_fs.h"
#include "ttb_paths.h"
#include "ttb_sandbox.h"
#include "ttb_sperling.h"

static const char head[] =
    "usage: ttb check BRIDGE.lua [options]\n"
    "  the EN 1991-2 (6.4.6) dynamic check of a simply supported bridge against the ten\n"
    "  HSLM-A trains as moving axle loads (or coupled vehicles), at every speed from the\n"
    "  lowest (default 40 m/s) to 1.2 x the maximum line speed: damping from Table 6.6 plus the additional damping\n"
    "  for spans under 30 m, modes up to max(30 Hz, 1.5 n0, n3), the peak deck acceleration\n"
    "  against 3.5 m/s^2 (ballasted) or 5 m/s^2 (direct fastening), the dynamic factor\n"
    "  1 + phi'dyn against Phi_3 (or Phi_2) and the dynamic deflection against Phi LM71.\n"
    "  Writes OUT/NAME_check.md and .html (the report), OUT/NAME_check_acc.png and\n"
    "  _disp.png (envelopes, resonance speeds n0 D / i marked) and OUT/NAME_check_sweep.csv\n"
    "  (every crossing; with coupled vehicles one such file per train, _A1 ... _A10), NAME the\n"
    "  bridge file's name; the bridge file format is in docs/check.md. Exit status 0 when the\n"
    "  bridge passes, 3 when it fails a criterion.\n";

#define EXIT_FAILS 3

typedef struct args {
  const char *bridge, *out, *vehicles; /* vehicles: NULL for the bridge file's choice */
  ttb_check_opts o;
} args;

/* --vehicles V into the const char * *vehicles: moving_forces or coupled. */
static int vehicles_option(void *vehicles, const char *opt, const char *value) {
  (void)opt;
  if (strcmp(value, "moving_forces") != 0 && strcmp(value, "coupled") != 0)
    return ttb_cli_usage("--vehicles %s: moving_forces or coupled", value);
  *(const char **)vehicles = value;
  return 0;
}

/* With help: 1 when argv holds --help (the usage printed), else 0. Without:
   argv's bridge file and options into a, and 0 or the exit status (printed). */
static int parse(int argc, char **argv, args *a, int help) {
  const ttb_option options[] = {
      TTB_OPTION_CALL("--vehicles", &a->vehicles, vehicles_option,
       "  --vehicles V       moving_forces (default, or the bridge file's vehicles key): the trains\n"
       "                     as axle loads; coupled: as vehicles (car bodies and bogies on their\n"
       "                     suspensions, wheelsets on the deck; docs/hslm.md), one generated model\n"
       "                     per train, and the report adds the passengers' comfort: the peak\n"
       "                     car-body acceleration against EN 1990 Table A2.9 and Sperling's Wz\n"
       "                     (and OUT/NAME_check_comfort.png)\n"),
      TTB_CLI_INTEGRATE_OPTIONS(&a->o.integ, &a->o.user_atol),
      TTB_OPTION_TEXT("                     (default dopri5, rtol 1e-4, atol: the top mode's amplitude of 1e-3 x the\n"
       "                     acceleration limit)\n"),
      TTB_CLI_OUT_OPTION(&a->out, "  --out DIR          output directory (default out/)\n"),
      TTB_OPTION_WHOLE("--threads", &a->o.threads, 1, 256,
       "  --threads N        worker threads (default: every core)\n"),
      TTB_OPTION_FLAG("--resume", &a->o.resume,
       "  --resume           keep the crossings of an interrupted check of the same bridge\n"),
  };
  ttb_error err;
  int rc;
  if (help) return ttb_options_help(argc, argv, head, options, TTB_OPTIONS(options),
                                    TTB_SANDBOX_HELP);
  if ((rc = ttb_options_parse(options, TTB_OPTIONS(options), argc, argv, &a->bridge, 1)))
    return rc;
  if (!a->bridge) return ttb_cli_usage("%s", "name the bridge file: ttb check BRIDGE.lua");
  if (ttb_cli_plain_path("the bridge file", a->bridge)) return TTB_EXIT_USAGE;
  if (ttb_integrate_check(&a->o.integ, &err)) return ttb_cli_usage("%s", err.msg);
  return 0;
}

static void summary(const ttb_bridge *b, const ttb_hslm_train *trains, const ttb_check_result *r) {
  const char *phi = b->careful_track ? "Phi_2" : "Phi_3";
  printf("%s: n0 = %.3f Hz, %d modes (to %.1f Hz), zeta = %.3f %% (Table 6.6 %.3f %% + %.3f %%)\n",
         b->name[0] ? b->name : b->file, r->n0, r->modes, r->f_max, 100 * r->zeta,
         100 * r->zeta_table, 100 * r->dzeta);
  printf("  peak deck acceleration %.3f m/s^2 (HSLM-%s at %.1f km/h), limit %.1f: %s\n",
         r->acc_max.value, trains[r->acc_max.train].name, 3.6 * r->acc_max.speed, r->acc_limit,
         r->acc_max.value <= r->acc_limit ? "pass" : "FAIL");
  printf("  dynamic factor 1 + phi'dyn %.3f (HSLM-%s at %.1f km/h), %s = %.3f: %s\n",
         r->factor_max.value, trains[r->factor_max.train].name, 3.6 * r->factor_max.speed, phi,
         r->phi, r->factor_max.value <= r->phi ? "pass" : "FAIL");
  printf("  dynamic deflection %.3f mm (HSLM-%s), %s y_LM71 = %.3f mm: %s\n",
         1e3 * r->dyn_deflection, trains[r->dyn_train].name, phi, 1e3 * r->phi * r->y_lm71,
         r->dyn_deflection <= r->phi * r->y_lm71 ? "covered by the static design"
                                                 : "governs the design");
  if (r->coupled) {
    printf("  passengers' comfort: peak car-body acceleration %.3f m/s^2 (HSLM-%s at %.1f km/h), "
           "EN 1990 A2.9: %s\n", r->body_max.value, trains[r->body_max.train].name,
           3.6 * r->body_max.speed, ttb_en_comfort_level(r->body_max.value));
    printf("  Sperling Wz %.2f (HSLM-%s at %.1f km/h): %s\n", r->wz_max.value,
           trains[r->wz_max.train].name, 3.6 * r->wz_max.speed, ttb_sperling_grade(r->wz_max.value));
  }
  printf("  %ld crossings (%s) in %.2f s on %d threads\n", r->nspeeds * TTB_HSLM_TRAINS,
         r->coupled ? "coupled vehicles" : "moving forces", r->seconds, r->threads);
}

/* The models of the check: hslm_bridge, or the ten coupled trains of the
   library's hslm_coupled.lua, its argument TRAIN = 1 .. 10. */
static int open_models(int coupled, ttb_model_handle *h, const ttb_model **models) {
  char lib[4096], path[4096], train[32];
  ttb_cli_args args;
  int j;
  if (!coupled) {
    if (ttb_cli_open("hslm_bridge", &h[0])) return -1;
    models[0] = h[0].model;
    return 0;
  }
  ttb_library_path(lib, sizeof lib);
  if (ttb_pathf(path, "%s/hslm_coupled.lua", lib)) return -1;
  for (j = 0; j < TTB_HSLM_TRAINS; j++) {
    args.n = 0;
    snprintf(train, sizeof train, "TRAIN=%d", j + 1);
    if (ttb_cli_arg_option(&args, "--arg", train) || ttb_cli_open_args(path, &args, &h[j]))
      return -1;
    models[j] = h[j].model;
  }
  return 0;
}

int ttb_cmd_check(int argc, char **argv) {
  args a;
  ttb_bridge b;
  ttb_hslm_train trains[TTB_HSLM_TRAINS];
  ttb_check_result r;
  ttb_model_handle h[TTB_HSLM_TRAINS];
  const ttb_model *models[TTB_HSLM_TRAINS];
  ttb_error err;
  char lib[4096], name[256], sweep_path[4096];
  int rc, j;
  memset(&a, 0, sizeof a);
  a.out = "out";
  ttb_check_defaults(&a.o);
  if (parse(argc, argv, &a, 1)) return 0;
  if ((rc = parse(argc, argv, &a, 0))) return rc;
  ttb_library_path(lib, sizeof lib);
  if (ttb_bridge_load(a.bridge, &b, &err) || ttb_hslm_load(lib, trains, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  if (a.vehicles) b.coupled = strcmp(a.vehicles, "coupled") == 0;
  ttb_cli_stem(a.bridge, name, sizeof name);
  if (ttb_pathf(sweep_path, "%s/%s_check_sweep.csv", a.out, name))
    return ttb_cli_usage("--out %s: the path is too long", a.out);
  if (ttb_mkdirs(a.out, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  a.o.sweep_path = sweep_path;
  memset(h, 0, sizeof h);
  if (open_models(b.coupled, h, models)) {
    for (j = 0; j < TTB_HSLM_TRAINS; j++) ttb_model_close(&h[j]);
    return EXIT_FAILURE;
  }
  rc = ttb_check_run(&b, trains, models, &a.o, &r, &err);
  if (rc == 0) {
    summary(&b, trains, &r);
    for (j = 0; j < (b.coupled ? TTB_HSLM_TRAINS : 1); j++) {
      char path[4096];
      if (b.coupled && ttb_check_train_path(sweep_path, &trains[j], path, sizeof path) == 0)
        printf("wrote %s\n", path);
      else if (!b.coupled)
        printf("wrote %s\n", sweep_path);
    }
    rc = ttb_check_report(&b, trains, &r, a.out, name, stdout, &err);
  }
  if (rc) fprintf(stderr, "ttb: %s\n", err.msg);
  else if (r.acc_max.value > r.acc_limit || r.factor_max.value > r.phi) rc = EXIT_FAILS;
  ttb_check_free(&r);
  for (j = 0; j < TTB_HSLM_TRAINS; j++) ttb_model_close(&h[j]);
  return rc < 0 ? EXIT_FAILURE : rc;
}
