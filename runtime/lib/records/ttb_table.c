/* ttb_table.c: the fitter's CSV reader. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_number.h"

#define TTB_TABLE_MAX (1L << 30) /* a data file beyond 1 GiB is refused */

void ttb_table_free(ttb_table *t) {
  long i;
  for (i = 0; i < (long)t->ncol; i++) free(t->header[i]);
  for (i = 0; i < t->nrow * t->ncol; i++) free(t->field[i]);
  free(t->header);
  free(t->field);
  free(t->line);
  free(t->file);
  memset(t, 0, sizeof *t);
}

/* s without surrounding blanks and quotes, as a new string. */
static char *trimmed(const char *s, size_t n) {
  char *r;
  while (n && (*s == ' ' || *s == '\t' || *s == '"')) s++, n--;
  while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '"' || s[n - 1] == '\r' ||
               s[n - 1] == '\n'))
    n--;
  if (!(r = malloc(n + 1))) return NULL;
  memcpy(r, s, n);
  r[n] = '\0';
  return r;
}

/* Whether the n bytes of s are text: no NUL or control byte but tab, CR, LF. */
static int text_line(const char *s, size_t n) {
  size_t i;
  for (i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if ((c < 0x20 && c != '\t' && c != '\r' && c != '\n') || c == 0x7f) return 0;
  }
  return 1;
}

static int count_fields(const char *s) {
  int n = 1;
  for (; *s; s++) n += *s == ',';
  return n;
}

/* Splits line into n fields appended to *out. */
static int split(const char *line, int n, char **out) {
  int i;
  for (i = 0; i < n; i++) {
    size_t len = strcspn(line, ",");
    if (!(out[i] = trimmed(line, len))) return -1;
    line += len + (line[len] == ',');
  }
  return 0;
}

static int blank(const char *s) {
  s += strspn(s, " \t\r\n");
  return *s == '\0' || *s == '#';
}

/* The next line of fp into *buf (grown as needed), its end dropped: a line
   ends at LF, CR LF or a lone CR (old Mac files), so a CR-only file is read
   line by line instead of as one line. Its length, or -1 at the end of the
   file; -2 out of memory. */
static long read_line(FILE *fp, char **buf, size_t *cap) {
  size_t n = 0;
  int c;
  while ((c = getc_unlocked(fp)) != EOF && c != '\n') {
    if (c == '\r') {
      if ((c = getc_unlocked(fp)) != '\n' && c != EOF) ungetc(c, fp);
      break;
    }
    if (n + 2 > *cap) {
      size_t nc = *cap ? 2 * *cap : 256;
      char *b = realloc(*buf, nc);
      if (!b) return -2;
      *buf = b, *cap = nc;
    }
    (*buf)[n++] = (char)c;
  }
  if (n == 0 && c == EOF) return -1;
  if (!*buf && !(*buf = malloc(*cap = 256))) return -2;
  (*buf)[n] = '\0';
  return (long)n;
}

/* A UTF-8 byte-order mark (EF BB BF) that some spreadsheets put before the
   header: skipped, so that the first column's name is its name. */
static const char *after_bom(const char *line) {
  return strncmp(line, "\xEF\xBB\xBF", 3) == 0 ? line + 3 : line;
}

