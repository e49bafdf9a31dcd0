/* ttb_comfort.c: EN 1990 comfort level and Sperling's Wz of a recorded acceleration. */
#include "ttb_comfort.h"

#include <string.h>

#include "ttb_en1991.h"
#include "ttb_fs.h"
#include "ttb_sperling.h"

int ttb_comfort_compute(const ttb_history *r, int col, const ttb_summary_stat *s, ttb_comfort *c,
                        ttb_error *err) {
  const long stride = r->ncol + 1;
  if (strcmp(r->units[col], "m/s^2") != 0)
    return ttb_fail(err, TTB_EINVAL, "comfort of %s: it is in %s, and comfort is judged on a "
                    "car-body acceleration in m/s^2", r->names[col], r->units[col]);
  if (r->nrow < 2)
    return ttb_fail(err, TTB_EINVAL, "comfort of %s: fewer than 2 output times", r->names[col]);
  c->col = col;
  c->b_max = s->max_abs;
  c->t_max = s->t_max_abs;
  return ttb_sperling_index_at(&TTB_HISTORY_AT(r, 0, -1), &TTB_HISTORY_AT(r, 0, col), r->nrow,
                               stride, &c->wz, err);
}

int ttb_comfort_write(const char *path, const ttb_history *r, const ttb_comfort *c, int n,
                      ttb_error *err) {
  ttb_atomic a;
  int k, rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("output,max_abs [m/s^2],t_max_abs [s],en1990_level,sperling_wz,sperling_grade\n", a.fp);
  for (k = 0; k < n; k++)
    fprintf(a.fp, "%s,%.10g,%.10g,%s,%.10g,%s\n", r->names[c[k].col], c[k].b_max, c[k].t_max,
            ttb_en_comfort_level(c[k].b_max), c[k].wz, ttb_sperling_grade(c[k].wz));
  return ttb_atomic_commit(&a, err);
}

void ttb_comfort_print(FILE *fp, const ttb_history *r, const ttb_comfort *c, int n) {
  int k, w = 6;
  for (k = 0; k < n; k++)
    if ((int)strlen(r->names[c[k].col]) > w) w = (int)strlen(r->names[c[k].col]);
  fprintf(fp, "%-*s %12s %10s  %-16s %8s  %s\n", w, "comfort", "max|b|", "t_max|b|",
          "EN 1990 A2.9", "Wz", "Sperling");
  for (k = 0; k < n; k++)
    fprintf(fp, "%-*s %12.5g %10.5g  %-16s %8.4g  %s\n", w, r->names[c[k].col], c[k].b_max,
            c[k].t_max, ttb_en_comfort_level(c[k].b_max), c[k].wz, ttb_sperling_grade(c[k].wz));
}
