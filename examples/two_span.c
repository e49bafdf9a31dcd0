/*
 * two_span: the paper's train crossing a continuous bridge of two equal
 * spans at v = 72.32 m/s (the paper's v_cr of its 50 m span), on rails that
 * run on over the embankment, unilateral Hertz contact (models/ttbi_modal.lua,
 * docs/bridges.md).
 *
 * The deck: one beam under both rails, pinned at x = 0, 25 and 50 m, the
 * paper's two girders together, EI = E_b (I_bR + I_bL) = 7.73e10 N m^2 and
 * mu = 2 mu_b = 36000 kg/m; its 8 lowest modes by finite elements (50
 * Hermite elements per span, ttb_fe_beam.h: what `ttb bridge-modes --spans
 * 25,25 --EI 7.73e10 --mu 36000` computes), 2 % damping in every mode,
 * written as the mode files (modes.csv, shapes.csv) and read back as
 * ttb run --modes does. Mode 1 is each span's own first sine mode, the two
 * in opposite phase, at the 25 m span's frequency; mode 2 the in-phase one,
 * each span then behaving as pinned-fixed, at 1.5622 times it
 * (tan beta L = tanh beta L).
 * The run: classical RK4 at dt = 1e-4 s from the static equilibrium with the
 * front wheelset 8 m before the bridge, until the rear one is 5 m past it.
 *
 * Usage: two_span [output directory [model file]]
 *   (default out/two_span, models/ttbi_modal.lua); writes modes.csv,
 *   shapes.csv, two_span.csv (the table), two_span.png (car-body
 *   acceleration, the leading right wheel's contact force and the deck's
 *   deflection in the middle of each span, over time) and prints the table.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study.h"
#include "ttb_bridge_modes.h"
#include "ttb_fe_beam.h"
#include "ttb_fs.h"
#include "ttb_plot.h"
#include "ttb_registry.h"
#include "ttb_shipped.h"

#ifndef MODAL_LUA
#define MODAL_LUA "models/ttbi_modal.lua"
#endif

#define V 72.32
#define DT 1e-4
#define NMODE 8
#define NCOL 4

static const char *const lines[2] = {"R", "L"};

static double shape(const void *ctx, int line, int mode, double x) {
  (void)line; /* one deck under both rails */
  return ttb_fe_shape((const ttb_fe_modes *)ctx, mode, x);
}

/* The deck's modes as mode files in dir. */
static int write_modes(const char *dir, ttb_fe_modes *md, char *modes, char *shapes, size_t size,
                       ttb_error *err) {
  static const double span[2] = {25, 25};
  static const ttb_support pinned[3] = {{TTB_PINNED, 0, 0}, {TTB_PINNED, 0, 0}, {TTB_PINNED, 0, 0}};
  static const ttb_fe_beam deck = {2, span, pinned, 2.1e11 * (0.1774 + 0.1906), 36000, 50};
  static double zeta[NMODE], x[801];
  int j, rc;
  if ((rc = ttb_fe_beam_modes(&deck, NMODE, md, err))) return rc;
  for (j = 0; j < NMODE; j++) zeta[j] = 0.02;
  for (j = 0; j < 801; j++) x[j] = 50.0 * j / 800;
  {
    ttb_bridge_modal_data d = {NMODE, md->f, md->m, zeta, 2, lines, shape, md};
    snprintf(modes, size, "%s/modes.csv", dir);
    snprintf(shapes, size, "%s/shapes.csv", dir);
    return ttb_bridge_modes_write(modes, shapes, &d, x, 801,
                                  "two_span: two 25 m spans, pinned, EI 7.73e10 N m^2, "
                                  "mu 36000 kg/m, 50 elements per span", err);
  }
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "out/two_span";
  const char *file = argc > 2 ? argv[2] : MODAL_LUA;
  static const char *const outputs[NCOL] = {"car_acc", "P1R", "midspan_right", "deck_37_5"};
  char modes[4200], shapes[4200], path[4200];
  ttb_fe_modes md;
  ttb_model_handle h;
  ttb_instance *in = NULL;
  ttb_recorder r;
  ttb_error err;
  ttb_atomic a;
  int cols[NCOL], j, rc;
  double peak[NCOL] = {0}, P_min = INFINITY;
  long i;
  if ((rc = ttb_mkdirs(dir, &err)) || (rc = write_modes(dir, &md, modes, shapes, sizeof modes, &err)))
    goto fail;
  if ((rc = ttb_model_open(file, ttb_shipped_models, &h, &err))) goto fail;
  for (j = 0; j < NCOL; j++)
    if ((cols[j] = study_output(h.model, outputs[j], &err)) < 0) rc = -1;
  if (rc || !(in = ttb_instance_new(h.model, &err)) || (rc = ttb_instance_set(in, "v", V, &err)) ||
      (rc = ttb_instance_attach_modes(in, "bridge", modes, shapes, &err)) ||
      (rc = study_crossing(in, DT, cols, NCOL, &r, &err)))
    goto close;
  for (i = 0; i < r.rec.nrow; i++) {
    const double *row = r.rec.data + i * (1 + r.rec.ncol);
    for (j = 0; j < NCOL; j++) peak[j] = fmax(peak[j], fabs(row[1 + j]));
    P_min = fmin(P_min, row[2]);
  }
  snprintf(path, sizeof path, "%s/two_span.png", dir);
  rc = ttb_plot(path, &r.rec, NULL, 0, "two_span", &err);
  if (rc == TTB_ENOGNUPLOT) fprintf(stderr, "warning: %s\n", err.msg), rc = 0;
  snprintf(path, sizeof path, "%s/two_span.csv", dir);
  if (!rc && (rc = ttb_atomic_open(&a, path, &err)) == 0) {
    fprintf(a.fp, "quantity,value,unit\n");
    for (j = 0; j < 4; j++) fprintf(a.fp, "f%d,%.6g,Hz\n", j + 1, md.f[j]);
    fprintf(a.fp, "f2/f1,%.6g,1\ncar_acc peak,%.6g,m/s^2\nP1R min,%.6g,kN\nP1R max,%.6g,kN\n"
            "deck at 12.5 m peak,%.6g,mm\ndeck at 37.5 m peak,%.6g,mm\n", md.f[1] / md.f[0],
            peak[0], P_min / 1e3, peak[1] / 1e3, peak[2] * 1e3, peak[3] * 1e3);
    rc = ttb_atomic_commit(&a, &err);
  }
  ttb_recorder_free(&r);
  if (!rc) {
    printf("two-span deck (2 x 25 m, pinned): f1..f4 = %.4g, %.4g, %.4g, %.4g Hz, f2/f1 = %.4f\n",
           md.f[0], md.f[1], md.f[2], md.f[3], md.f[1] / md.f[0]);
    printf("the paper's train at %g m/s, approach track, unilateral contact:\n", V);
    printf("  car-body acceleration peak %.3f m/s^2\n  leading right wheel P1R %.1f to %.1f kN\n"
           "  deck deflection peak: %.3f mm at 12.5 m, %.3f mm at 37.5 m\n", peak[0],
           P_min / 1e3, peak[1] / 1e3, peak[2] * 1e3, peak[3] * 1e3);
    printf("wrote %s/two_span.csv, %s/two_span.png, %s, %s\n", dir, dir, modes, shapes);
  }
close:
  ttb_instance_free(in);
  ttb_model_close(&h);
fail:
  ttb_fe_modes_free(&md);
  if (rc) {
    fprintf(stderr, "two_span: %s\n", err.msg);
    return 1;
  }
  return 0;
}
