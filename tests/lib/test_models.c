/* test_models.c: the hand-written test models (see test_models.h). Compiled
   with -DTEST_OSC_SYMBOL=<name>_model -DTEST_OSC_NAME='"<name>"'
   [-DTEST_OSC_ABI=n] [-DTEST_OSC_HASH='"<key>"'] by fake_ttbgen.sh to stand in for a generated shared
   object. */
#include "test_models.h"

#include <math.h>
#include <stddef.h>

#ifndef TEST_OSC_SYMBOL
#define TEST_OSC_SYMBOL test_osc_model
#endif
#ifndef TEST_OSC_NAME
#define TEST_OSC_NAME "test_osc"
#endif
#ifndef TEST_OSC_HASH
#define TEST_OSC_HASH "0"
#endif
#ifndef TEST_OSC_ABI
#define TEST_OSC_ABI TTB_MODEL_ABI
#endif

static const int col1[] = {0, 1}, row1[] = {0};
static const int col2[] = {0, 2, 4}, row2[] = {0, 1, 0, 1};
static const ttb_sparsity dense1 = {1, 1, col1, row1};
static const ttb_sparsity dense2 = {2, 2, col2, row2};
static const int no_fit[] = {0};

/* ---- test_osc ---- */
static const char *const osc_coords[] = {"x"};
static const char *const osc_coord_units[] = {"m"};
static const char *const osc_pnames[] = {"omega", "zeta", "F0", "Omega", "T"};
static const char *const osc_punits[] = {"rad/s", "-", "m/s^2", "rad/s", "s"};
static const char *const osc_pdescr[] = {"natural circular frequency", "damping ratio",
                                         "force amplitude per unit mass",
                                         "forcing circular frequency", "duration"};
static const double osc_defaults[] = {2.0 * TEST_PI, 0.05, 1.0, 3.0, 5.0};
static const char *const osc_ynames[] = {"x", "x_rel", "a"};
static const char *const osc_yunits[] = {"m", "m", "m/s^2"};
static const int osc_relative[] = {0, 1, 0};

static int osc_duration(const double *p, double *t_end) {
  *t_end = p[OSC_T];
  return 0;
}

static int osc_precompute(const double *p, double *w) {
  w[0] = p[OSC_OMEGA] * p[OSC_OMEGA];
  w[1] = 2.0 * p[OSC_ZETA] * p[OSC_OMEGA];
  return 0;
}

static int osc_rhs(double t, const double *x, const double *p, const double *w, double *xdot) {
  xdot[0] = x[1];
  xdot[1] = p[OSC_F0] * cos(p[OSC_OMEGA_F] * t) - w[1] * x[1] - w[0] * x[0];
  return 0;
}

static int osc_jac_x(double t, const double *x, const double *p, const double *w, double *xdot,
                     double *jac) {
  if (xdot) osc_rhs(t, x, p, w, xdot);
  jac[0] = 0.0, jac[1] = -w[0], jac[2] = 1.0, jac[3] = -w[1];
  return 0;
}

static int osc_outputs(double t, const double *x, const double *xdot, const double *p,
                       const double *w, double *y) {
  (void)t, (void)p, (void)w;
  y[0] = y[1] = x[0];
  y[2] = xdot[1];
  return 0;
}

static int osc_static(double t, const double *q, const double *p, const double *w, double *g,
                      double *K) {
  if (g) g[0] = w[0] * q[0] - p[OSC_F0] * cos(p[OSC_OMEGA_F] * t);
  if (K) K[0] = w[0];
  return 0;
}

void test_osc_exact(const double *p, double x0, double v0, double t, double *x, double *v) {
  double w = p[OSC_OMEGA], z = p[OSC_ZETA], W = p[OSC_OMEGA_F], F = p[OSC_F0];
  double D = (w * w - W * W) * (w * w - W * W) + 4.0 * z * z * w * w * W * W;
  double A = F * (w * w - W * W) / D, B = F * 2.0 * z * w * W / D;
  double wd = w * sqrt(1.0 - z * z), c1 = x0 - A, c2 = (v0 - B * W + z * w * c1) / wd;
  double e = exp(-z * w * t), c = cos(wd * t), s = sin(wd * t);
  *x = e * (c1 * c + c2 * s) + A * cos(W * t) + B * sin(W * t);
  *v = e * (-z * w * (c1 * c + c2 * s) + wd * (-c1 * s + c2 * c)) - A * W * sin(W * t) +
       B * W * cos(W * t);
}

const ttb_model TEST_OSC_SYMBOL = {
    .abi = TEST_OSC_ABI, .name = TEST_OSC_NAME, .source = "tests/runtime/test_models.c", .hash = TEST_OSC_HASH,
    .nq = 1, .nx = 2, .np = 5, .nfit = 0, .ny = 3, .nwork = 2, .mass_kind = TTB_MASS_CONSTANT,
    .coord_names = osc_coords, .coord_units = osc_coord_units, .param_names = osc_pnames,
    .param_units = osc_punits, .param_descr = osc_pdescr, .param_defaults = osc_defaults,
    .fit_params = no_fit, .output_names = osc_ynames, .output_units = osc_yunits,
    .output_relative = osc_relative, .jac_x_sparsity = &dense2, .stiff_sparsity = &dense1,
    .duration = osc_duration, .precompute = osc_precompute, .rhs = osc_rhs, .jac_x = osc_jac_x,
    .outputs = osc_outputs, .static_residual = osc_static};

