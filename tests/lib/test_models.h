/*
 * test_models.h: hand-written model descriptors with known answers.
 *
 * test_osc: damped, harmonically forced oscillator
 *     x'' + 2 zeta omega x' + omega^2 x = F0 cos(Omega t),
 *   closed form in test_osc_exact; outputs x, x_rel (relative), a = x''.
 * test_chain: two masses hanging in a chain (y up), ground -k1,k3- m1 -k2- m2,
 *     V = k1 y1^2/2 + k3 y1^4/4 + k2 (y2 - y1)^2/2 + g (m1 y1 + m2 y2),
 *   dashpots c from ground on each mass; with the defaults the equilibrium is
 *   y1 = -0.1 m (k1 y1 + k3 y1^3 = -g (m1 + m2)), y2 = y1 - g m2 / k2 = -0.2 m.
 *   Mass m_k <= 0 makes precompute and rhs return 1 + k. No duration.
 * test_tan: q'' = 2 q q', q(0) = 0, q'(0) = 1: q = tan t, singular at pi/2.
 * test_pivot: free motion with state-dependent mass M(q) = 1 - q^2: rhs
 *   returns 1 (coordinate "swing") once |q| >= 1.
 */
#ifndef TEST_MODELS_H
#define TEST_MODELS_H

#include "ttb_instance.h"
#include "ttb_model.h"

#define TEST_PI 3.14159265358979323846

enum { OSC_OMEGA, OSC_ZETA, OSC_F0, OSC_OMEGA_F, OSC_T };
enum { CHAIN_M1, CHAIN_M2, CHAIN_K1, CHAIN_K2, CHAIN_K3, CHAIN_C, CHAIN_G };

extern const ttb_model test_osc_model;
extern const ttb_model test_chain_model;
extern const ttb_model test_tan_model;
extern const ttb_model test_pivot_model;

/* An updated instance of m at parameters p (NULL: the defaults); exits the
   test when it cannot be made. Free with ttb_instance_free. */
ttb_instance *test_instance(const ttb_model *m, const double *p);

/* x(t), v(t) of test_osc for parameters p (zeta < 1) from x(0) = x0, v(0) = v0. */
void test_osc_exact(const double *p, double x0, double v0, double t, double *x, double *v);

#endif
