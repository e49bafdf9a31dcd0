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

#endif
