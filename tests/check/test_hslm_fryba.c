/*
 * test_hslm_fryba: the shipped model hslm_bridge (HSLM-A trains as moving
 * axle loads on a simply supported beam), run by the sweep engine as
 * `ttb check` runs it, against the closed-form modal superposition of moving
 * forces (Fryba, "Vibration of solids and structures under moving loads",
 * ch. 1, with damping). Mode i of the beam, phi_i = sqrt(2/L) sin(i pi x/L):
 *   q'' + 2 zeta w q' + w^2 q = F0 sin(W t'),  F0 = -P sqrt(2/L) / mu,  W = i pi v / L
 * for an axle on the span, 0 <= t' = t - x_k / v <= L / v, from rest; then
 * free damped vibration. The forced part: q_p = a sin W t' + b cos W t',
 *   a = F0 (w^2 - W^2) / D, b = -F0 2 zeta w W / D, D = (w^2 - W^2)^2 + (2 zeta w W)^2,
 * the homogeneous part e^(-zeta w t') (C cos w_d t' + E sin w_d t') with
 * C = -b, E = (zeta w C - a W) / w_d; the axles and modes superpose.
 *
 * And two properties of resonance the closed form predicts (one mode,
 * undamped): a force that has crossed leaves a free vibration proportional
 * to cos(pi L / lambda), lambda = v / n_0; so at v = n_0 D (resonance with the
 * coach length D) a span L = 1.5 D is left at rest by every axle (first-mode
 * cancellation), and a span L = 2 D is not; the peak of the damped response
 * against speed lies at v = n_0 D.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hslm_bridge.h"
#include "simulate.h"
#include "test_util.h"
#include "ttb_sweep_run.h"

static const ttb_model *m = &hslm_bridge_model;

/* HSLM-A1 written from EN 1991-2 Figure E.1 here, independently of
   models/ttb/en1991/hslm.lua: N = 18, D = 18 m, d = 2 m, P = 170 kN. */
#define N_A1 18
#define D_A1 18.0
#define P_A1 170e3
static int a1_axles(double *x) {
  static const double front[] = {0, 3, 14, 17, 24.05, 27.05};
  int n = 0, j;
  double last;
  for (j = 0; j < 6; j++) x[n++] = front[j];
  for (j = 0; j <= N_A1; j++) x[n++] = 42.05 + j * D_A1, x[n++] = 42.05 + j * D_A1 + 2.0;
  last = x[n - 1];
  for (j = 5; j >= 0; j--) x[n++] = last + 42.05 - front[j];
  return n; /* 2 N + 14 */
}

typedef struct beam {
  double L, EI, mu, zeta, v;
  int modes;
} beam;

/* Mode i's coordinate, velocity and acceleration at t under the axles x[0..n). */
static void modal(const beam *b, int i, const double *x, int n, double t, double *q, double *qd,
                  double *qdd) {
  double w = (i * M_PI / b->L) * (i * M_PI / b->L) * sqrt(b->EI / b->mu), z = b->zeta;
  double wd = w * sqrt(1 - z * z), W = i * M_PI * b->v / b->L, T = b->L / b->v;
  double F0 = -P_A1 * sqrt(2 / b->L) / b->mu, D = pow(w * w - W * W, 2) + pow(2 * z * w * W, 2);
  double a = F0 * (w * w - W * W) / D, bb = -F0 * 2 * z * w * W / D, C = -bb;
  double E = (z * w * C - a * W) / wd;
  int k;
  *q = *qd = *qdd = 0;
  for (k = 0; k < n; k++) {
    double tp = t - x[k] / b->v, s = tp < T ? tp : T, e = exp(-z * w * s), y, yd, f = 0;
    if (tp < 0) continue;
    y = a * sin(W * s) + bb * cos(W * s) + e * (C * cos(wd * s) + E * sin(wd * s));
    yd = a * W * cos(W * s) - bb * W * sin(W * s) +
         e * ((-z * w * C + wd * E) * cos(wd * s) + (-z * w * E - wd * C) * sin(wd * s));
    if (tp <= T) {
      f = F0 * sin(W * tp);
    } else { /* free vibration from the state at exit */
      double tau = tp - T, ef = exp(-z * w * tau), y0 = y, v0 = yd;
      y = ef * (y0 * cos(wd * tau) + (v0 + z * w * y0) / wd * sin(wd * tau));
      yd = ef * (v0 * cos(wd * tau) - (z * w * v0 + w * w * y0) / wd * sin(wd * tau));
    }
    *q += y, *qd += yd, *qdd += f - 2 * z * w * yd - w * w * y;
  }
}

