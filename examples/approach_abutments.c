/*
 * approach_abutments: the contact force of the leading right wheel where it
 * runs onto and off the bridge, on the paper's track (rails pinned at the
 * abutments, rigid ground beyond: ttbi_unilateral) and on rails that run on
 * over the embankment (models/ttbi_approach.lua: rail, sleeper and ballast
 * layers in MODES sine modes of a line from -L_a to L + L_a, the ballast on
 * the subgrade k_g over the approaches and on the bridge beams over the
 * span), both with the nonlinear unilateral Hertz contact, at v_cr = 72.32
 * m/s (docs/bridges.md "Approach track").
 *
 *   P_1R(t) = C_H max(delta, 0)^(3/2),  x_1(t) = x_0 + v t (x_0 = 0 on the
 *   paper's track, -8 m with the approach: the rear wheelsets then start on
 *   the rigid ground beyond the line when L_a < 28 m),
 * its least and largest values while x_1 is in the entry window [-2, 8] m
 * and the exit window [L - 2, L + 8] m, and the time the wheel is in the air
 * (P_1R = 0) over the run. Classical RK4 at dt = 1e-4 s from the static
 * equilibrium. Convergence: L_a = 10, 20, 30, 40 m at 24 modes, and 8, 16, 24
 * modes at L_a = 30 m (the model file's argument MODES, each value generated
 * and cached by ttb's registry). The line's modes are sines over L_t = L + 2 L_a, so the
 * shortest rail wavelength is 2 L_t / MODES: 9.2 m at 24 modes over 110 m,
 * against the 5.4 m of the rail's own deflection bowl on its foundation
 * (beta = 1.153 1/m, tests/models/approach_static.sh). The modes affordable
 * here do not resolve that bowl: the table shows how far the abutment
 * transient has converged, not a converged value.
 *
 * Usage: approach_abutments [output directory [model file]]
 *   (default out/approach_abutments, models/ttbi_approach.lua); writes
 *   approach_abutments.csv and prints the table.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study.h"
#include "ttb_fs.h"
#include "ttb_registry.h"
#include "ttb_shipped.h"

#ifndef APPROACH_LUA
#define APPROACH_LUA "models/ttbi_approach.lua"
#endif

#define V_CR 72.32
#define DT 1e-4
#define NCASE 7

typedef struct result {
  double entry_min, entry_max, exit_min, exit_max, airborne;
} result;

typedef struct config {
  int approach, modes;
  double L_a;
} config;

static const config cases[NCASE] = {
    {0, 4, 0},    {1, 24, 10}, {1, 24, 20}, {1, 24, 30}, {1, 24, 40}, {1, 8, 30}, {1, 16, 30},
};

/* Opens the approach model file with its argument MODES set to modes (ttb_registry.h:
   generated and cached once per value). */
static int open_approach(const char *file, int modes, ttb_model_handle *h, ttb_error *err) {
  ttb_model_arg arg;
  char text[64];
  snprintf(text, sizeof text, "MODES=%d", modes);
  if (ttb_model_arg_parse(text, &arg, err)) return TTB_EINVAL;
  return ttb_model_open_args(file, &arg, 1, ttb_shipped_models, h, err);
}

