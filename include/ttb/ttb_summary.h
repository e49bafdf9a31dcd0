/*
 * ttb_summary.h: extremes and RMS of sampled signals: per column of a time
 * history, or sample by sample as a run goes (ttb_summary_add), which is how
 * the recorder summarises a run without keeping it (ttb_recorder.h).
 */
#ifndef TTB_SUMMARY_H
#define TTB_SUMMARY_H

#include <stdio.h>

#include "ttb_history.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The extremes are those of the samples, and at a sample that is a local
   extreme, of the parabola through it and its two neighbours (the vertex lies
   between them): a peak that falls between samples is then found to O(h^3)
   instead of O(h^2) in the spacing h, and its time with it. The vertex is
   not taken where it rises above what the samples support (a kink: a wheel
   lifting off, unevenly spaced steps): above the apex of the tent that rises
   from the gentler neighbour at the steeper secant's slope, the apex is taken
   instead, which is the kink itself when the secants lie on its sides. */
typedef struct ttb_summary_stat {
  double max, t_max;         /* largest value and the (first) time it occurs */
  double min, t_min;         /* smallest value */
  double max_abs, t_max_abs; /* largest |value| */
  double rms;                /* sqrt(1/T int y^2 dt), trapezoidal, over the whole record */
  /* private: what ttb_summary_add carries from one sample to the next */
  double t0, t_prev, y_prev, t_last, y_last, sq;
  long n;
} ttb_summary_stat;

/* One sample (t, y) more, t after the previous one; the first (s->n = 0, as
   after ttb_summary_start) starts the summary. max .. t_max_abs are current
   after every sample (an extreme at the previous sample refined once this
   one is known), rms after ttb_summary_finish. */
void ttb_summary_start(ttb_summary_stat *s);
void ttb_summary_add(ttb_summary_stat *s, double t, double y);
void ttb_summary_finish(ttb_summary_stat *s);

/* s[j] for every column j of r (r->nrow >= 1; a single row has rms = |y|). */
void ttb_summary_compute(const ttb_history *r, ttb_summary_stat *s);

/* CSV `output,unit,max,t_max [s],min,t_min [s],max_abs,t_max_abs [s],rms`, atomically. */
int ttb_summary_write(const char *path, const ttb_history *r, const ttb_summary_stat *s,
                      ttb_error *err);

/* The same as an aligned table. */
void ttb_summary_print(FILE *fp, const ttb_history *r, const ttb_summary_stat *s);

#ifdef __cplusplus
}
#endif
#endif
