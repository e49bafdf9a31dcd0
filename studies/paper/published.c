/* published.c: reader of the paper's quoted responses. */
#define _POSIX_C_SOURCE 200809L
#include "published.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"

/* Splits line at commas into at most n fields (the last one keeps the rest). */
static int split(char *line, char **field, int n) {
  int k = 0;
  field[k++] = line;
  while (k < n && (line = strchr(line, ',')) != NULL) {
    *line++ = '\0';
    field[k++] = line;
  }
  return k;
}

static int parse(char *line, published_row *r) {
  char *f[7], *end;
  if (split(line, f, 7) != 7) return -1;
  snprintf(r->figure, sizeof r->figure, "%s", f[0]);
  snprintf(r->quantity, sizeof r->quantity, "%s", f[1]);
  r->speed_factor = strtod(f[2], &end);
  if (end == f[2]) return -1;
  r->hm = strtod(f[3], &end);
  if (end == f[3]) return -1;
  r->irregular = atoi(f[4]);
  r->value = strtod(f[5], &end);
  if (end == f[5]) return -1;
  f[6][strcspn(f[6], "\r\n")] = '\0';
  snprintf(r->unit, sizeof r->unit, "%s", f[6]);
  return 0;
}

int published_read(const char *path, published_row **rows, int *n, ttb_error *err) {
  FILE *fp = fopen(path, "r");
  char line[512];
  int cap = 0, lineno = 0, header = 0;
  *rows = NULL;
  *n = 0;
  if (!fp) return ttb_fail(err, TTB_EIO, "cannot open %s", path);
  while (fgets(line, sizeof line, fp)) {
    lineno++;
    if (line[0] == '#' || line[0] == '\n') continue;
    if (!header++) continue; /* the column names */
    if (*n == cap) {
      published_row *grown = realloc(*rows, sizeof **rows * (size_t)(cap = 2 * cap + 16));
      if (!grown) {
        fclose(fp);
        free(*rows);
        *rows = NULL;
        return ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
      }
      *rows = grown;
    }
    if (parse(line, &(*rows)[*n]) != 0) {
      fclose(fp);
      free(*rows);
      *rows = NULL;
      return ttb_fail(err, TTB_EINVAL, "%s:%d: expected figure,quantity,speed_factor,hm,"
                      "with_irregularity,value,unit", path, lineno);
    }
    (*n)++;
  }
  fclose(fp);
  return 0;
}

int published_compare_write(const char *path, int append, const published_row *rows,
                            const double *ours, const double *at, int n, ttb_error *err) {
  char *before = append ? ttb_read_text(path, 1L << 24, "the published-vs-computed table", err)
                        : NULL;
  ttb_atomic a;
  int i, rc;
  if (append && !before) return err ? err->status : TTB_EIO;
  if ((rc = ttb_atomic_open(&a, path, err))) {
    free(before);
    return rc;
  }
  fputs(before ? before
               : "figure,quantity,speed_factor,hm,unit,published,computed,ratio,"
                 "computed_speed_factor\n",
        a.fp);
  free(before);
  printf("%-4s %-24s %6s %5s %12s %12s %8s %7s %s\n", "fig", "quantity", "v/v_cr", "H_m",
         "published", "computed", "ratio", "at", "unit");
  for (i = 0; i < n; i++) {
    const published_row *r = &rows[i];
    double where = at ? at[i] : r->speed_factor;
    fprintf(a.fp, "%s,%s,%g,%g,%s,%.10g,%.10g,%.6g,%g\n", r->figure, r->quantity,
            r->speed_factor, r->hm, r->unit, r->value, ours[i], ours[i] / r->value, where);
    printf("%-4s %-24s %6g %5g %12.4e %12.4e %8.3f %7g %s\n", r->figure, r->quantity,
           r->speed_factor, r->hm, r->value, ours[i], ours[i] / r->value, where, r->unit);
  }
  return ttb_atomic_commit(&a, err);
}
