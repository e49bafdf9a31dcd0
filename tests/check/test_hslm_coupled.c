/*
 * test_hslm_coupled: the coupled HSLM-A1 train (models/hslm_coupled.lua with
 * TRAIN=1, ttb.en1991.hslm_train) against the same train as moving forces
 * (the shipped hslm_bridge, train = 1) as the vehicles' masses go to zero.
 *
 * With mass_scale = eps every vehicle mass, inertia, stiffness and damping is
 * eps times its value: the vehicles keep their frequencies and damping ratios,
 * and the forces they put on the deck beyond the static P (the same list in
 * both models) are eps times those of a vehicle of unit scale moving with the
 * deck. The deck's equations differ from the moving-force ones by O(eps)
 * terms, so its response does too:
 *   e(eps) = max_t |y_coupled(t) - y_moving(t)| / max_t |y_moving(t)| = C eps + O(eps^2)
 * for the midspan deflection and acceleration. Checked: at eps = 1e-1, 1e-2,
 * 1e-3 the observed order log10(e(eps) / e(eps / 10)) is 1 within 0.05 (a
 * bound e(eps) <= 2 C eps follows), at a speed near the first resonance
 * (v = n0 D, where the interaction matters most) and well below it; the
 * integration error (rtol 1e-10) lies far below e(1e-3). The car bodies'
 * peak acceleration tends to a finite limit (the vehicles' motion on the
 * moving-force deck): its change from eps = 1e-2 to 1e-3 is printed.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hslm_bridge.h"
#include "test_util.h"
#include "ttb_instance.h"
#include "ttb_integrate.h"
#include "ttb_recorder.h"
#include "ttb_registry.h"
#include "ttb_shipped.h"

#define OUT_DT 1e-3 /* s: both models recorded at the same times */
#define NSCALES 3
static const double scales[NSCALES] = {1e-1, 1e-2, 1e-3};
static const char *const deck[] = {"disp_mid", "acc_mid"};

typedef struct bridge_case {
  double L, EI, mu, zeta, v;
} bridge_case;

/* Runs m at the case (and mass_scale = eps when eps > 0) into rec; outputs
   named in cols (deck[], then car1_acc for the coupled model). */
static int crossing(const ttb_model *m, const bridge_case *c, double eps, ttb_recorder *rec) {
  ttb_instance *in;
  ttb_integrate_opts o;
  ttb_error err;
  int cols[3], n = 0, j, k, rc;
  if (!(in = ttb_instance_new(m, &err))) return -1;
  rc = ttb_instance_set(in, "L", c->L, &err) || ttb_instance_set(in, "EI", c->EI, &err) ||
       ttb_instance_set(in, "mu", c->mu, &err) || ttb_instance_set(in, "zeta", c->zeta, &err) ||
       ttb_instance_set(in, "modes", 3, &err) || ttb_instance_set(in, "v", c->v, &err) ||
       (eps > 0 ? ttb_instance_set(in, "mass_scale", eps, &err)
                : ttb_instance_set(in, "train", 1, &err)) ||
       ttb_instance_update(in, &err);
  for (j = 0; j < 3; j++) /* deck[0], deck[1], then car1_acc when the model has it */
    for (k = 0; k < m->ny; k++)
      if (strcmp(m->output_names[k], j < 2 ? deck[j] : "car1_acc") == 0) cols[n++] = k;
  ttb_integrate_defaults(&o);
  o.rtol = 1e-10, o.atol = 1e-14, o.out_dt = OUT_DT;
  if (rc == 0) rc = ttb_recorder_init(rec, in, cols, n, 8192, &err);
  if (rc == 0) {
    ttb_system sys = ttb_instance_system(in);
    rc = ttb_integrate(&sys, 0.0, in->x0, in->t_end, &o, ttb_recorder_output, rec, NULL, &err);
  }
  if (rc) fprintf(stderr, "test_hslm_coupled: %s\n", err.msg);
  ttb_instance_free(in);
  return rc;
}

static double peak(const ttb_history *h, int col) {
  double top = 0.0;
  long i;
  for (i = 0; i < h->nrow; i++)
    if (fabs(TTB_HISTORY_AT(h, i, col)) > top) top = fabs(TTB_HISTORY_AT(h, i, col));
  return top;
}

/* e of column col: the largest difference over the common rows, relative. */
static double difference(const ttb_history *a, const ttb_history *ref, int col) {
  double top = 0.0;
  long i, n = a->nrow < ref->nrow ? a->nrow : ref->nrow;
  for (i = 0; i < n; i++) {
    double d = fabs(TTB_HISTORY_AT(a, i, col) - TTB_HISTORY_AT(ref, i, col));
    if (d > top) top = d;
  }
  return top / peak(ref, col);
}

static void converges(const ttb_model *coupled, const bridge_case *c) {
  ttb_recorder moving, rec[NSCALES];
  double e[NSCALES][2], body[NSCALES];
  int s, j;
  CHECK_INT(crossing(&hslm_bridge_model, c, 0.0, &moving), 0);
  CHECK_INT((int)(moving.rec.nrow > 100), 1);
  for (s = 0; s < NSCALES; s++) {
    CHECK_INT(crossing(coupled, c, scales[s], &rec[s]), 0);
    CHECK_INT((int)rec[s].rec.nrow, (int)moving.rec.nrow); /* the same duration and times */
    for (j = 0; j < 2; j++) e[s][j] = difference(&rec[s].rec, &moving.rec, j);
    body[s] = peak(&rec[s].rec, 2);
    printf("v %.2f m/s, mass_scale %.0e: e(disp_mid) %.3e, e(acc_mid) %.3e, peak car 1 "
           "acceleration %.5f m/s^2\n", c->v, scales[s], e[s][0], e[s][1], body[s]);
  }
  for (s = 0; s + 1 < NSCALES; s++)
    for (j = 0; j < 2; j++) {
      double order = log10(e[s][j] / e[s + 1][j]);
      printf("  order of %s between %.0e and %.0e: %.4f\n", deck[j], scales[s], scales[s + 1], order);
      CHECK_NEAR(order, 1.0, 0.05);
    }
  printf("  peak car 1 acceleration: %.3e relative change from 1e-2 to 1e-3\n",
         fabs(body[2] / body[1] - 1));
  CHECK_NEAR(body[2] / body[1], 1.0, 0.05);
  ttb_recorder_free(&moving);
  for (s = 0; s < NSCALES; s++) ttb_recorder_free(&rec[s]);
}

int main(void) {
  ttb_model_handle h;
  ttb_error err;
  bridge_case c = {20, 2.0e10, 15000, 0.015, 0};
  double n0 = 3.14159265358979323846 / (2 * c.L * c.L) * sqrt(c.EI / c.mu);
  ttb_model_arg train;
  if (ttb_model_arg_parse("TRAIN=1", &train, &err) ||
      ttb_model_open_args(TTB_MODELS_DIR "/hslm_coupled.lua", &train, 1, ttb_shipped_models, &h,
                          &err)) {
    fprintf(stderr, "test_hslm_coupled: %s\n", err.msg);
    return 1;
  }
  c.v = n0 * 18.0; /* HSLM-A1's first resonance, D = 18 m */
  converges(h.model, &c);
  c.v = 50.0;
  converges(h.model, &c);
  ttb_model_close(&h);
  return test_report("test_hslm_coupled");
}