/* One crossing of m at v_cr with L_a (approach models); its result. */
static int crossing(const ttb_model *m, int approach, double L_a, result *res, ttb_error *err) {
  const char *names[2] = {"v", "L_a"};
  const double values[2] = {V_CR, L_a};
  ttb_instance *in = study_instance(m, names, values, approach ? 2 : 1, 1, err);
  ttb_recorder r;
  int cols[2], rc;
  long i;
  double L = 0;
  if (!in) return TTB_EINVAL;
  for (i = 0; i < m->np; i++)
    if (strcmp(m->param_names[i], "L") == 0) L = in->p[i];
  if ((cols[0] = study_output(m, "P1R", err)) < 0 || (cols[1] = study_output(m, "x1_over_L", err)) < 0) {
    ttb_instance_free(in);
    return TTB_EINVAL;
  }
  rc = study_crossing(in, DT, cols, 2, &r, err);
  if (rc == 0) {
    res->entry_min = res->exit_min = INFINITY;
    res->entry_max = res->exit_max = -INFINITY;
    res->airborne = 0;
    for (i = 0; i < r.rec.nrow; i++) {
      const double *row = r.rec.data + i * (1 + r.rec.ncol), P = row[1], x = row[2] * L;
      if (x >= -2 && x <= 8) res->entry_min = fmin(res->entry_min, P), res->entry_max = fmax(res->entry_max, P);
      if (x >= L - 2 && x <= L + 8) res->exit_min = fmin(res->exit_min, P), res->exit_max = fmax(res->exit_max, P);
      if (P <= 0 && i > 0) res->airborne += row[0] - row[-(1 + r.rec.ncol)];
    }
    ttb_recorder_free(&r);
  }
  ttb_instance_free(in);
  return rc;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "out/approach_abutments";
  const char *file = argc > 2 ? argv[2] : APPROACH_LUA;
  result res[NCASE];
  ttb_error err;
  ttb_atomic a;
  char csv[4200];
  int c, rc = ttb_mkdirs(dir, &err);
  for (c = 0; c < NCASE && rc == 0; c++) {
    ttb_model_handle h;
    if ((rc = cases[c].approach ? open_approach(file, cases[c].modes, &h, &err)
                                : ttb_model_open("ttbi_unilateral", ttb_shipped_models, &h, &err)))
      break;
    rc = crossing(h.model, cases[c].approach, cases[c].L_a, &res[c], &err);
    ttb_model_close(&h);
  }
  if (rc) {
    fprintf(stderr, "approach_abutments: %s\n", err.msg);
    return 1;
  }
  snprintf(csv, sizeof csv, "%s/approach_abutments.csv", dir);
  if ((rc = ttb_atomic_open(&a, csv, &err)) == 0) {
    fprintf(a.fp, "track,L_a [m],modes,entry min [kN],entry max [kN],exit min [kN],exit max [kN],"
            "airborne [ms]\n");
    for (c = 0; c < NCASE; c++)
      fprintf(a.fp, "%s,%g,%d,%.6g,%.6g,%.6g,%.6g,%.6g\n", cases[c].approach ? "approach" : "paper",
              cases[c].L_a, cases[c].modes, res[c].entry_min / 1e3, res[c].entry_max / 1e3,
              res[c].exit_min / 1e3, res[c].exit_max / 1e3, res[c].airborne * 1e3);
    rc = ttb_atomic_commit(&a, &err);
  }
  if (rc) {
    fprintf(stderr, "approach_abutments: %s\n", err.msg);
    return 1;
  }
  printf("leading right wheel's contact force P_1R at v_cr = %g m/s (static 78.5 kN), "
         "unilateral Hertz contact\n", V_CR);
  printf("%-9s %5s %5s | %9s %9s | %9s %9s | %9s\n", "track", "L_a", "modes", "entry min",
         "entry max", "exit min", "exit max", "airborne");
  printf("%-9s %5s %5s | %9s %9s | %9s %9s | %9s\n", "", "[m]", "", "[kN]", "[kN]", "[kN]", "[kN]",
         "[ms]");
  for (c = 0; c < NCASE; c++)
    printf("%-9s %5g %5d | %9.1f %9.1f | %9.1f %9.1f | %9.2f\n",
           cases[c].approach ? "approach" : "paper", cases[c].L_a, cases[c].modes,
           res[c].entry_min / 1e3, res[c].entry_max / 1e3, res[c].exit_min / 1e3,
           res[c].exit_max / 1e3, res[c].airborne * 1e3);
  printf("wrote %s\n", csv);
  return 0;
}
