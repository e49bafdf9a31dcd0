/* ttb_profile.c: a model input's profile from a CSV file. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_profile.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_table.h"

/* The column of input `input`: by name, else the second of two. */
static int value_column(const ttb_table *t, const char *input, ttb_error *err) {
  char list[512] = "";
  size_t at = 0;
  int c = ttb_table_column(t, input), i;
  if (c == 0) c = -1; /* the first column is the position */
  if (c < 0 && t->ncol == 2) c = 1;
  if (c >= 0) return c;
  for (i = 1; i < t->ncol && at < sizeof list; i++)
    at += (size_t)snprintf(list + at, sizeof list - at, "%s'%s'", i > 1 ? ", " : "", t->header[i]);
  if (t->ncol < 2)
    return ttb_fail(err, TTB_EINVAL, "%s:%ld: one column only: a profile has the position, "
                    "then the values ('x [m], %s [...]')", t->file, t->header_line, input);
  return ttb_fail(err, TTB_EINVAL, "%s:%ld: no column for input %s among %s: call it '%s [...]'",
                  t->file, t->header_line, input, list, input);
}

void ttb_profile_data_free(ttb_profile_data *d) {
  free(d->x);
  free(d->values);
  free(d->file);
  memset(d, 0, sizeof *d);
}

int ttb_profile_from_table(const ttb_table *t, int c, const char *what, const char *unit,
                           ttb_profile_data *d, ttb_error *err) {
  long r;
  int rc;
  memset(d, 0, sizeof *d);
  if ((rc = ttb_table_check_unit(t, 0, "m", "the position", err)) || (rc = ttb_table_check_unit(t, c, unit, what, err)))
    return rc;
  if (t->nrow < 2)
    return ttb_fail(err, TTB_EINVAL, "%s:%ld: one sample only: a profile needs at least two",
                    t->file, t->nrow ? t->line[0] : t->header_line);
  d->x = malloc(sizeof(double) * (size_t)t->nrow);
  d->values = malloc(sizeof(double) * (size_t)t->nrow);
  d->file = strdup(t->file);
  if (!d->x || !d->values || !d->file) {
    ttb_profile_data_free(d);
    return ttb_fail(err, TTB_ENOMEM, "%s: out of memory for %ld samples", t->file, t->nrow);
  }
  for (r = 0; r < t->nrow; r++) {
    if ((rc = ttb_table_number(t, r, 0, &d->x[r], err)) ||
        (rc = ttb_table_number(t, r, c, &d->values[r], err)))
      break;
    if (r > 0 && !(d->x[r] > d->x[r - 1])) {
      char where[600];
      rc = ttb_fail(err, TTB_EINVAL, "%s: position %.10g m %s line %ld's %.10g m: positions must "
                    "increase, each once", ttb_table_where(t, r, 0, where, sizeof where),
                    d->x[r], d->x[r] == d->x[r - 1] ? "repeats" : "is below", t->line[r - 1],
                    d->x[r - 1]);
      break;
    }
  }
  if (rc) {
    ttb_profile_data_free(d);
    return rc;
  }
  d->s.n = t->nrow;
  d->s.x = d->x;
  d->s.values = d->values;
  d->s.file = d->file;
  d->s.first_line = t->line[0];
  d->s.last_line = t->line[t->nrow - 1];
  return 0;
}

int ttb_profile_read(const char *path, const char *input, const char *unit,
                     ttb_profile_data *d, ttb_error *err) {
  ttb_table t;
  char what[300];
  int c, rc;
  memset(d, 0, sizeof *d);
  if ((rc = ttb_table_read(path, &t, err))) return rc;
  snprintf(what, sizeof what, "input %s", input);
  if ((c = value_column(&t, input, err)) < 0) rc = c;
  else rc = ttb_profile_from_table(&t, c, what, unit, d, err);
  ttb_table_free(&t);
  return rc;
}