int ttb_table_read(const char *path, ttb_table *t, ttb_error *err) {
  FILE *fp;
  char *buf = NULL;
  size_t cap = 0;
  long lineno = 0, cap_rows = 0;
  int rc = 0, i, j;
  memset(t, 0, sizeof *t);
  if ((rc = ttb_input_file(path, TTB_TABLE_MAX, "data file", err))) return rc;
  if (!(fp = fopen(path, "r")))
    return ttb_fail(err, TTB_EIO, "%s: cannot open the data file: %s", path, strerror(errno));
  if (!(t->file = strdup(path))) {
    fclose(fp);
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  }
  for (;;) {
    long len = read_line(fp, &buf, &cap);
    const char *line;
    int n;
    if (len == -2) {
      rc = ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
      break;
    }
    if (len < 0) break;
    lineno++;
    line = lineno == 1 ? after_bom(buf) : buf;
    if (!text_line(buf, (size_t)len)) {
      rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: not a line of text (a NUL or control byte): is this a CSV file?",
                    path, lineno);
      break;
    }
    if (blank(line)) continue;
    n = count_fields(line);
    if (!t->header) {
      if (!(t->header = calloc((size_t)n, sizeof(char *))) || split(line, n, t->header)) {
        rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
        break;
      }
      t->ncol = n;
      t->header_line = lineno;
      for (i = 0; i < n && !rc; i++) {
        if (!t->header[i][0])
          rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: column %d has no name", path, lineno, i + 1);
        for (j = 0; j < i && !rc; j++)
          if (strcmp(t->header[i], t->header[j]) == 0)
            rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: columns %d and %d are both called '%s'",
                          path, lineno, j + 1, i + 1, t->header[i]);
      }
      if (rc) break;
      continue;
    }
    if (n < t->ncol) {
      rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: %d fields, the header has %d: column %d (%s) is "
                    "missing", path, lineno, n, t->ncol, n + 1, t->header[n]);
      break;
    }
    if (n > t->ncol) {
      rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: %d fields, the header has only %d columns", path,
                    lineno, n, t->ncol);
      break;
    }
    if (t->nrow == cap_rows) {
      long nc = cap_rows ? 2 * cap_rows : 256;
      char **f = realloc(t->field, sizeof(char *) * (size_t)(nc * t->ncol));
      long *l = f ? realloc(t->line, sizeof(long) * (size_t)nc) : NULL;
      if (f) t->field = f;
      if (!l) {
        rc = ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
        break;
      }
      t->line = l;
      cap_rows = nc;
    }
    if (split(line, n, t->field + t->nrow * t->ncol)) {
      rc = ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
      break;
    }
    t->line[t->nrow++] = lineno;
  }
  free(buf);
  fclose(fp);
  if (!rc && !t->header) rc = ttb_fail(err, TTB_EINVAL, "%s: empty file, no header line", path);
  if (!rc && t->nrow == 0) rc = ttb_fail(err, TTB_EINVAL, "%s: no data rows", path);
  if (rc) ttb_table_free(t);
  return rc;
}

int ttb_table_column(const ttb_table *t, const char *name) {
  size_t n = strlen(name);
  int i;
  for (i = 0; i < t->ncol; i++) {
    const char *h = t->header[i];
    if (strcmp(h, name) == 0 || (strncmp(h, name, n) == 0 && h[n] == ' ' && h[n + 1] == '['))
      return i;
  }
  return -1;
}

const char *ttb_table_text(const ttb_table *t, long r, int c) {
  return t->field[r * t->ncol + c];
}

const char *ttb_table_where(const ttb_table *t, long r, int c, char *buf, int size) {
  snprintf(buf, (size_t)size, "%s:%ld: column %d (%s)", t->file, r < 0 ? t->header_line : t->line[r], c + 1,
           t->header[c]);
  return buf;
}

int ttb_table_number(const ttb_table *t, long r, int c, double *v, ttb_error *err) {
  const char *s = ttb_table_text(t, r, c);
  char where[512];
  if (ttb_number(s, v))
    return ttb_fail(err, TTB_EINVAL, "%s: '%.40s%s' is not a finite number",
                    ttb_table_where(t, r, c, where, sizeof where), s, strlen(s) > 40 ? "..." : "");
  return 0;
}

/* The unit of header h ("name [unit]") into unit (size bytes); 0 when h
   has none. */
static int unit_of(const char *h, char *unit, size_t size) {
  const char *open = strchr(h, '['), *close = open ? strchr(open, ']') : NULL;
  size_t n;
  if (!open || !close || close[1] != '\0') return 0;
  n = (size_t)(close - open - 1);
  if (n == 0 || n >= size) return 0;
  memcpy(unit, open + 1, n);
  unit[n] = '\0';
  return 1;
}

const char *ttb_table_name(const ttb_table *t, int c, char *name, size_t size) {
  const char *h = t->header[c];
  size_t n = strcspn(h, "[");
  while (n > 0 && (h[n - 1] == ' ' || h[n - 1] == '\t')) n--;
  snprintf(name, size, "%.*s", (int)(n < size ? n : size - 1), h);
  return name;
}

int ttb_table_check_unit(const ttb_table *t, int c, const char *want, const char *what,
                         ttb_error *err) {
  char unit[64], name[128], where[600];
  ttb_table_where(t, -1, c, where, sizeof where);
  ttb_table_name(t, c, name, sizeof name);
  if (!unit_of(t->header[c], unit, sizeof unit))
    return ttb_fail(err, TTB_EINVAL, "%s: no unit: the header must say it, '%s [%s]' (%s)", where,
                    name, want, what);
  if (strcmp(unit, want) != 0)
    return ttb_fail(err, TTB_EINVAL, "%s: in %s, but %s is in %s: convert the column to %s", where,
                    unit, what, want, want);
  return 0;
}
