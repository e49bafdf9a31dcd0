/*
 * test_static: static equilibrium of the paper model (ttbi, Hertz contact).
 *
 * References, all computed here from the parameter values of docs/model.md:
 * 1. Train at the abutment (t = 0, rails rigid under every wheel): each wheel
 *    carries W/8, W = g (m_c + 2 m_b + 4 m_w) (the train is symmetric fore-aft
 *    and left-right), and the sags follow the springs in series:
 *      r_wy = -W/(8 k_H),  r_by = r_wy - (m_c/2 + m_b) g / (4 k_wy),
 *      r_cy = r_by - m_c g / (4 k_by);  no pitch, roll or lateral motion.
 * 2. The train at successive positions across the span (a crossing at
 *    vanishing speed: ttb_static_solve at t = x_1 / v), H_m = 0 and 30:
 *    a. sum of the contact forces = W;
 *    b. the whole state = the solution of the hand-assembled K(t) q = f_g
 *       (ttbi_hand.c, Gaussian elimination here), with K factorised dense
 *       (ttbi's 56 coordinates, the default) and sparse (KLU, forced);
 *    c. the midspan deflection of each beam = its 4-mode modal static sum
 *       under the model's axle loads P_ks at x_k, the four layers in series
 *       per mode i (rail bending E_r I_r k_i^4 in parallel with the chain
 *       k_p', k_b', k_f', E_b I_b k_i^4 + kappa_m k_i^2): exact for the model;
 *    d. (H_m = 0) the closed-form influence line of the bare beam,
 *       w(L/2) = -sum_k P_k x_k (3 L^2 - 4 x_k^2) / (48 E_b I_b)  (x_k <= L/2,
 *       mirrored otherwise), differs from the model by no more than the
 *       modal truncation (modes 5..20000 of the bare beam's series) plus the
 *       track layers' series compliance, both computed here.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paper_util.h"
#include "simulate.h"
#include "test_util.h"
#include "ttb_static.h"
#include "ttb_instance.h"
#include "ttbi.h"
#include "ttbi_hand.h"

#define NQ ttbi_NQ
static const ttb_model *m = &ttbi_model;

static double weight(const ttbi_par *s) { return s->g * (s->m_c + 2 * s->m_b + 4 * s->m_w); }

static double contact_out(const double *y, int k, int side) {
  char name[8];
  snprintf(name, sizeof name, "P%d%c", k + 1, side == 0 ? 'R' : 'L');
  return y[output_index(m, name)];
}

static void check_abutment(void) {
  ttbi_par s;
  ttbi_layout lay;
  ttb_error err;
  double p[ttbi_NP], x[ttbi_NX], xdot[ttbi_NX], y[ttbi_NY], *w, P, wy, by, cy;
  ttb_instance *in;
  int i, k, side, j;
  ttbi_spec(&s);
  ttbi_layout_of(m, &lay);
  ttbi_to_params(&s, m, p);
  in = instance_at(m, p);
    w = in ? in->w : NULL;
  CHECK_INT(ttb_initial_state(m, p, w, 0, x, &err), TTB_OK);
  CHECK_INT(m->rhs(0, x, p, w, xdot), 0);
  CHECK_INT(m->outputs(0, x, xdot, p, w, y), 0);
  P = weight(&s) / 8;
  wy = -P / s.k_H;
  by = wy - (s.m_c / 2 + s.m_b) * s.g / (4 * s.k_wy);
  cy = by - s.m_c * s.g / (4 * s.k_by);
  for (k = 0; k < 4; ++k)
    for (side = 0; side < 2; ++side) CHECK_NEAR(contact_out(y, k, side), P, 1e-9 * P);
  for (k = 0; k < 4; ++k) CHECK_NEAR(x[lay.wy[k]], wy, 1e-9 * fabs(wy));
  for (j = 0; j < 2; ++j) CHECK_NEAR(x[lay.by[j]], by, 1e-9 * fabs(by));
  CHECK_NEAR(x[lay.cy], cy, 1e-9 * fabs(cy));
  for (i = 0; i < NQ; ++i) {
    int vertical = i == lay.cy;
    for (j = 0; j < 2; ++j) vertical |= i == lay.by[j];
    for (k = 0; k < 4; ++k) vertical |= i == lay.wy[k];
    if (!vertical) CHECK_NEAR(x[i], 0, 1e-12);
  }
  printf("at the abutment: P = %.3f N per wheel (W/8 = %.3f), sags car %.6e, bogie %.6e, "
         "wheelset %.6e m (hand %.6e, %.6e, %.6e)\n",
         contact_out(y, 0, 0), P, x[lay.cy], x[lay.by[0]], x[lay.wy[0]], cy, by, wy);
  ttb_instance_free(in);
}

/* Midspan deflection of side `side` from loads P[k] at x[k] through the four
   track layers in series, 4 modes (exact for the model). */
