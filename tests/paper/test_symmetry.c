/*
 * test_symmetry: left-right symmetry of the paper model through a crossing.
 *
 * Reference: symmetry itself. With equal right and left beams (I_bL = I_bR)
 * and smooth rails the system is symmetric under z -> -z, and it starts from
 * a symmetric static state, so the car's roll and lateral motion stay zero
 * and the two midspan deflections are equal, up to round-off: checked to
 * 1e-14 rad, 1e-14 m and 1e-13 of the deflection (their sizes in the default,
 * unequal-beam crossing, printed next to them, show what is being excluded).
 * Both contact variants, RK4 dt = 1e-4 s at v = v_cr = 72.32 m/s, the whole
 * run to x_1 = 2 L.
 */
#include <math.h>
#include <stdio.h>

#include "paper_util.h"
#include "simulate.h"
#include "test_util.h"
#include "ttbi.h"
#include "ttbi_rigid.h"

typedef struct measures {
  double roll, lateral, mid, mid_diff;
} measures;

static measures crossing(const ttb_model *m, int equal_beams) {
  double p[64];
  paper_run r;
  measures out = {0, 0, 0, 0};
  int i, R = output_index(m, "midspan_right"), L = output_index(m, "midspan_left");
  CHECK(m->np <= 64);
  paper_defaults(m, p);
  paper_set(m, p, "v", 72.32);
  if (equal_beams) paper_set(m, p, "I_bL", p[param_index(m, "I_bR")]);
  CHECK_INT(paper_run_rk4(m, p, 2 * p[param_index(m, "L")] / 72.32, 1e-4, &r), TTB_OK);
  out.roll = paper_max_abs(&r, output_index(m, "car_roll"));
  out.lateral = paper_max_abs(&r, output_index(m, "car_lateral"));
  out.mid = paper_max_abs(&r, R);
  for (i = 0; i < r.n; ++i)
    out.mid_diff = fmax(out.mid_diff, fabs(r.y[(size_t)i * r.ny + R] - r.y[(size_t)i * r.ny + L]));
  paper_run_free(&r);
  return out;
}

int main(void) {
  const ttb_model *models[2] = {&ttbi_model, &ttbi_rigid_model};
  int k;
  for (k = 0; k < 2; ++k) {
    const ttb_model *m = models[k];
    measures sym = crossing(m, 1), asym = crossing(m, 0);
    printf("%s: equal beams: max |roll| %.2e rad, |lateral| %.2e m, |w_R - w_L| %.2e m "
           "(of %.4e); unequal beams: %.2e rad, %.2e m, %.2e m\n",
           m->name, sym.roll, sym.lateral, sym.mid_diff, sym.mid, asym.roll, asym.lateral,
           asym.mid_diff);
    CHECK(sym.mid > 1e-3);
    CHECK(sym.roll <= 1e-14);
    CHECK(sym.lateral <= 1e-14);
    CHECK(sym.mid_diff <= 1e-13 * sym.mid);
    CHECK(asym.roll > 1e3 * sym.roll + 1e-9);
  }
  return test_report("paper_symmetry");
}
