/* ttb_history.c: a growable time history. */
#include "ttb_history.h"

#include <stdlib.h>
#include <string.h>

static int reserve(ttb_history *r, long cap, ttb_error *err) {
  double *d = realloc(r->data, sizeof(double) * (size_t)cap * (size_t)(r->ncol + 1));
  if (!d)
    return ttb_fail(err, TTB_ENOMEM, "out of memory for %ld output rows of %d values", cap,
                    r->ncol);
  r->data = d;
  r->cap = cap;
  return 0;
}

int ttb_history_init(ttb_history *r, int ncol, const char *const *names,
                    const char *const *units, long reserve_rows, ttb_error *err) {
  r->ncol = ncol;
  r->names = names;
  r->units = units;
  r->nrow = r->cap = 0;
  r->data = NULL;
  return reserve(r, reserve_rows > 16 ? reserve_rows : 16, err);
}

int ttb_history_append(ttb_history *r, double t, const double *y, ttb_error *err) {
  double *row;
  int rc;
  if (r->nrow == r->cap && (rc = reserve(r, 2 * r->cap, err))) return rc;
  row = r->data + r->nrow * (r->ncol + 1);
  row[0] = t;
  memcpy(row + 1, y, sizeof(double) * (size_t)r->ncol);
  r->nrow++;
  return 0;
}

void ttb_history_free(ttb_history *r) {
  free(r->data);
  r->data = NULL;
  r->nrow = r->cap = 0;
}