static double modal_static(const ttbi_par *s, int side, const double *P, const double *xk) {
  double I_b = side == 0 ? s->I_bR : s->I_bL, kp = s->k_p / s->l_s, kb = s->k_b / s->l_s,
         kf = s->k_f / s->l_s, wmid = 0;
  int i, k;
  for (i = 1; i <= 4; ++i) {
    double kk = i * M_PI / s->L, Kr = s->E_r * s->I_r * pow(kk, 4),
           Kb = s->E_b * I_b * pow(kk, 4) + ttbi_kappa(s) * kk * kk;
    double A[16] = {Kr + kp, -kp, 0, 0,  -kp, kp + kb, -kb, 0,
                    0, -kb, kb + kf, -kf,  0, 0, -kf, kf + Kb};
    double b[4] = {0, 0, 0, 0};
    for (k = 0; k < 4; ++k) b[0] -= P[k] * ttbi_phi(s, i, xk[k]);
    paper_solve(4, A, b);
    wmid += ttbi_phi(s, i, s->L / 2) * b[3];
  }
  return wmid;
}

/* The bare beam's modal series from mode i0 to i1, the same loads. */
static double bare_series(const ttbi_par *s, int side, const double *P, const double *xk, int i0,
                          int i1) {
  double EI = s->E_b * (side == 0 ? s->I_bR : s->I_bL), wmid = 0;
  int i, k;
  for (i = i0; i <= i1; ++i) {
    double F = 0;
    if (i % 2 == 0) continue; /* even modes vanish at midspan */
    for (k = 0; k < 4; ++k) F -= P[k] * ttbi_phi(s, i, xk[k]);
    wmid += ttbi_phi(s, i, s->L / 2) * F / (EI * pow(i * M_PI / s->L, 4));
  }
  return wmid;
}

static double influence_line(const ttbi_par *s, int side, const double *P, const double *xk) {
  double EI = s->E_b * (side == 0 ? s->I_bR : s->I_bL), wmid = 0, L = s->L;
  int k;
  for (k = 0; k < 4; ++k) {
    double x = xk[k] <= L / 2 ? xk[k] : L - xk[k];
    if (xk[k] < 0 || xk[k] > L) continue;
    wmid -= P[k] * x * (3 * L * L - 4 * x * x) / (48 * EI);
  }
  return wmid;
}

