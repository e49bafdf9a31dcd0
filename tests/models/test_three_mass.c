/*
 * test_three_mass: the generated three-mass vehicle-on-beam model (paper
 * Section 4.1) against three independent references.
 *
 * 1. Equations written by hand from Newton's laws (not from the Lagrangian):
 *    body  Mv yv'' = -k e1 - k e2 - c (e1' + e2') - Mv g,
 *          Iv th'' = -(d/2) (k e1 + c e1') + (d/2) (k e2 + c e2'),
 *          e_j = yv +- (d/2) th - w_j,  w_j = sum_i phi_i(x_j) q_i (0 off the span);
 *    wheel j follows the beam: w_j'' = sum_i [phi_i q_i'' + 2 v phi_i' q_i' + v^2 phi_i'' q_i],
 *          and the beam pushes it up with R_j = Mw (w_j'' + g) - k e_j - c e_j';
 *    beam  mu q_i'' + EI (i pi/L)^4 q_i = -sum_j R_j phi_i(x_j),
 *    a linear system in q'' solved here by Gaussian elimination.
 * 2. The converged answer does not depend on the integrator: RK4 at 1e-3 s
 *    and 1e-4 s and adaptive Dormand–Prince agree; RK4 at the paper's 0.01 s is
 *    close to them; newmark and hht (implicit, second order) approach them
 *    as h^2, by 4 per halving of the step.
 * 3. As the body and wheel masses go to zero, the beam response per unit
 *    weight tends to that of two constant forces (Mv/2 + Mw) g, a closed
 *    modal solution (superposed one-force solutions, free vibration after the
 *    force leaves).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "simulate.h"
#include "test_util.h"
#include "three_mass.h"

static const ttb_model *m = &three_mass_model;
#define NMODE (three_mass_NQ - 2)

typedef struct vehicle {
  double L, EI, mu, Mv, Iv, Mw, k, c, d, v, g;
} vehicle;

static vehicle vehicle_of(const double *p) {
  vehicle s;
  s.L = p[param_index(m, "L")];
  s.EI = p[param_index(m, "E")] * p[param_index(m, "I")];
  s.mu = p[param_index(m, "mu")];
  s.Mv = p[param_index(m, "Mv")];
  s.Iv = p[param_index(m, "Iv")];
  s.Mw = p[param_index(m, "Mw")];
  s.k = p[param_index(m, "k")];
  s.c = p[param_index(m, "c")];
  s.d = p[param_index(m, "d")];
  s.v = p[param_index(m, "v")];
  s.g = p[param_index(m, "g")];
  return s;
}

/* phi_i and its first two x-derivatives at x, zero off the span. */
static void mode(const vehicle *s, int i, double x, double *phi, double *dphi, double *ddphi) {
  double a = (x >= 0 && x <= s->L) ? sqrt(2 / s->L) : 0, kk = i * M_PI / s->L;
  *phi = a * sin(kk * x);
  *dphi = a * kk * cos(kk * x);
  *ddphi = -a * kk * kk * sin(kk * x);
}

