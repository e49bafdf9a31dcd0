/*
 * ttb_record.h: a time history in memory: rows of (t, y_0 .. y_{ncol-1}),
 * filled at the output times of a run and read by the CSV, summary and plot
 * writers.
 */
#ifndef TTB_RECORD_H
#define TTB_RECORD_H

#include "ttb_status.h"

typedef struct ttb_record {
  int ncol;                  /* value columns after t */
  const char *const *names;  /* ncol column names (not owned) */
  const char *const *units;  /* ncol units (not owned) */
  long nrow, cap;
  double *data;              /* row i at data + i (1 + ncol): t, then the values */
} ttb_record;

/* Value column j (or t for j = -1) of row i. */
#define TTB_RECORD_AT(r, i, j) ((r)->data[(long)(i) * ((r)->ncol + 1) + 1 + (j)])

/* An empty record with room for `reserve` rows (it grows as needed). */
int ttb_record_init(ttb_record *r, int ncol, const char *const *names,
                    const char *const *units, long reserve, ttb_error *err);

/* Appends the row (t, y[0..ncol)). */
int ttb_record_append(ttb_record *r, double t, const double *y, ttb_error *err);

void ttb_record_free(ttb_record *r);

#endif
