/*
 * published.h: the responses quoted in the text of the seed paper, as kept in
 * examples/data/published-responses.csv (figure, quantity, v / v_cr, H_m,
 * with irregularity 0/1, value, unit; '#' lines are comments).
 */
#ifndef PUBLISHED_H
#define PUBLISHED_H

#include "ttb_status.h"

typedef struct published_row {
  char figure[8];    /* "4a", "11", ... */
  char quantity[40]; /* body_disp_max, body_acc_rms, ..., daf */
  double speed_factor, hm;
  int irregular;
  double value;
  char unit[24];
} published_row;

/* Reads every data row of path into *rows (malloc'd, *n of them; free()).
   TTB_EIO for a missing file, TTB_EINVAL naming the line of a bad row. */
int published_read(const char *path, published_row **rows, int *n, ttb_error *err);

/* Writes the rows[0..n) beside ours[0..n) into the published-vs-computed
   table path (figure,quantity,speed_factor,hm,unit,published,computed,ratio,
   computed_speed_factor: at[i], the v / v_cr of our value, or with at NULL the
   row's own), atomically: a new table, or with append the rows added to the
   one a study wrote before (the main job's, whose studies each add theirs).
   Prints them. */
int published_compare_write(const char *path, int append, const published_row *rows,
                            const double *ours, const double *at, int n, ttb_error *err);

#endif
