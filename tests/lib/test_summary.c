/*
 * test_summary.c: extremes and RMS of known sampled signals: sin over one
 * period (max 1 at 1/4, min -1 at 3/4, RMS 1/sqrt 2) and the ramp y = t (RMS
 * 1/sqrt 3 up to the trapezoidal error h^2/6 ~ 2e-7), the summary CSV, and
 * peaks between samples: cos(2 pi f t) with its peaks off the sampling grid
 * found to O(h^3), far better than the nearest sample's (2 pi f h)^2 / 8;
 * and a kink, y = 1 - 3 |t - 1/2| sampled unevenly (a step controller's
 * times), whose refined peak is neither above 1, the kink, nor below the
 * largest sample, while the parabola through three samples there rises above 1.
 */
#include <stdlib.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_fs.h"
#include "ttb_summary.h"

int main(void) {
  static const char *const names[] = {"sin", "ramp", "const"};
  static const char *const units[] = {"m", "s", "N"};
  const int n = 1001; /* t = i / 1000 */
  ttb_history r;
  ttb_summary_stat s[3];
  ttb_error err;
  char line[512];
  FILE *fp;
  int i;

  CHECK_INT(ttb_history_init(&r, 3, names, units, n, &err), TTB_OK);
  for (i = 0; i < n; i++) {
    double t = i / 1000.0, y[3];
    y[0] = sin(2.0 * TEST_PI * t);
    y[1] = t;
    y[2] = -2.5;
    ttb_history_append(&r, t, y, &err);
  }
  ttb_summary_compute(&r, s);
  CHECK_NEAR(s[0].max, 1.0, 1e-15);
  CHECK_NEAR(s[0].t_max, 0.25, 1e-15);
  CHECK_NEAR(s[0].min, -1.0, 1e-15);
  CHECK_NEAR(s[0].t_min, 0.75, 1e-15);
  CHECK_NEAR(s[0].max_abs, 1.0, 1e-15);
  CHECK_NEAR(s[0].t_max_abs, 0.25, 1e-15); /* the first of the two */
  /* sums of 1000 terms: rounding up to ~1000 eps relative */
  CHECK_NEAR(s[0].rms, 1.0 / sqrt(2.0), 1e-12);
  CHECK_NEAR(s[1].rms, 1.0 / sqrt(3.0), 3e-7);
  CHECK(fabs(s[1].rms - 1.0 / sqrt(3.0)) > 1e-9); /* it is the trapezoidal value */
  CHECK_NEAR(s[1].max, 1.0, 0.0);
  CHECK_NEAR(s[1].t_min, 0.0, 0.0);
  CHECK_NEAR(s[2].rms, 2.5, 1e-12);
  CHECK_NEAR(s[2].max_abs, 2.5, 0.0);

  CHECK_INT(ttb_mkdirs(TEST_TMP, &err), TTB_OK);
  CHECK_INT(ttb_summary_write(TEST_TMP "/s.csv", &r, s, &err), TTB_OK);
  fp = fopen(TEST_TMP "/s.csv", "r");
  CHECK(fp != NULL);
  if (fp) {
    double v[7];
    CHECK(fgets(line, sizeof line, fp) != NULL);
    CHECK_CONTAINS(line, "output,unit,max,t_max [s],min,t_min [s],max_abs,t_max_abs [s],rms");
    CHECK(fgets(line, sizeof line, fp) != NULL);
    CHECK_INT(sscanf(line, "sin,m,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3],
                     &v[4], &v[5], &v[6]),
              7);
    CHECK_NEAR(v[6], 1.0 / sqrt(2.0), 1e-10);
    CHECK_NEAR(v[3], 0.75, 1e-12);
    fclose(fp);
  }
  ttb_summary_print(stdout, &r, s);

  /* peaks between samples: y = cos(2 pi (t - 0.2503)) sampled at t = i / 1000 */
  {
    ttb_summary_stat u;
    double nearest = 1.0 - (2.0 * TEST_PI * 3e-4) * (2.0 * TEST_PI * 3e-4) / 2.0;
    ttb_summary_start(&u);
    for (i = 0; i < n; i++)
      ttb_summary_add(&u, i / 1000.0, cos(2.0 * TEST_PI * (i / 1000.0 - 0.2503)));
    ttb_summary_finish(&u);
    CHECK(1.0 - nearest > 1e-6);
    CHECK_NEAR(u.max, 1.0, 1e-9);
    CHECK_NEAR(u.t_max, 0.2503, 1e-7);
    CHECK_NEAR(u.min, -1.0, 1e-9);
    CHECK_NEAR(u.t_min, 0.7503, 1e-7);
    CHECK_NEAR(u.max_abs, 1.0, 1e-9);
  }

  /* a kink sampled unevenly: spacings from an LCG in [1e-4, 1e-2] */
  {
    unsigned long seed = 12345;
    int trial, over = 0;
    for (trial = 0; trial < 200; trial++) {
      ttb_summary_stat u;
      double t = 0.0, y, largest = -1.0, smallest = 1.0;
      ttb_summary_start(&u);
      while (t <= 1.0) {
        y = 1.0 - 3.0 * fabs(t - 0.5);
        ttb_summary_add(&u, t, y);
        largest = fmax(largest, y), smallest = fmin(smallest, y);
        seed = (seed * 1103515245UL + 12345UL) % 2147483648UL;
        t += 1e-4 + 0.99e-2 * (double)seed / 2147483648.0;
      }
      ttb_summary_finish(&u);
      CHECK(u.max <= 1.0 + 1e-12 && u.max >= largest);
      CHECK(u.max_abs <= 1.0 + 1e-12 && u.max_abs >= fabs(smallest));
      over += largest < 1.0 - 1e-6 && u.max > largest; /* refined towards the kink */
      CHECK(fabs(u.max - 1.0) <= 1.0 - largest + 1e-12);
    }
    CHECK(over > 0);
  }
  /* the parabola through three samples around the kink rises above it */
  {
    ttb_summary_stat u;
    ttb_summary_start(&u);
    ttb_summary_add(&u, 0.49, 1.0 - 3.0 * 0.01);
    ttb_summary_add(&u, 0.4999, 1.0 - 3.0 * 0.0001);
    ttb_summary_add(&u, 0.5002, 1.0 - 3.0 * 0.0002);
    ttb_summary_finish(&u);
    CHECK(u.max <= 1.0 + 1e-12);
    CHECK_NEAR(u.max, 1.0, 1e-12); /* the secants lie on the kink's sides: the tent is it */
    CHECK_NEAR(u.t_max, 0.5, 1e-12);
  }

  /* a single row */
  r.nrow = 1;
  ttb_summary_compute(&r, s);
  CHECK_NEAR(s[2].rms, 2.5, 0.0);
  ttb_history_free(&r);
  return test_report("test_summary");
}
