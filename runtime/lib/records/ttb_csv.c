/* ttb_csv.c: time-history CSV writer. */
#include "ttb_csv.h"

#include <stdio.h>

#include "ttb_fs.h"

int ttb_csv_write(const char *path, const ttb_history *r, ttb_error *err) {
  ttb_atomic a;
  long i;
  int j, rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("t [s]", a.fp);
  for (j = 0; j < r->ncol; j++) fprintf(a.fp, ",%s [%s]", r->names[j], r->units[j]);
  fputc('\n', a.fp);
  for (i = 0; i < r->nrow; i++) {
    const double *row = &TTB_HISTORY_AT(r, i, -1);
    fprintf(a.fp, "%.10g", row[0]);
    for (j = 1; j <= r->ncol; j++) fprintf(a.fp, ",%.10g", row[j]);
    fputc('\n', a.fp);
  }
  return ttb_atomic_commit(&a, err);
}
