/*
 * test_convergence: the finite-element track (ttb.fe_track) and the modal
 * approach track (ttb.approach_track) converge to the same limit
 * (convergence.lua: one rail line on the embankment, 24 m, rail pinned at
 * both ends, a force of 100 kN crossing from 6 m to 18 m at 30 m/s from its
 * static equilibrium; Newmark at 0.2 ms in both).
 *
 * Why the comparison is fair: both describe the same continuum, an
 * Euler-Bernoulli rail on pads, sleepers, ballast and subgrade given per
 * metre of line. The modal track smears the sleepers (its layers are per
 * length: a seat's value over l_s), the finite-element track has discrete
 * sleepers, pads and ballast masses at spacing l_s, each seat the per-metre
 * value times l_s; as l_s -> 0 they tend to the smeared layers. The
 * refinements: the modal track in 16, 32, 64, 128 sine modes per layer
 * (its truncation of a point load errs as n^-3, the bound of
 * tests/models/approach_static.sh), the finite-element track at l_s = 0.6,
 * 0.3, 0.15, 0.075 m (two rail elements a bay). The quantities: the
 * histories of the rail deflection at the line's middle and under the
 * moving force, as max-norm differences relative to the finest peak.
 *
 * Asserted: within each family the differences of successive levels
 * shrink, the modal ones at the observed order 2.5 to 3.5 (n^-3), the
 * finite-element ones at an order of at least 1.8 (the lumped mass's l^2;
 * the nearly static response shows about 4); and the two finest agree
 * within twice the sum of their estimated remaining errors, each the last
 * difference over (2^order - 1) (Richardson's estimate of the error of the
 * finer level). The limits are the same continuum: the sine modes force the
 * sleeper and ballast layers to zero at the line's far ends, but those
 * layers have no stiffness along the line, so that constraint acts on a
 * neighbourhood of the ends that vanishes as n grows; the time step is the
 * same in both. Measured: docs/substructures.md, "Convergence to the modal
 * approach track".
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_instance.h"
#include "ttb_names.h"
#include "ttb_recorder.h"
#include "ttb_registry.h"
#include "ttb_simulate.h"

#define LEVELS 4
#define NOUT 2
static const char *const outputs[NOUT] = {"rail_mid", "rail_under"};

typedef struct run {
  long n;
  double *y; /* n rows of NOUT */
} run;

/* Runs convergence.lua with --arg NAME=VALUE: the outputs every 1 ms. */
static int crossing(const char *name, int value, run *r) {
  ttb_model_arg a;
  ttb_model_handle h;
  ttb_instance *in = NULL;
  ttb_recorder rec;
  ttb_simulate_opts o;
  ttb_error err;
  int cols[NOUT], rc = -1;
  snprintf(a.name, sizeof a.name, "%s", name);
  snprintf(a.value, sizeof a.value, "%d", value);
  memset(r, 0, sizeof *r);
  if (ttb_model_open_args(TEST_DIR "/convergence.lua", &a, 1, NULL, &h, &err)) {
    fprintf(stderr, "test_convergence: %s\n", err.msg);
    return -1;
  }
  for (int k = 0; k < NOUT; k++) cols[k] = ttb_output_index(h.model, outputs[k]);
  if ((in = ttb_instance_new(h.model, &err)) && ttb_recorder_init(&rec, in, cols, NOUT, 512, &err) == 0) {
    ttb_simulate_defaults(&o);
    o.integ.method = ttb_newmark, o.integ.dt = 2e-4, o.integ.out_dt = 1e-3;
    if (ttb_simulate(in, &o, ttb_recorder_output, &rec, NULL, &err) == 0 &&
        (r->y = malloc(sizeof(double) * NOUT * (size_t)rec.rec.nrow))) {
      r->n = rec.rec.nrow;
      for (long i = 0; i < r->n; i++)
        for (int k = 0; k < NOUT; k++) r->y[NOUT * i + k] = TTB_HISTORY_AT(&rec.rec, i, k);
      rc = 0;
    }
    ttb_recorder_free(&rec);
  }
  if (rc) fprintf(stderr, "test_convergence: %s=%d: %s\n", name, value, err.msg);
  ttb_instance_free(in);
  ttb_model_close(&h);
  return rc;
}

static double peak(const run *r, int k) {
  double m = 0;
  for (long i = 0; i < r->n; i++) m = fmax(m, fabs(r->y[NOUT * i + k]));
  return m;
}

/* max_t |a - b| of output k relative to the peak of ref. */
static double difference(const run *a, const run *b, const run *ref, int k) {
  double d = 0;
  long n = a->n < b->n ? a->n : b->n;
  if (a->n != b->n) return INFINITY;
  for (long i = 0; i < n; i++) d = fmax(d, fabs(a->y[NOUT * i + k] - b->y[NOUT * i + k]));
  return d / peak(ref, k);
}

/* Prints a family's peaks and differences, checks that they shrink at an
   order in [lo, hi], and returns the finer level's estimated error. */
static double family(const char *what, const char *arg, const int *level, const run *r, int k,
                     double lo, double hi) {
  double d[LEVELS - 1], order = NAN;
  for (int j = 0; j < LEVELS; j++) {
    printf("  %s %s=%-3d peak %s %.6f mm", what, arg, level[j], outputs[k], 1e3 * peak(&r[j], k));
    if (j > 0) {
      d[j - 1] = difference(&r[j - 1], &r[j], &r[LEVELS - 1], k);
      printf(", from the level before %.3e", d[j - 1]);
      if (j > 1) {
        order = log2(d[j - 2] / d[j - 1]);
        printf(" (order %.2f)", order);
        CHECK_BETWEEN(order, lo, hi);
      }
    }
    printf("\n");
  }
  return d[LEVELS - 2] / (pow(2, order) - 1);
}

int main(void) {
  const int modes[LEVELS] = {16, 32, 64, 128}, fe[LEVELS] = {1, 2, 4, 8};
  run m[LEVELS], f[LEVELS];
  int ok = 1;
  for (int j = 0; j < LEVELS; j++) {
    ok &= crossing("MODES", modes[j], &m[j]) == 0;
    ok &= crossing("FE", fe[j], &f[j]) == 0;
  }
  CHECK(ok);
  if (ok)
    for (int k = 0; k < NOUT; k++) {
      printf("%s (differences: max over the crossing, of the finest peak):\n", outputs[k]);
      double em = family("modal", "MODES", modes, m, k, 2.5, 3.5);
      double ef = family("finite-element", "FE", fe, f, k, 1.8, 6.0);
      double between = difference(&m[LEVELS - 1], &f[LEVELS - 1], &f[LEVELS - 1], k);
      printf("  MODES=%d against FE=%d: %.3e; estimated remaining errors %.2e (modal) + %.2e (fe)\n",
             modes[LEVELS - 1], fe[LEVELS - 1], between, em, ef);
      CHECK(between <= 2 * (em + ef));
    }
  for (int j = 0; j < LEVELS; j++) free(m[j].y), free(f[j].y);
  return test_report("test_convergence");
}