static void check_crossing(double H_m) {
  ttbi_par s;
  ttbi_layout lay;
  ttb_error err;
  static double K[NQ * NQ];
  double p[ttbi_NP], q[NQ] = {0}, fg[NQ], xs[ttbi_NX] = {0}, xdot[ttbi_NX], y[ttbi_NY], *w;
  ttb_instance *in;
  double worst_modal = 0, worst_state = 0, worst_cf = 0, worst_trunc = 0, worst_track = 0;
  double worst_sparse = 0, qs[NQ];
  ttb_static_opts sparse;
  int pos, i, k, side;
  ttbi_spec(&s);
  ttb_static_defaults(&sparse);
  sparse.sparse_min = 1;
  s.H_m = H_m;
  ttbi_layout_of(m, &lay);
  ttbi_to_params(&s, m, p);
  in = instance_at(m, p);
    w = in ? in->w : NULL;
  for (pos = 0; pos <= 28; ++pos) {
    double x1 = 2.5 * pos, t = x1 / s.v, xk[4], sumP = 0, qmax = 0;
    for (k = 0; k < 4; ++k) xk[k] = ttbi_wheel_x(&s, k, t);
    memcpy(qs, q, sizeof q);
    CHECK_INT(ttb_static_solve(m, p, w, t, q, NULL, NULL, &err), TTB_OK);
    CHECK_INT(ttb_static_solve(m, p, w, t, qs, &sparse, NULL, &err), TTB_OK);
    memcpy(xs, q, sizeof q);
    CHECK_INT(m->rhs(t, xs, p, w, xdot), 0);
    CHECK_INT(m->outputs(t, xs, xdot, p, w, y), 0);
    for (k = 0; k < 4; ++k)
      for (side = 0; side < 2; ++side) sumP += contact_out(y, k, side);
    CHECK_NEAR(sumP, weight(&s), 1e-9 * weight(&s));

    ttbi_hand_assemble(&s, &lay, NQ, t, K, NULL, fg);
    CHECK_INT(paper_solve(NQ, K, fg), 0);
    for (i = 0; i < NQ; ++i) qmax = fmax(qmax, fabs(fg[i]));
    for (i = 0; i < NQ; ++i) {
      CHECK_NEAR(q[i], fg[i], 1e-9 * qmax);
      CHECK_NEAR(qs[i], fg[i], 1e-9 * qmax);
      worst_state = fmax(worst_state, fabs(q[i] - fg[i]) / qmax);
      worst_sparse = fmax(worst_sparse, fabs(qs[i] - fg[i]) / qmax);
    }

    for (side = 0; side < 2; ++side) {
      double P[4], wm = y[output_index(m, side == 0 ? "midspan_right" : "midspan_left")];
      double model4, scale;
      for (k = 0; k < 4; ++k) P[k] = contact_out(y, k, side);
      model4 = modal_static(&s, side, P, xk);
      scale = weight(&s) / 2 * pow(s.L, 3) / (48 * s.E_b * (side == 0 ? s.I_bR : s.I_bL));
      CHECK_NEAR(wm, model4, 1e-9 * scale);
      worst_modal = fmax(worst_modal, fabs(wm - model4) / scale);
      if (H_m == 0) {
        double cf = influence_line(&s, side, P, xk), bare4 = bare_series(&s, side, P, xk, 1, 4);
        double tail = bare_series(&s, side, P, xk, 5, 20000), track = model4 - bare4;
        /* the closed form is the bare beam's whole series */
        CHECK_NEAR(cf, bare4 + tail, 1e-9 * scale);
        CHECK(fabs(wm - cf) <= fabs(tail) + fabs(track) + 1e-9 * scale);
        worst_cf = fmax(worst_cf, fabs(wm - cf) / scale);
        worst_trunc = fmax(worst_trunc, fabs(tail) / scale);
        worst_track = fmax(worst_track, fabs(track) / scale);
      }
      if (pos == 14 && side == 0)
        printf("H_m %g, x_1 = %.1f m (train centred): midspan right %.6e m, modal static "
               "%.6e m\n", H_m, x1, wm, model4);
    }
  }
  printf("H_m %g crossing, 29 positions; largest differences relative to w_st: model vs modal "
         "static %.1e, state vs hand K q = f_g %.1e (of max |q|; K sparse: %.1e)\n", H_m,
         worst_modal, worst_state, worst_sparse);
  if (H_m == 0)
    printf("  model vs closed-form influence line %.2e, bounded by truncation (modes >= 5) "
           "%.2e + track layers %.2e\n", worst_cf, worst_trunc, worst_track);
  ttb_instance_free(in);
}

int main(void) {
  check_abutment();
  check_crossing(0);
  check_crossing(30);
  return test_report("paper_static");
}
