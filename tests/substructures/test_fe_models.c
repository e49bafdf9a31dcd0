/*
 * test_fe_models: models with a finite-element substructure, generated
 * from their files (ttb_subsys.h), against closed forms.
 *
 * fe_force.lua: a force P moving at v over a simply supported beam of E
 * Hermite elements (EI, mu, span L). The modal closed form (undamped, from
 * rest, the force on the span for 0 <= t <= L / v):
 *   w(x, t) = -sum_n 2 P / (mu L) / (w_n^2 - W_n^2) (sin W_n t - W_n / w_n sin w_n t) sin(n pi x / L),
 *   w_n = (n pi / L)^2 sqrt(EI / mu), W_n = n pi v / L (200 modes).
 * The midspan deflection's largest error over the crossing, relative to its
 * peak, falls as the elements are refined (10, 20, 40): the lumped mass's
 * frequencies converge as l^2, so the observed order is about 2, and at 40
 * elements it is below 0.3 %. The same model with the force standing at
 * midspan (P_mid, v's force at the support, t = 0): its static equilibrium
 * is P L^3 / (48 EI) to rounding, the Hermite elements being exact for a
 * load at a node.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* M_PI */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_instance.h"
#include "ttb_integrate.h"
#include "ttb_recorder.h"
#include "ttb_registry.h"

#define L 30.0
#define EI 2e10
#define MU 1e4
#define V 30.0
#define P 1e5

static double closed_form(double x, double t) {
  double w = 0.0;
  for (int n = 1; n <= 200; n++) {
    double wn = pow(n * M_PI / L, 2) * sqrt(EI / MU), Wn = n * M_PI * V / L;
    w -= 2 * P / (MU * L) / (wn * wn - Wn * Wn) * (sin(Wn * t) - Wn / wn * sin(wn * t)) *
         sin(n * M_PI * x / L);
  }
  return w;
}

static int open_model(int elements, ttb_model_handle *h) {
  ttb_model_arg a;
  ttb_error err;
  snprintf(a.name, sizeof a.name, "ELEMENTS");
  snprintf(a.value, sizeof a.value, "%d", elements);
  if (ttb_model_open_args(TEST_DIR "/fe_force.lua", &a, 1, NULL, h, &err)) {
    fprintf(stderr, "test_fe_models: %s\n", err.msg);
    return -1;
  }
  return 0;
}

/* The largest error of the midspan deflection over the crossing, relative
   to the closed form's peak. */
static double crossing_error(int elements) {
  ttb_model_handle h;
  ttb_instance *in = NULL;
  ttb_recorder rec;
  ttb_integrate_opts o;
  ttb_error err;
  double e = -1;
  int col = 0;
  if (open_model(elements, &h)) return -1;
  if (!(in = ttb_instance_new(h.model, &err)) || ttb_instance_update(in, &err)) goto done;
  ttb_integrate_defaults(&o);
  o.rtol = 1e-9, o.atol = 1e-13, o.out_dt = 1e-3;
  if (ttb_recorder_init(&rec, in, &col, 1, 2048, &err) == 0) {
    ttb_system sys = ttb_instance_system(in);
    if (ttb_integrate(&sys, 0.0, in->x0, in->t_end, &o, ttb_recorder_output, &rec, NULL, &err) == 0) {
      double top = 0, worst = 0;
      for (long i = 0; i < rec.rec.nrow; i++) {
        double t = TTB_HISTORY_AT(&rec.rec, i, -1), cf = closed_form(L / 2, t);
        top = fmax(top, fabs(cf));
        worst = fmax(worst, fabs(TTB_HISTORY_AT(&rec.rec, i, 0) - cf));
      }
      e = worst / top;
    }
    ttb_recorder_free(&rec);
  }
done:
  if (e < 0) fprintf(stderr, "test_fe_models: %s\n", err.msg);
  ttb_instance_free(in);
  ttb_model_close(&h);
  return e;
}

int main(void) {
  const int elements[3] = {10, 20, 40};
  double e[3];
  for (int k = 0; k < 3; k++) {
    e[k] = crossing_error(elements[k]);
    printf("moving force, %d elements: largest midspan error %.3e of the peak\n", elements[k], e[k]);
    CHECK(e[k] > 0);
  }
  for (int k = 1; k < 3; k++) {
    double order = log2(e[k - 1] / e[k]);
    printf("observed order %d -> %d elements: %.2f\n", elements[k - 1], elements[k], order);
    CHECK_BETWEEN(order, 1.6, 2.6);
  }
  CHECK(e[2] < 3e-3);

  /* a force standing at midspan: P L^3 / (48 EI) */
  ttb_model_handle h;
  ttb_error err;
  if (open_model(20, &h) == 0) {
    ttb_instance *in = ttb_instance_new(h.model, &err);
    double y = NAN;
    CHECK(in && ttb_instance_set(in, "P_mid", P, &err) == 0 && ttb_instance_set(in, "P", 0, &err) == 0 &&
          ttb_instance_equilibrium(in, 0.0, &err) == 0);
    if (in) {
      double xdot[4096] = {0};
      if (in->model->nx <= 4096) in->model->outputs(0.0, in->x0, xdot, in->p, in->w, &y);
    }
    printf("static midspan deflection %.12e, P L^3 / (48 EI) = %.12e\n", y, -P * L * L * L / (48 * EI));
    CHECK_NEAR(y, -P * L * L * L / (48 * EI), 1e-10 * P * L * L * L / (48 * EI));
    ttb_instance_free(in);
    ttb_model_close(&h);
  }
  return test_report("test_fe_models");
}
