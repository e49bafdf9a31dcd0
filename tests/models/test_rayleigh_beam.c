/*
 * test_rayleigh_beam: Rayleigh damping C = a M + b K on ttb.beam
 * (rayleigh_beam.lua), by the free-vibration decay of its modes.
 *
 * Mode i of a simply supported beam has omega_i = (i pi / L)^2 sqrt(EI / mu)
 * and, under C = a M + b K, the damping ratio
 *   zeta_i = a / (2 omega_i) + b omega_i / 2.
 * Released from q_i(0) = q0 at rest it moves as the damped oscillator
 *   q_i(t) = q0 e^(-zeta_i omega_i t) (cos w_d t + zeta_i omega_i / w_d sin w_d t),
 *   w_d = omega_i sqrt(1 - zeta_i^2).
 * Beam F takes { f1, f2, zeta }: with f1 and f2 set to the frequencies of
 * modes 1 and 3 (from the closed form above), those two modes must decay
 * with the ratio zeta itself, which is what "a ratio at two frequencies"
 * means, and mode 2 (between them) with the smaller ratio of the formula,
 * a = 2 zeta w1 w2 / (w1 + w2), b = 2 zeta / (w1 + w2) computed here. Beam C
 * takes { a, b }: every mode the formula's ratio, and so does each mode j
 * of the modal bridge M (ttb.modal_bridge, its own zeta_j 0) at its
 * omega_j = 2 pi f_j (3 and 6 Hz). Each mode's history over
 * 2 s (5 to 44 periods) must match its oscillator to 1e-6 of q0, which
 * dopri5 at rtol 1e-10 meets by orders of magnitude; a ratio wrong by 1 %
 * would miss it by a factor of 300 and more.
 */
#define _DEFAULT_SOURCE /* M_PI */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "simulate.h"
#include "test_util.h"
#include "ttb_registry.h"

#define Q0 1e-3
#define T_END 2.0

/* The largest deviation of coordinate `name` (released from Q0 alone of all
   coordinates) from the oscillator of omega and zeta, relative to Q0. */
static double decay_error(ttb_instance *in, const char *name, double omega, double zeta) {
  const ttb_model *m = in->model;
  double *x0 = calloc((size_t)m->nx, sizeof(double)), worst = INFINITY;
  int out = output_index(m, name), q = -1;
  ttb_integrate_opts o;
  history h;
  for (int i = 0; i < m->nq; i++)
    if (strcmp(m->coord_names[i], name) == 0) q = i;
  if (!x0 || out < 0 || q < 0) {
    fprintf(stderr, "test_rayleigh_beam: no coordinate %s\n", name);
    free(x0);
    return INFINITY;
  }
  x0[q] = Q0;
  ttb_integrate_defaults(&o);
  o.rtol = 1e-10, o.atol = 1e-16, o.out_dt = 1e-3;
  if (simulate_instance(in, x0, T_END, &o, out, &h) == TTB_OK) {
    double wd = omega * sqrt(1 - zeta * zeta);
    worst = 0;
    for (int k = 0; k < h.n; k++) {
      double t = h.t[k];
      double cf = Q0 * exp(-zeta * omega * t) * (cos(wd * t) + zeta * omega / wd * sin(wd * t));
      worst = fmax(worst, fabs(h.y[k] - cf) / Q0);
    }
    printf("%s: omega %.4f rad/s, zeta %.6f, largest deviation %.2e of q0 over %d outputs\n", name,
           omega, zeta, worst, h.n);
  }
  history_free(&h);
  free(x0);
  return worst;
}

int main(void) {
  ttb_model_handle h;
  ttb_error err;
  if (ttb_model_open_args(TEST_DIR "/rayleigh_beam.lua", NULL, 0, NULL, &h, &err)) {
    fprintf(stderr, "test_rayleigh_beam: %s\n", err.msg);
    return 1;
  }
  const ttb_model *m = h.model;
  const double *d = m->param_defaults;
  const double L = d[param_index(m, "L")], EI = d[param_index(m, "EI")], mu = d[param_index(m, "mu")];
  const double zr = d[param_index(m, "zr")], a_c = d[param_index(m, "a")], b_c = d[param_index(m, "b")];
  double omega[4];
  for (int i = 1; i <= 3; i++) omega[i] = pow(i * M_PI / L, 2) * sqrt(EI / mu);
  ttb_instance *in = ttb_instance_new(m, &err);
  CHECK(in != NULL);
  if (in) {
    CHECK(ttb_instance_set(in, "f1", omega[1] / (2 * M_PI), &err) == 0);
    CHECK(ttb_instance_set(in, "f2", omega[3] / (2 * M_PI), &err) == 0);
    const double w1 = omega[1], w2 = omega[3];
    const double a_f = 2 * zr * w1 * w2 / (w1 + w2), b_f = 2 * zr / (w1 + w2);
    for (int i = 1; i <= 3; i++) {
      char name[16];
      double zeta_f = a_f / (2 * omega[i]) + b_f * omega[i] / 2;
      double zeta_c = a_c / (2 * omega[i]) + b_c * omega[i] / 2;
      if (i != 2) CHECK_NEAR(zeta_f, zr, 1e-15); /* the formula's own promise */
      else CHECK(zeta_f < zr);
      snprintf(name, sizeof name, "F_q%d", i);
      CHECK(decay_error(in, name, omega[i], zeta_f) < 1e-6);
      snprintf(name, sizeof name, "C_q%d", i);
      CHECK(decay_error(in, name, omega[i], zeta_c) < 1e-6);
    }
    for (int j = 1; j <= 2; j++) {
      char name[16], f[16];
      double w = 2 * M_PI * 3 * j; /* 3 and 6 Hz */
      snprintf(f, sizeof f, "M_f%d", j);
      CHECK(ttb_instance_set(in, f, w / (2 * M_PI), &err) == 0);
      snprintf(name, sizeof name, "M_b%d", j);
      CHECK(decay_error(in, name, w, a_c / (2 * w) + b_c * w / 2) < 1e-6);
    }
    ttb_instance_free(in);
  }
  ttb_model_close(&h);
  return test_report("test_rayleigh_beam");
}
