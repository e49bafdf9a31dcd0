/*
 * bench_check: the wall time of the full `ttb check` of a 20 m ballasted
 * bridge (benchmarks/bridges/ballasted_20m.lua: 10 HSLM-A trains x 151
 * speeds, 3 modes to 41 Hz) with the trains as moving forces, on 1 thread and
 * on every core, and the accuracy of the check's default tolerances (rtol
 * 1e-4, atol from the acceleration limit): its governing acceleration, dynamic
 * factor and deflection against a run at rtol 1e-8, atol 1e-14. Then the same
 * check with coupled vehicles (models/hslm_coupled.lua, TRAIN = 1 .. 10, generated into the cache
 * first when missing; the generation is not timed) on every core, and its
 * governing values against the moving forces'. Prints figures; no test
 * depends on them.
 *   build/benchmarks/bench_check            (moving forces and coupled vehicles)
 *   build/benchmarks/bench_check moving     (moving forces only)
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hslm_bridge.h"
#include "ttb_check.h"
#include "ttb_registry.h"
#include "ttb_shipped.h"

static int run(ttb_bridge *b, const ttb_hslm_train *tr, const ttb_model *const *models,
               double rtol, int threads, ttb_check_result *r) {
  ttb_check_opts o;
  ttb_error err;
  ttb_check_defaults(&o);
  if (rtol < 1e-4) o.integ.rtol = rtol, o.integ.atol = 1e-14, o.user_atol = 1; /* the reference */
  o.threads = threads;
  if (ttb_check_run(b, tr, models, &o, r, &err)) {
    fprintf(stderr, "bench_check: %s\n", err.msg);
    return 1;
  }
  printf("%s, rtol %.0e, %d thread%s: %ld crossings in %.2f s (%.2f ms each); peak acceleration "
         "%.4f m/s^2 (HSLM-%s at %.1f km/h), 1 + phi'dyn %.4f, dynamic deflection %.4f mm\n",
         b->coupled ? "coupled vehicles" : "moving forces", rtol, r->threads,
         r->threads > 1 ? "s" : "", r->nspeeds * TTB_HSLM_TRAINS, r->seconds,
         1e3 * r->seconds * r->threads / (double)(r->nspeeds * TTB_HSLM_TRAINS), r->acc_max.value,
         tr[r->acc_max.train].name, 3.6 * r->acc_max.speed, r->factor_max.value,
         1e3 * r->dyn_deflection);
  if (b->coupled)
    printf("  comfort: peak car-body acceleration %.4f m/s^2 (HSLM-%s at %.1f km/h), Sperling Wz "
           "%.3f (HSLM-%s at %.1f km/h)\n", r->body_max.value, tr[r->body_max.train].name,
           3.6 * r->body_max.speed, r->wz_max.value, tr[r->wz_max.train].name,
           3.6 * r->wz_max.speed);
  return 0;
}

static void compare(const char *what, const ttb_check_result *a, const ttb_check_result *ref) {
  printf("%s: acceleration %+.2e, dynamic factor %+.2e, deflection %+.2e (relative)\n", what,
         a->acc_max.value / ref->acc_max.value - 1, a->factor_max.value / ref->factor_max.value - 1,
         a->dyn_deflection / ref->dyn_deflection - 1);
}

/* The coupled check: the ten models opened (generated when not cached), run on every core. */
static int coupled(ttb_bridge *b, const ttb_hslm_train *tr, const ttb_check_result *moving) {
  ttb_model_handle h[TTB_HSLM_TRAINS];
  const ttb_model *models[TTB_HSLM_TRAINS];
  ttb_check_result r;
  ttb_error err;
  char path[4096], text[32];
  ttb_model_arg train;
  int j, rc = 0;
  memset(h, 0, sizeof h);
  setenv("TTB_GEN", BENCH_TTBGEN, 0);
  setenv("TTB_LIB", BENCH_MODELS, 0);
  for (j = 0; rc == 0 && j < TTB_HSLM_TRAINS; j++) {
    snprintf(path, sizeof path, "%s/hslm_coupled.lua", BENCH_MODELS);
    snprintf(text, sizeof text, "TRAIN=%d", j + 1);
    if ((rc = ttb_model_arg_parse(text, &train, &err)) ||
        (rc = ttb_model_open_args(path, &train, 1, ttb_shipped_models, &h[j], &err)))
      fprintf(stderr, "bench_check: %s\n", err.msg);
    models[j] = h[j].model;
  }
  b->coupled = 1;
  if (rc == 0 && (rc = run(b, tr, models, 1e-4, 0, &r)) == 0) {
    compare("coupled vehicles against moving forces", &r, moving);
    ttb_check_free(&r);
  }
  for (j = 0; j < TTB_HSLM_TRAINS; j++) ttb_model_close(&h[j]);
  return rc;
}

int main(int argc, char **argv) {
  ttb_bridge b;
  ttb_hslm_train tr[TTB_HSLM_TRAINS];
  ttb_check_result fast, one, fine;
  const ttb_model *moving[1] = {&hslm_bridge_model};
  ttb_error err;
  int rc;
  if (ttb_bridge_load(BENCH_DIR "/bridges/ballasted_20m.lua", &b, &err) ||
      ttb_hslm_load(BENCH_MODELS, tr, &err)) {
    fprintf(stderr, "bench_check: %s\n", err.msg);
    return 1;
  }
  if (run(&b, tr, moving, 1e-4, 0, &fast) || run(&b, tr, moving, 1e-4, 1, &one) ||
      run(&b, tr, moving, 1e-8, 0, &fine))
    return 1;
  compare("default tolerance against rtol 1e-8", &fast, &fine);
  rc = argc > 1 && strcmp(argv[1], "moving") == 0 ? 0 : coupled(&b, tr, &fine);
  ttb_check_free(&fast);
  ttb_check_free(&one);
  ttb_check_free(&fine);
  return rc;
}
