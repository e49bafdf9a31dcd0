/* ttb_summary.c: extremes and RMS of each output. */
#include "ttb_summary.h"

#include <math.h>
#include <string.h>

#include "ttb_fs.h"

void ttb_summary_start(ttb_summary_stat *s) { memset(s, 0, sizeof *s); }

/* The vertex (*tv, *yv) of the parabola through (t0, y0), (t1, y1), (t2, y2),
   t0 < t1 < t2; 0 when the three lie on a line. */
static int vertex(double t0, double y0, double t1, double y1, double t2, double y2, double *tv,
                  double *yv) {
  double d1 = (y1 - y0) / (t1 - t0), d2 = (y2 - y1) / (t2 - t1), a = (d2 - d1) / (t2 - t0);
  double b = d1 + a * (t1 - t0); /* slope at t1 */
  if (a == 0.0) return 0;
  *tv = t1 - b / (2.0 * a);
  *yv = y1 - b * b / (4.0 * a);
  return 1;
}

/* The highest a signal through the strict local maximum (t1, y1) can reach
   between its neighbours without being steeper than the steeper of the two
   secants: the apex (*ta, *ya) of the tent that rises from the gentler side
   at that slope L and falls along it to t1. A smooth peak's parabola stays
   below it (for even spacing always); a kink's (a wheel that lifts off, a
   force that is cut at zero) overshoots it, and the tent is then the better
   answer: it is the kink itself when both secants but one lie on its two
   straight sides. */
static void tent(double t0, double y0, double t1, double y1, double t2, double y2, double *ta,
                 double *ya) {
  double d1 = (y1 - y0) / (t1 - t0), d2 = (y1 - y2) / (t2 - t1), L = fmax(d1, d2);
  if (d1 < L) { /* the left is gentler: the tent's left side starts at (t0, y0) */
    *ta = 0.5 * (t0 + t1) + 0.5 * (y1 - y0) / L;
    *ya = 0.5 * (y0 + y1 + L * (t1 - t0));
  } else {
    *ta = 0.5 * (t1 + t2) - 0.5 * (y1 - y2) / L;
    *ya = 0.5 * (y1 + y2 + L * (t2 - t1));
  }
}

/* The refined maximum (*tv, *yv) at the strict local maximum (t1, y1): the
   parabola's vertex, or the tent's apex where the vertex lies above it. */
static int refined_max(double t0, double y0, double t1, double y1, double t2, double y2,
                       double *tv, double *yv) {
  double ta, ya;
  if (!(y1 > y0 && y1 > y2) || !vertex(t0, y0, t1, y1, t2, y2, tv, yv)) return 0;
  tent(t0, y0, t1, y1, t2, y2, &ta, &ya);
  if (*yv > ya) *tv = ta, *yv = ya;
  return 1;
}

/* The extremes at the previous sample (t1, y1), a strict local one, refined
   with its neighbours (t0, y0) and (t2, y2) (refined_max; a minimum is the
   maximum of -y). A tie with a neighbour is a flat stretch or a kink (a
   contact force that is zero while the wheel is in the air), where a
   parabola would overshoot: not refined. A refined extreme keeps the sign of
   its sample, so that a force that vanishes over a loss of contact shorter
   than the sampling is not reported as a tension (the parabola through 5, 0,
   1 dips to -1/3). */
static void refine(ttb_summary_stat *s, double t0, double y0, double t1, double y1, double t2,
                   double y2) {
  double tv, yv;
  if (refined_max(t0, y0, t1, y1, t2, y2, &tv, &yv) &&
      (yv = y1 <= 0.0 ? fmin(yv, 0.0) : yv) > s->max)
    s->max = yv, s->t_max = tv;
  if (refined_max(t0, -y0, t1, -y1, t2, -y2, &tv, &yv) &&
      (yv = y1 >= 0.0 ? fmax(-yv, 0.0) : -yv) < s->min)
    s->min = yv, s->t_min = tv;
  if (refined_max(t0, fabs(y0), t1, fabs(y1), t2, fabs(y2), &tv, &yv) && yv > s->max_abs)
    s->max_abs = yv, s->t_max_abs = tv;
}

void ttb_summary_add(ttb_summary_stat *s, double t, double y) {
  if (s->n++ == 0) {
    s->max = s->min = y;
    s->max_abs = fabs(y);
    s->t0 = s->t_max = s->t_min = s->t_max_abs = t;
  } else {
    if (y > s->max) s->max = y, s->t_max = t;
    if (y < s->min) s->min = y, s->t_min = t;
    if (fabs(y) > s->max_abs) s->max_abs = fabs(y), s->t_max_abs = t;
    if (s->n > 2) refine(s, s->t_prev, s->y_prev, s->t_last, s->y_last, t, y);
    s->sq += 0.5 * (t - s->t_last) * (y * y + s->y_last * s->y_last);
  }
  s->t_prev = s->t_last;
  s->y_prev = s->y_last;
  s->t_last = t;
  s->y_last = y;
}

void ttb_summary_finish(ttb_summary_stat *s) {
  double span = s->t_last - s->t0;
  s->rms = span > 0.0 ? sqrt(s->sq / span) : fabs(s->y_last);
}

void ttb_summary_compute(const ttb_history *r, ttb_summary_stat *s) {
  long i;
  int j;
  for (j = 0; j < r->ncol; j++) {
    ttb_summary_start(&s[j]);
    for (i = 0; i < r->nrow; i++)
      ttb_summary_add(&s[j], TTB_HISTORY_AT(r, i, -1), TTB_HISTORY_AT(r, i, j));
    ttb_summary_finish(&s[j]);
  }
}

int ttb_summary_write(const char *path, const ttb_history *r, const ttb_summary_stat *s,
                      ttb_error *err) {
  ttb_atomic a;
  int j, rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("output,unit,max,t_max [s],min,t_min [s],max_abs,t_max_abs [s],rms\n", a.fp);
  for (j = 0; j < r->ncol; j++)
    fprintf(a.fp, "%s,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", r->names[j],
            r->units[j], s[j].max, s[j].t_max, s[j].min, s[j].t_min, s[j].max_abs,
            s[j].t_max_abs, s[j].rms);
  return ttb_atomic_commit(&a, err);
}

void ttb_summary_print(FILE *fp, const ttb_history *r, const ttb_summary_stat *s) {
  int j, w = 6;
  for (j = 0; j < r->ncol; j++)
    if ((int)strlen(r->names[j]) > w) w = (int)strlen(r->names[j]);
  fprintf(fp, "%-*s %-8s %12s %10s %12s %10s %12s %10s %12s\n", w, "output", "unit", "max",
          "t_max", "min", "t_min", "max|.|", "t_max|.|", "rms");
  for (j = 0; j < r->ncol; j++)
    fprintf(fp, "%-*s %-8s %12.5g %10.5g %12.5g %10.5g %12.5g %10.5g %12.5g\n", w, r->names[j],
            r->units[j], s[j].max, s[j].t_max, s[j].min, s[j].t_min, s[j].max_abs,
            s[j].t_max_abs, s[j].rms);
}
