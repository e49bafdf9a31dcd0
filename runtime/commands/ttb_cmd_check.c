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
  const char *deck;                    /* NULL for the bridge file's choice */
  int elements;                        /* 0 for the bridge file's choice */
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

/* --deck D into the const char * *deck: modal or fe. */
static int deck_option(void *deck, const char *opt, const char *value) {
  (void)opt;
  if (strcmp(value, "modal") != 0 && strcmp(value, "fe") != 0)
    return ttb_cli_usage("--deck %s: modal or fe", value);
  *(const char **)deck = value;
  return 0;
}

/* --elements N into the int *elements: a multiple of 4 from 4 to 2000. */
static int elements_option(void *elements, const char *opt, const char *value) {
  double v;
  if (ttb_cli_number(opt, value, &v)) return TTB_EXIT_USAGE;
  if (ttb_check_elements_invalid(v))
    return ttb_cli_usage("--elements %s: a multiple of 4 from 4 to 2000", value);
  *(int *)elements = (int)v;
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
      TTB_OPTION_CALL("--deck", &a->deck, deck_option,
       "  --deck D           modal (default, or the bridge file's deck key): the span's sine modes,\n"
       "                     zeta in each; fe: a beam of finite elements (models/hslm_fe_bridge.lua,\n"
       "                     generated once per span and element count), 4 elements per half-wave\n"
       "                     of the top mode, Rayleigh damping C = a M + b K at zeta in the first\n"
       "                     and the top mode (less between them: the report gives the lowest);\n"
       "                     moving forces only, integrated by bdf unless --method is given\n"),
      TTB_OPTION_CALL("--elements", &a->elements, elements_option,
       "  --elements N       the fe deck's elements (a multiple of 4; or the bridge file's elements)\n"),
      TTB_CLI_INTEGRATE_OPTIONS(&a->o.integ, &a->o.user_atol, &a->o.user_method),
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
  if (r->fe_deck)
    printf("  deck: %d finite elements, Rayleigh damping a = %.4g 1/s, b = %.4g s (zeta at n0 "
           "and mode %d; lowest %.3f %% at mode %d)\n", r->elements, r->rayleigh_a,
           r->rayleigh_b, r->modes, 100 * r->zeta_low, r->zeta_low_mode);
  printf("  %ld crossings (%s, %s deck) in %.2f s on %d threads\n", r->nspeeds * TTB_HSLM_TRAINS,
         r->coupled ? "coupled vehicles" : "moving forces", r->fe_deck ? "finite-element" : "modal",
         r->seconds, r->threads);
}

/* The models of the check: hslm_bridge, the library's hslm_fe_bridge.lua laid
   out for b, or the ten coupled trains of its hslm_coupled.lua, argument
   TRAIN = 1 .. 10. */
static int open_models(const ttb_bridge *b, ttb_model_handle *h, const ttb_model **models) {
  char lib[4096], path[4096], train[32];
  ttb_cli_args args;
  int j, coupled = b->coupled;
  if (b->fe_deck && !coupled) {
    char span[64], elements[64];
    ttb_error err;
    int n;
    if (ttb_check_elements(b, &n, &err)) {
      fprintf(stderr, "ttb: %s\n", err.msg);
      return -1;
    }
    ttb_library_path(lib, sizeof lib);
    snprintf(span, sizeof span, "SPAN=%.17g", b->span);
    snprintf(elements, sizeof elements, "ELEMENTS=%d", n);
    args.n = 0;
    if (ttb_pathf(path, "%s/hslm_fe_bridge.lua", lib) ||
        ttb_cli_arg_option(&args, "--arg", span) ||
        ttb_cli_arg_option(&args, "--arg", elements) || ttb_cli_open_args(path, &args, &h[0]))
      return -1;
    models[0] = h[0].model;
    return 0;
  }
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
  if (a.deck) b.fe_deck = strcmp(a.deck, "fe") == 0;
  if (a.elements) b.elements = a.elements;
  if (b.fe_deck && b.coupled) {
    fprintf(stderr, "ttb: %s: a deck of finite elements (--deck fe) is checked with moving forces "
            "only, not coupled vehicles\n", b.where);
    return EXIT_FAILURE;
  }
  if (a.elements && !b.fe_deck) return ttb_cli_usage("%s", "--elements belongs to --deck fe");
  ttb_cli_stem(a.bridge, name, sizeof name);
  if (ttb_pathf(sweep_path, "%s/%s_check_sweep.csv", a.out, name))
    return ttb_cli_usage("--out %s: the path is too long", a.out);
  if (ttb_mkdirs(a.out, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  a.o.sweep_path = sweep_path;
  memset(h, 0, sizeof h);
  if (open_models(&b, h, models)) {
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