/* Peaks over [0, t_end] of the closed form: displacement and acceleration at
   midspan, acceleration at the quarter point; sampled every dt and refined by
   the parabola through a sample and its neighbours. */
static void closed_peaks(const beam *b, const double *x, int n, double t_end, double *disp,
                         double *acc, double *acc_q1) {
  const double dt = 2e-4;
  double prev[3][2] = {{0}}, *out[3] = {disp, acc, acc_q1};
  long j, steps = (long)(t_end / dt);
  int c;
  *disp = *acc = *acc_q1 = 0;
  for (j = 0; j <= steps; j++) {
    double y[3] = {0, 0, 0};
    int i;
    for (i = 1; i <= b->modes; i++) {
      double q, qd, qdd;
      modal(b, i, x, n, j * dt, &q, &qd, &qdd);
      y[0] += sqrt(2 / b->L) * sin(i * M_PI / 2) * q;
      y[1] += sqrt(2 / b->L) * sin(i * M_PI / 2) * qdd;
      y[2] += sqrt(2 / b->L) * sin(i * M_PI / 4) * qdd;
    }
    for (c = 0; c < 3; c++) {
      double y0 = fabs(prev[c][0]), y1 = fabs(prev[c][1]), y2 = fabs(y[c]);
      if (y2 > *out[c]) *out[c] = y2;
      if (j >= 2 && y1 >= y0 && y1 >= y2 && y0 + y2 - 2 * y1 < 0) {
        double top = y1 - (y2 - y0) * (y2 - y0) / (8 * (y0 + y2 - 2 * y1));
        if (top > *out[c]) *out[c] = top;
      }
      prev[c][0] = prev[c][1], prev[c][1] = y[c];
    }
  }
}

/* The sweep of hslm_bridge over speeds (list) for train A1 at b; stats: the
   statistics named in collect, npoints x ncollect into out. */
static int sweep(const beam *b, const double *v, int nv, const char *const *collect, int nc,
                 double rtol, double *out) {
  char sets[5][64], spec[4096];
  const char *set_ptrs[5] = {sets[0], sets[1], sets[2], sets[3], sets[4]};
  ttb_sweep s;
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  ttb_error err;
  size_t len;
  int k, rc;
  snprintf(sets[0], 64, "L=%.17g", b->L);
  snprintf(sets[1], 64, "EI=%.17g", b->EI);
  snprintf(sets[2], 64, "mu=%.17g", b->mu);
  snprintf(sets[3], 64, "zeta=%.17g", b->zeta);
  snprintf(sets[4], 64, "modes=%d", b->modes);
  rc = ttb_sweep_init(&s, m, set_ptrs, 5, &err);
  len = (size_t)snprintf(spec, sizeof spec, "v=");
  for (k = 0; k < nv; k++) len += (size_t)snprintf(spec + len, sizeof spec - len, "%s%.17g", k ? "," : "", v[k]);
  s.integ.rtol = rtol;
  s.integ.atol = 1e-14;
  if (rc == 0) rc = ttb_sweep_vary(&s, spec, &err);
  for (k = 0; rc == 0 && k < nc; k++) rc = ttb_sweep_collect(&s, collect[k], &err);
  ttb_sweep_run_defaults(&o);
  if (rc == 0) rc = ttb_sweep_run(&s, &o, out, &rep, &err);
  if (rc) fprintf(stderr, "sweep: %s\n", err.msg);
  ttb_sweep_free(&s);
  return rc;
}

static double n0_of(const beam *b) { return M_PI / (2 * b->L * b->L) * sqrt(b->EI / b->mu); }

