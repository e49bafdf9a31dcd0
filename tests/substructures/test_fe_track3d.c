/*
 * test_fe_track3d: a 3D track of finite elements (fe.track3d, substructure
 * kind "track2") through the generator: fe_track3d.lua against the same
 * substructure built here through ttb_substructure.h with the model's
 * values set by hand. At a random state the generated model's
 * accelerations equal ttb_sub_accel's under the two loads spread on the
 * rails (every property, I_s and the dampers among them, in its place; the
 * layout's b_r, b_b); at the model's static equilibrium ttb_sub_static's
 * residual vanishes; its outputs are ttb_sub_field on lines 2 (deck 1
 * right), 3 (deck 1 left) and 1 (the left rail).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_instance.h"
#include "ttb_registry.h"
#include "ttb_substructure.h"

static ttb_sub *by_hand(ttb_sub_props *pr) {
  ttb_sub_spec s;
  ttb_error err;
  memset(&s, 0, sizeof s);
  s.kind = TTB_SUB_TRACK2, s.x_a = 0, s.x_b = 12, s.l_s = 0.6, s.sleeper_offset = 0.3;
  s.rail_per_bay = 2, s.ends = TTB_END_PINNED, s.b_r = 0.75, s.b_b = 0.9, s.ndeck = 1;
  s.deck[0] = (ttb_sub_deck){3, 9, 0, {0}, TTB_DECK_BED};
  memset(pr, 0, sizeof *pr);
  pr->g = 9.81, pr->EI = 6.4e6, pr->mu = 60, pr->a = 0.5, pr->b = 2e-5;
  pr->k_p = 1.2e8, pr->c_p = 5e4, pr->m_s = 250, pr->I_s = 140, pr->k_b = 2.4e8, pr->c_b = 6e4;
  pr->m_b = 480, pr->k_f = 6.5e7, pr->c_f = 3e4, pr->k_w = 7.8e7, pr->c_w = 8e4;
  pr->deck[0] = (ttb_sub_deck_props){2e9, 6000, 0.3, 1e-3, 1e9, 1e5};
  pr->deck[1] = (ttb_sub_deck_props){3e9, 6000, 0.2, 2e-3, 9e8, 1e5};
  ttb_sub *sub = ttb_sub_new(&s, &err);
  if (!sub) fprintf(stderr, "test_fe_track3d: %s\n", err.msg);
  return sub;
}

static double lcg(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return (*state >> 8) / 16777216.0;
}

int main(void) {
  ttb_model_handle h;
  ttb_error err;
  ttb_sub_props pr;
  ttb_sub *sub = by_hand(&pr);
  ttb_instance *in = NULL;
  CHECK(sub != NULL);
  if (!sub) return test_report("test_fe_track3d");
  if (ttb_model_open_args(TEST_DIR "/fe_track3d.lua", NULL, 0, NULL, &h, &err)) {
    fprintf(stderr, "test_fe_track3d: %s\n", err.msg);
    CHECK(0);
    return test_report("test_fe_track3d");
  }
  in = ttb_instance_new(h.model, &err);
  CHECK(in != NULL);
  if (in) CHECK_INT(ttb_instance_update(in, &err), 0);
  const int n = ttb_sub_ndof(sub);
  CHECK_INT(h.model->nx, 2 * n);
  if (in && h.model->nx == 2 * n) {
    double *w = malloc(sizeof *w * (size_t)ttb_sub_nwork(sub));
    double *x = malloc(sizeof *x * 2 * (size_t)n), *xdot = malloc(sizeof *xdot * 2 * (size_t)n);
    double *r = calloc((size_t)n, sizeof *r), *udd = malloc(sizeof *udd * (size_t)n);
    double *g = malloc(sizeof *g * (size_t)n), y[4], worst = 0, amax = 0, gmax = 0, fmax_ = 0;
    unsigned seed = 3;
    ttb_system sys = ttb_instance_system(in);
    CHECK_INT(ttb_sub_assemble(sub, &pr, w), 0);
    ttb_sub_spread(sub, 0, 0, 5.1, -8e4, r);
    ttb_sub_spread(sub, 1, 0, 6.45, -5e4, r);
    /* the accelerations at a random state */
    for (int i = 0; i < 2 * n; i++) x[i] = (i < n ? 1e-3 : 1e-2) * (lcg(&seed) - 0.5);
    CHECK_INT(sys.rhs(0.0, x, xdot, sys.params), 0);
    ttb_sub_accel(sub, w, x, x + n, r, udd);
    for (int i = 0; i < n; i++) amax = fmax(amax, fabs(udd[i]));
    for (int i = 0; i < n; i++) {
      worst = fmax(worst, fabs(xdot[n + i] - udd[i]) / amax);
      CHECK(xdot[i] == x[n + i]);
    }
    printf("generated accelerations - ttb_sub_accel: %.2e of the largest (%.3e)\n", worst, amax);
    CHECK(worst < 1e-13);
    /* the static equilibrium */
    CHECK_INT(ttb_instance_equilibrium(in, 0.0, &err), 0);
    ttb_sub_static(sub, w, in->x0, r, g);
    {
      const double *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
      for (int i = 0; i < n; i++) gmax = fmax(gmax, fabs(g[i])), fmax_ = fmax(fmax_, fabs(fg[i]) + fabs(r[i]));
    }
    printf("static residual at the model's equilibrium: %.2e of the forces (%.3e N)\n", gmax / fmax_,
           fmax_);
    CHECK(gmax <= 1e-9 * fmax_);
    memset(xdot, 0, sizeof *xdot * 2 * (size_t)n);
    h.model->outputs(0.0, in->x0, xdot, in->p, in->w, y);
    printf("outputs: deck right %.9e (field %.9e), deck left %.9e (%.9e), left rail %.9e (%.9e)\n",
           y[0], ttb_sub_field(sub, 2, 0, 6, in->x0), y[1], ttb_sub_field(sub, 3, 0, 6, in->x0), y[2],
           ttb_sub_field(sub, 1, 0, 6.45, in->x0));
    CHECK_NEAR(y[0], ttb_sub_field(sub, 2, 0, 6, in->x0), 1e-15);
    CHECK_NEAR(y[1], ttb_sub_field(sub, 3, 0, 6, in->x0), 1e-15);
    CHECK_NEAR(y[2], ttb_sub_field(sub, 1, 0, 6.45, in->x0), 1e-15);
    CHECK(fabs(y[0] - y[1]) > 1e-6 * fabs(y[0])); /* the decks differ */
    free(w), free(x), free(xdot), free(r), free(udd), free(g);
  }
  ttb_instance_free(in);
  ttb_model_close(&h);
  ttb_sub_free(sub);
  return test_report("test_fe_track3d");
}