static void solve(int n, double A[][NMODE], double *b) {
  int c, r, k;
  for (c = 0; c < n; ++c) {
    int piv = c;
    for (r = c + 1; r < n; ++r)
      if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
    for (k = 0; k < n; ++k) {
      double tmp = A[c][k];
      A[c][k] = A[piv][k];
      A[piv][k] = tmp;
    }
    { double tmp = b[c]; b[c] = b[piv]; b[piv] = tmp; }
    for (r = c + 1; r < n; ++r) {
      double f = A[r][c] / A[c][c];
      for (k = c; k < n; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (r = n - 1; r >= 0; --r) {
    for (k = r + 1; k < n; ++k) b[r] -= A[r][k] * b[k];
    b[r] /= A[r][r];
  }
}

/* Newton's laws, state [yv, th, q_1..q_n, and their rates]. */
static void newton_rhs(const vehicle *s, double t, const double *x, double *xdot) {
  const int n = NMODE, nq = n + 2;
  const double *q = x + 2, *dq = x + nq + 2;
  double phi[2][NMODE], dphi[2][NMODE], ddphi[2][NMODE], e[2], de[2], known[2];
  double A[NMODE][NMODE], b[NMODE];
  int i, j, r;
  for (j = 0; j < 2; ++j) {
    double xj = s->v * t - j * s->d, w = 0, dw = 0, sign = j == 0 ? 1 : -1;
    known[j] = 0; /* w_j'' less its q'' part */
    for (i = 0; i < n; ++i) {
      mode(s, i + 1, xj, &phi[j][i], &dphi[j][i], &ddphi[j][i]);
      w += phi[j][i] * q[i];
      dw += phi[j][i] * dq[i] + s->v * dphi[j][i] * q[i];
      known[j] += 2 * s->v * dphi[j][i] * dq[i] + s->v * s->v * ddphi[j][i] * q[i];
    }
    e[j] = x[0] + sign * s->d / 2 * x[1] - w;
    de[j] = x[nq] + sign * s->d / 2 * x[nq + 1] - dw;
  }
  for (i = 0; i < n; ++i) {
    double kk = (i + 1) * M_PI / s->L;
    b[i] = -s->EI * pow(kk, 4) * q[i];
    for (r = 0; r < n; ++r) A[i][r] = i == r ? s->mu : 0;
    for (j = 0; j < 2; ++j) {
      /* -R_j phi_i with R_j = Mw (sum_r phi_r q_r'' + known_j + g) - k e_j - c e_j' */
      for (r = 0; r < n; ++r) A[i][r] += s->Mw * phi[j][i] * phi[j][r];
      b[i] -= phi[j][i] * (s->Mw * (known[j] + s->g) - s->k * e[j] - s->c * de[j]);
    }
  }
  solve(n, A, b);
  for (i = 0; i < nq; ++i) xdot[i] = x[nq + i];
  xdot[nq] = (-s->k * (e[0] + e[1]) - s->c * (de[0] + de[1]) - s->Mv * s->g) / s->Mv;
  xdot[nq + 1] = (-s->d / 2 * (s->k * e[0] + s->c * de[0]) + s->d / 2 * (s->k * e[1] + s->c * de[1])) / s->Iv;
  for (i = 0; i < n; ++i) xdot[nq + 2 + i] = b[i];
}

static void check_against_newton(void) {
  double p[32], x[2 * three_mass_NQ], gen[2 * three_mass_NQ], hand[2 * three_mass_NQ];
  ttb_instance *in;
  int trial, i;
  vehicle s;
  srand(7);
  for (i = 0; i < m->np; ++i) p[i] = m->param_defaults[i];
  p[param_index(m, "c")] = 2000; /* the damper terms too */
  s = vehicle_of(p);
  CHECK((in = instance_at(m, p)) != NULL);
  if (!in) return;
  for (trial = 0; trial < 50; ++trial) {
    double t = (trial % 10) * 0.7; /* both wheels on, one on, entering, leaving */
    for (i = 0; i < m->nx; ++i) x[i] = 0.01 * (2.0 * rand() / RAND_MAX - 1);
    CHECK_INT(m->rhs(t, x, p, in->w, gen), 0);
    newton_rhs(&s, t, x, hand);
    for (i = 0; i < m->nx; ++i) CHECK_NEAR(gen[i], hand[i], 1e-9 * (fabs(hand[i]) + 1e-3));
  }
  ttb_instance_free(in);
}

/* Body displacement history with a given method, sampled every 0.01 s. */
static history body_history(const char *method, double dt, const double *p) {
  ttb_integrate_opts o;
  history h;
  ttb_integrate_defaults(&o);
  o.method = ttb_stepper_find(method);
  o.dt = dt;
  o.rtol = 1e-11;
  o.atol = 1e-14;
  o.out_dt = 0.01;
  simulate(m, p, NULL, 6.5, &o, output_index(m, "body_disp"), &h);
  return h;
}

static double max_difference(const history *a, const history *b) {
  double d = 0;
  int i;
  if (a->n != b->n) return INFINITY;
  for (i = 0; i < a->n; ++i) d = fmax(d, fabs(a->y[i] - b->y[i]));
  return d;
}

static void check_integrators(void) {
  const double *p = m->param_defaults;
  history ref = body_history("dopri5", 0, p), fine = body_history("rk4", 1e-4, p),
          mid = body_history("rk4", 1e-3, p), paper = body_history("rk4", 0.01, p);
  double peak = history_max_abs(&ref);
  printf("three_mass body displacement: peak %.6e m; max difference to dopri5: rk4 1e-4 %.2e, "
         "1e-3 %.2e, 0.01 %.2e\n",
         peak, max_difference(&fine, &ref), max_difference(&mid, &ref), max_difference(&paper, &ref));
  CHECK(peak > 1e-3);
  CHECK_NEAR(max_difference(&fine, &ref), 0, 1e-9 * peak);
  CHECK_NEAR(max_difference(&mid, &ref), 0, 1e-7 * peak);
  CHECK_NEAR(max_difference(&paper, &ref), 0, 1e-4 * peak);
  history_free(&ref);
  history_free(&fine);
  history_free(&mid);
  history_free(&paper);
}

/* newmark and hht against dopri5 at tight tolerances: the difference falls
   as h^2 from 2e-3 to 2.5e-4 s. */
static void check_newmark(void) {
  const double *p = m->param_defaults;
  const char *method[2] = {"newmark", "hht"};
  history ref = body_history("dopri5", 0, p);
  double peak = history_max_abs(&ref);
  int k, i;
  for (k = 0; k < 2; k++) {
    double d[4], h = 2e-3;
    for (i = 0; i < 4; i++, h /= 2) {
      history a = body_history(method[k], h, p);
      d[i] = max_difference(&a, &ref);
      history_free(&a);
    }
    printf("three_mass body displacement, %s at dt 2e-3 .. 2.5e-4 s: max difference to dopri5 / "
           "peak %.3e %.3e %.3e %.3e (ratios %.3f %.3f %.3f)\n",
           method[k], d[0] / peak, d[1] / peak, d[2] / peak, d[3] / peak, d[0] / d[1],
           d[1] / d[2], d[2] / d[3]);
    for (i = 0; i < 3; i++) CHECK_BETWEEN(d[i] / d[i + 1], 3.5, 4.5);
    CHECK_NEAR(d[3], 0, 1e-4 * peak);
  }
  history_free(&ref);
}

/* Closed-form midspan deflection under two constant forces P at v t and v t - d. */
static double two_forces_midspan(const vehicle *s, double P, double t) {
  double w = 0;
  int i, j;
  for (i = 1; i <= NMODE; ++i) {
    double kk = i * M_PI / s->L, om = kk * kk * sqrt(s->EI / s->mu), Om = kk * s->v;
    double amp = -P / s->mu * sqrt(2 / s->L) / (om * om - Om * Om), q = 0;
    for (j = 0; j < 2; ++j) {
      double tau = t - j * s->d / s->v, tl = s->L / s->v;
      if (tau <= 0) continue;
      if (tau <= tl) {
        q += amp * (sin(Om * tau) - Om / om * sin(om * tau));
      } else {
        double qL = amp * (sin(Om * tl) - Om / om * sin(om * tl));
        double dqL = amp * (Om * cos(Om * tl) - Om * cos(om * tl));
        q += qL * cos(om * (tau - tl)) + dqL / om * sin(om * (tau - tl));
      }
    }
    w += sqrt(2 / s->L) * sin(i * M_PI / 2) * q;
  }
  return w;
}

/* max over the run of |midspan - closed form| / max |closed form|, masses scaled by eps */
static double moving_force_deviation(double eps) {
  double p[32], P, worst = 0, scale = 0;
  ttb_integrate_opts o;
  history h;
  vehicle s;
  int i;
  for (i = 0; i < m->np; ++i) p[i] = m->param_defaults[i];
  p[param_index(m, "Mv")] *= eps;
  p[param_index(m, "Iv")] *= eps;
  p[param_index(m, "Mw")] *= eps;
  s = vehicle_of(p);
  P = (s.Mv / 2 + s.Mw) * s.g;
  ttb_integrate_defaults(&o);
  o.rtol = 1e-10;
  o.atol = 1e-16;
  o.out_dt = 0.005;
  if (simulate(m, p, NULL, (s.L + s.d) / s.v, &o, output_index(m, "midspan"), &h)) return INFINITY;
  for (i = 0; i < h.n; ++i) {
    double exact = two_forces_midspan(&s, P, h.t[i]);
    worst = fmax(worst, fabs(h.y[i] - exact));
    scale = fmax(scale, fabs(exact));
  }
  history_free(&h);
  return worst / scale;
}

static void check_moving_force_limit(void) {
  double d1 = moving_force_deviation(1e-1), d2 = moving_force_deviation(1e-2),
         d3 = moving_force_deviation(1e-3);
  printf("three_mass -> moving forces: relative deviation %.2e (masses x 0.1), %.2e (x 0.01), "
         "%.2e (x 0.001)\n", d1, d2, d3);
  CHECK(d2 < 0.2 * d1);
  CHECK(d3 < 0.2 * d2);
  CHECK(d3 < 1e-3);
}

int main(void) {
  check_against_newton();
  check_integrators();
  check_newmark();
  check_moving_force_limit();
  return test_report("three_mass");
}