/* The model against the closed form at three speeds, three modes, damped. */
static void closed_form(void) {
  static const char *const collect[] = {"disp_mid:max_abs", "acc_mid:max_abs", "acc_q1:max_abs"};
  beam b = {20, 1.4e10, 15000, 0.015, 0, 3};
  double x[64], v[3], got[9];
  int n = a1_axles(x), k;
  CHECK_INT(n, 2 * N_A1 + 14);
  v[0] = 50, v[1] = n0_of(&b) * D_A1, v[2] = 90; /* below, at and above the first resonance */
  CHECK_INT(sweep(&b, v, 3, collect, 3, 1e-9, got), TTB_OK);
  for (k = 0; k < 3; k++) {
    double disp, acc, acc_q1, t_end;
    b.v = v[k];
    t_end = (x[n - 1] + b.L) / b.v + 1 / (2 * n0_of(&b));
    closed_peaks(&b, x, n, t_end, &disp, &acc, &acc_q1);
    printf("v %6.2f m/s: disp %.6e (closed %.6e)  acc %.6f (closed %.6f)  acc_q1 %.6f (closed %.6f)\n",
           v[k], got[3 * k], disp, got[3 * k + 1], acc, got[3 * k + 2], acc_q1);
    CHECK_NEAR(got[3 * k], disp, 1e-4 * disp);
    CHECK_NEAR(got[3 * k + 1], acc, 1e-3 * acc);
    CHECK_NEAR(got[3 * k + 2], acc_q1, 1e-3 * acc_q1);
  }
}

/* The peak acceleration against speed near v = n0 D lies there. */
static void resonance(void) {
  static const char *const collect[] = {"acc_mid:max_abs"};
  beam b = {20, 1.4e10, 15000, 0.01, 0, 1};
  double v0 = n0_of(&b) * D_A1, v[41], acc[41];
  int k, best = 0;
  for (k = 0; k < 41; k++) v[k] = v0 * (0.9 + 0.005 * k);
  CHECK_INT(sweep(&b, v, 41, collect, 1, 1e-7, acc), TTB_OK);
  for (k = 1; k < 41; k++)
    if (acc[k] > acc[best]) best = k;
  printf("resonance: peak at %.3f m/s, n0 D = %.3f m/s; at n0 D %.3f, 10 %% off %.3f m/s^2\n",
         v[best], v0, acc[20], acc[0]);
  CHECK(fabs(v[best] / v0 - 1) <= 0.0051); /* the grid's step */
  CHECK(acc[20] > 3 * acc[0]);
}

/* One mode, undamped, at v = n0 D: the free vibration left after the train
   has left, against the peak while it crosses, for L = 1.5 D and L = 2 D. */
static double residual(double L) {
  static const char *const collect[] = {"disp_mid:max_abs"};
  beam b = {L, 0, 15000, 0, 0, 1};
  double x[64], n0 = 3.5, v, peak, res[1];
  int n = a1_axles(x);
  ttb_integrate_opts o;
  history h = {0};
  double *p = malloc(sizeof(double) * (size_t)m->np);
  int j;
  b.EI = b.mu * pow(2 * L * L * n0 / M_PI, 2);
  v = n0 * D_A1;
  CHECK_INT(sweep(&b, &v, 1, collect, 1, 1e-10, res), TTB_OK);
  peak = res[0];
  for (j = 0; j < m->np; j++) p[j] = m->param_defaults[j];
  p[param_index(m, "L")] = L, p[param_index(m, "EI")] = b.EI, p[param_index(m, "zeta")] = 0;
  p[param_index(m, "modes")] = 1, p[param_index(m, "v")] = v;
  ttb_integrate_defaults(&o);
  o.rtol = 1e-10, o.atol = 1e-15, o.out_dt = 1e-3;
  CHECK_INT(simulate(m, p, NULL, (x[n - 1] + L) / v + 1 / n0, &o,
                     output_index(m, "disp_mid"), &h), TTB_OK);
  {
    double tail = 0, t_exit = (x[n - 1] + L) / v;
    for (j = 0; j < h.n; j++)
      if (h.t[j] > t_exit && fabs(h.y[j]) > tail) tail = fabs(h.y[j]);
    history_free(&h);
    free(p);
    printf("L = %.1f m = %.2f D: peak %.4e m, left after the train %.4e m\n", L, L / D_A1, peak, tail);
    return tail / peak;
  }
}

int main(void) {
  closed_form();
  resonance();
  CHECK(residual(1.5 * D_A1) < 1e-4);
  CHECK(residual(2.0 * D_A1) > 0.3);
  return test_report("hslm_fryba");
}