/* ---- test_chain ---- */
static const char *const chain_coords[] = {"y_upper", "y_lower"};
static const char *const chain_coord_units[] = {"m", "m"};
static const char *const chain_pnames[] = {"m1", "m2", "k1", "k2", "k3", "c", "g"};
static const char *const chain_punits[] = {"kg", "kg", "N/m", "N/m", "N/m^3", "N s/m", "m/s^2"};
static const char *const chain_pdescr[] = {"upper mass", "lower mass", "upper spring",
                                           "lower spring", "upper spring, cubic term",
                                           "dashpots to ground", "gravity"};
static const double chain_defaults[] = {12.0, 8.0, 1000.0, 800.0, 1e5, 5.0, 10.0};

static int chain_precompute(const double *p, double *w) {
  (void)w;
  if (!(p[CHAIN_M1] > 0.0)) return 1;
  if (!(p[CHAIN_M2] > 0.0)) return 2;
  return 0;
}

static int chain_static(double t, const double *q, const double *p, const double *w, double *g,
                        double *K) {
  double k1 = p[CHAIN_K1], k2 = p[CHAIN_K2], k3 = p[CHAIN_K3];
  (void)t, (void)w;
  if (g) {
    g[0] = k1 * q[0] + k3 * q[0] * q[0] * q[0] - k2 * (q[1] - q[0]) + p[CHAIN_M1] * p[CHAIN_G];
    g[1] = k2 * (q[1] - q[0]) + p[CHAIN_M2] * p[CHAIN_G];
  }
  if (K) {
    K[0] = k1 + 3.0 * k3 * q[0] * q[0] + k2, K[1] = -k2;
    K[2] = -k2, K[3] = k2;
  }
  return 0;
}

static int chain_rhs(double t, const double *x, const double *p, const double *w, double *xdot) {
  double g[2];
  int rc = chain_precompute(p, NULL);
  if (rc) return rc;
  chain_static(t, x, p, w, g, 0);
  xdot[0] = x[2];
  xdot[1] = x[3];
  xdot[2] = (-g[0] - p[CHAIN_C] * x[2]) / p[CHAIN_M1];
  xdot[3] = (-g[1] - p[CHAIN_C] * x[3]) / p[CHAIN_M2];
  return 0;
}

static int chain_outputs(double t, const double *x, const double *xdot, const double *p,
                         const double *w, double *y) {
  (void)t, (void)xdot, (void)p, (void)w;
  y[0] = x[0];
  y[1] = x[1];
  return 0;
}

static const int chain_relative[] = {0, 0};
const ttb_model test_chain_model = {
    .abi = TTB_MODEL_ABI, .name = "test_chain", .source = "tests/runtime/test_models.c",
    .hash = "0", .nq = 2, .nx = 4, .np = 7, .ny = 2, .mass_kind = TTB_MASS_CONSTANT,
    .coord_names = chain_coords, .coord_units = chain_coord_units, .param_names = chain_pnames,
    .param_units = chain_punits, .param_descr = chain_pdescr, .param_defaults = chain_defaults,
    .fit_params = no_fit, .output_names = chain_coords, .output_units = chain_coord_units,
    .output_relative = chain_relative, .stiff_sparsity = &dense2, .precompute = chain_precompute,
    .rhs = chain_rhs, .outputs = chain_outputs, .static_residual = chain_static};

/* ---- test_tan and test_pivot: one coordinate, no parameters ---- */
static const char *const tan_coords[] = {"tanq"};
static const char *const pivot_coords[] = {"swing"};
static const char *const one_unit[] = {"m"};
static const int one_relative[] = {0};

static int no_precompute(const double *p, double *w) {
  (void)p, (void)w;
  return 0;
}

static int q_output(double t, const double *x, const double *xdot, const double *p,
                    const double *w, double *y) {
  (void)t, (void)xdot, (void)p, (void)w;
  y[0] = x[0];
  return 0;
}

static int tan_rhs(double t, const double *x, const double *p, const double *w, double *xdot) {
  (void)t, (void)p, (void)w;
  xdot[0] = x[1];
  xdot[1] = 2.0 * x[0] * x[1];
  return 0;
}

static int pivot_rhs(double t, const double *x, const double *p, const double *w,
                     double *xdot) {
  (void)t, (void)p, (void)w;
  if (!(1.0 - x[0] * x[0] > 0.0)) return 1;
  xdot[0] = x[1];
  xdot[1] = 0.0; /* no force: q'' = 0 / M(q) */
  return 0;
}

const ttb_model test_tan_model = {
    .abi = TTB_MODEL_ABI, .name = "test_tan", .source = "tests/runtime/test_models.c",
    .hash = "0", .nq = 1, .nx = 2, .ny = 1, .mass_kind = TTB_MASS_CONSTANT,
    .coord_names = tan_coords, .coord_units = one_unit, .fit_params = no_fit,
    .output_names = tan_coords, .output_units = one_unit, .output_relative = one_relative,
    .precompute = no_precompute, .rhs = tan_rhs, .outputs = q_output};

const ttb_model test_pivot_model = {
    .abi = TTB_MODEL_ABI, .name = "test_pivot", .source = "tests/runtime/test_models.c",
    .hash = "0", .nq = 1, .nx = 2, .ny = 1, .mass_kind = TTB_MASS_STATE,
    .coord_names = pivot_coords, .coord_units = one_unit, .fit_params = no_fit,
    .output_names = pivot_coords, .output_units = one_unit, .output_relative = one_relative,
    .precompute = no_precompute, .rhs = pivot_rhs, .outputs = q_output};
