/* ttb_sweep_file.c: a sweep's result file: header, rows, resume, final order. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sweep_file.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ttb_fs.h"
#include "ttb_number.h"

#define FIELD 40 /* room for one number of a row */

/* A growing string. */
typedef struct text {
  char *s;
  size_t n, cap;
} text;

static void add(text *t, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Appends the printf-formatted text to t; t->s becomes NULL when memory runs out. */
static void add(text *t, const char *fmt, ...) {
  va_list ap;
  int need;
  if (!t->s) return; /* out of memory before */
  for (;;) {
    va_start(ap, fmt);
    need = vsnprintf(t->s + t->n, t->cap - t->n, fmt, ap);
    va_end(ap);
    if (need < 0) break;
    if ((size_t)need < t->cap - t->n) {
      t->n += (size_t)need;
      return;
    }
    t->cap = 2 * t->cap + (size_t)need;
    if (!(t->s = realloc(t->s, t->cap))) return;
  }
  free(t->s);
  t->s = NULL;
}

static int text_init(text *t, size_t cap) {
  t->n = 0;
  t->cap = cap;
  t->s = malloc(cap);
  if (t->s) t->s[0] = '\0';
  return t->s != NULL;
}

static void integrator_line(const ttb_sweep *s, text *t) {
  const ttb_integrate_opts *o = &s->integ;
  char a[32], b[32];
  add(t, "# integrate %s", ttb_stepper_name(o->method));
  if (ttb_stepper_adaptive(o->method))
    add(t, " rtol=%s atol=%s", ttb_number_text(o->rtol, a, sizeof a),
        ttb_number_text(o->atol, b, sizeof b));
  if (o->dt > 0.0) add(t, " dt=%s", ttb_number_text(o->dt, a, sizeof a));
  if (o->h_min > 0.0) add(t, " h_min=%s", ttb_number_text(o->h_min, a, sizeof a));
  if (o->h_max > 0.0) add(t, " h_max=%s", ttb_number_text(o->h_max, a, sizeof a));
  if (ttb_stepper_adaptive(o->method) && !o->pi_control) add(t, " standard-control");
  if (o->method == ttb_bdf)
    add(t, " max-order=%d linear-solver=%s", o->max_order ? o->max_order : TTB_BDF_ORDER,
        ttb_linear_solver_name(o->linear_solver));
  if (o->method == ttb_hht) add(t, " alpha=%s", ttb_number_text(o->hht_alpha, a, sizeof a));
  if (o->out_dt > 0.0) add(t, " out-dt=%s", ttb_number_text(o->out_dt, a, sizeof a));
  if (o->out_every > 1) add(t, " out-every=%ld", o->out_every);
  if (s->t_end > 0.0) add(t, " t-end=%s", ttb_number_text(s->t_end, a, sizeof a));
  if (s->samples > 0) add(t, " samples=%ld", s->samples);
  add(t, "\n");
}

/* A line per profile from a file, and one for the random rails. */
static void inputs_lines(const ttb_sweep *s, text *t) {
  char a[32], b[32], spec[TTB_RAILS_TEXT];
  int k;
  for (k = 0; k < s->ninputs; k++) {
    const ttb_samples *d = &s->inputs[k].d.s;
    add(t, "# input %s from %s (%ld samples, x = %s to %s m; hash %s)\n", s->inputs[k].name,
        d->file, d->n, ttb_number_text(d->x[0], a, sizeof a),
        ttb_number_text(d->x[d->n - 1], b, sizeof b), s->inputs[k].hash);
  }
  if (s->rails)
    add(t, "# irregularity %s; x = %.10g to %.10g m; seed %s\n",
        ttb_rails_text(s->rails, spec, sizeof spec), s->rails_from,
        s->rails_from + s->rails_length,
        s->seed_axis >= 0 ? "of each point from the axis seed" : "the same at every point");
}

char *ttb_sweep_file_header(const ttb_sweep *s) {
  const ttb_model *m = s->m;
  text t;
  int a, k;
  if (!text_init(&t, 1024)) return NULL;
  add(&t, "# ttb sweep: model %s, hash %s\n", m->name, m->hash ? m->hash : "-");
  for (a = 0; a < s->naxes; a++) {
    const ttb_sweep_axis *ax = &s->axes[a];
    char num[32];
    add(&t, "# vary %s (%ld values", ax->text, ax->n);
    if (ax->report >= 0)
      add(&t, "; %s = %s %s at the base parameters", m->report_names[ax->report],
          ttb_number_text(ax->scale, num, sizeof num), m->report_units[ax->report]);
    add(&t, ")\n");
  }
  add(&t, "# set %s\n", s->overrides[0] ? s->overrides : "(the defaults)");
  for (k = 0; k < m->narg; k++) { /* the structural arguments the model was made with */
    char num[32];
    add(&t, "%s%s=%s%s", k ? ", " : "# arguments ", m->arg_names[k],
        ttb_number_text(m->arg_values[k], num, sizeof num), k + 1 < m->narg ? "" : "\n");
  }
  inputs_lines(s, &t);
  integrator_line(s, &t);
  for (a = 0; a < s->naxes; a++) {
    const ttb_sweep_axis *ax = &s->axes[a];
    if (ax->report >= 0) add(&t, "%s/%s [1],", ax->name, m->report_names[ax->report]);
    add(&t, "%s [%s]%s", ax->name, ax->unit, a + 1 < s->naxes || s->nstats ? "," : "");
  }
  for (k = 0; k < s->nstats; k++)
    add(&t, "%s [%s]%s", s->stats[k].name, s->stats[k].unit, k + 1 < s->nstats ? "," : "");
  add(&t, "\n");
  return t.s;
}

char *ttb_sweep_file_row(const ttb_sweep *s, long i, const double *stats) {
  text t;
  char num[32];
  int a, k;
  if (!text_init(&t, (size_t)(2 * s->naxes + s->nstats + 1) * FIELD)) return NULL;
  for (a = 0; a < s->naxes; a++) {
    const ttb_sweep_axis *ax = &s->axes[a];
    long j = ttb_sweep_index(s, i, a);
    if (ax->report >= 0) add(&t, "%s,", ttb_number_text(ax->factors[j], num, sizeof num));
    add(&t, "%s%s", ttb_number_text(ttb_sweep_value(s, a, j), num, sizeof num),
        a + 1 < s->naxes || s->nstats ? "," : "");
  }
  for (k = 0; k < s->nstats; k++) add(&t, "%.10g%s", stats[k], k + 1 < s->nstats ? "," : "");
  add(&t, "\n");
  return t.s;
}

/* The whole of file path into *buf, NUL-terminated; 1 when it does not exist. */
static int slurp(const char *path, char **buf, ttb_error *err) {
  if (access(path, F_OK) != 0 && errno == ENOENT) {
    *buf = NULL;
    return 1;
  }
  return (*buf = ttb_read_text(path, 1L << 30, "the sweep file to resume", err)) ? 0 : TTB_EIO;
}

/* The point whose row is line, its statistics into values; -1 with err naming
   the line when it is not a row of this sweep. */
static long row_point(const ttb_sweep *s, const char *path, long lineno, char *line,
                      double *values, ttb_error *err) {
  long i = 0, stride = 1;
  int a, k;
  char *field = line, *end;
  for (a = 0; a < s->naxes; a++) {
    const ttb_sweep_axis *ax = &s->axes[a];
    double x = ttb_strtod(field, &end);
    long j;
    if (end == field || (*end != ',' && *end != '\0')) break;
    for (j = 0; j < ax->n && ax->factors[j] != x; j++) {}
    if (j == ax->n) {
      ttb_fail(err, TTB_EINVAL, "%s:%ld: %s = %s is not a value of this sweep's grid", path,
               lineno, ax->name, field);
      return -1;
    }
    i += j * stride;
    stride *= ax->n;
    field = *end ? end + 1 : end;
    if (ax->report >= 0) { /* the value column after the factor */
      ttb_strtod(field, &end);
      if (end == field || *end != ',') break;
      field = end + 1;
    }
  }
  for (k = 0; a == s->naxes && k < s->nstats; k++) {
    values[k] = ttb_strtod(field, &end);
    if (end == field || !isfinite(values[k]) || (*end != ',' && *end != '\0')) break;
    field = *end ? end + 1 : end;
  }
  if (a < s->naxes || k < s->nstats || *field) {
    ttb_fail(err, TTB_EINVAL, "%s:%ld: not a row of this sweep (%d grid values and %d "
             "statistics expected)", path, lineno, s->naxes, s->nstats);
    return -1;
  }
  return i;
}

/* The header lines of buf against this sweep's; 0, or TTB_EINVAL naming the
   first line that differs. *body = where the rows start. */
static int same_sweep(const char *path, const char *buf, const char *want, const char **body,
                      ttb_error *err) {
  long lineno = 1;
  const char *p = buf, *q = want;
  while (*q) {
    size_t lp = strcspn(p, "\n"), lq = strcspn(q, "\n");
    if (lp != lq || memcmp(p, q, lq) != 0 || p[lp] != '\n')
      return ttb_fail(err, TTB_EINVAL, "%s holds another sweep: its line %ld, '%.*s', differs "
                      "from this sweep's '%.*s'; run without --resume to start afresh, or "
                      "write elsewhere (--out)", path, lineno, (int)(lp > 300 ? 300 : lp), p,
                      (int)(lq > 300 ? 300 : lq), q);
    p += lp + 1;
    q += lq + 1;
    lineno++;
  }
  *body = p;
  return 0;
}

/* Keeps the rows of buf, a file of this sweep; *valid = bytes of its whole lines. */
static int keep_rows(const ttb_sweep *s, const char *path, char *buf, const char *header,
                     char **rows, double *results, long *nkept, size_t *valid, FILE *log,
                     ttb_error *err) {
  const char *body = buf, *h;
  char *line;
  double *values = malloc(sizeof(double) * (size_t)(s->nstats + 1));
  long lineno = 1, i;
  int rc;
  if (!values) return ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
  if ((rc = same_sweep(path, buf, header, &body, err))) goto done;
  for (h = header; *h; h++) lineno += *h == '\n';
  *valid = (size_t)(body - buf);
  for (line = (char *)body; *line; line = buf + *valid, lineno++) {
    char *nl = strchr(line, '\n');
    size_t n;
    if (!nl) { /* a partial last line: the row being written when the run stopped */
      if (log) fprintf(log, "%s: dropped the partial last line %ld\n", path, lineno);
      break;
    }
    *nl = '\0';
    n = (size_t)(nl - line);
    if ((i = row_point(s, path, lineno, line, values, err)) < 0) {
      rc = TTB_EINVAL;
      break;
    }
    if (rows[i]) {
      rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: point %ld appears twice", path, lineno, i + 1);
      break;
    }
    if (!(rows[i] = malloc(n + 2))) {
      rc = ttb_fail(err, TTB_ENOMEM, "out of memory reading %s", path);
      break;
    }
    memcpy(rows[i], line, n);
    memcpy(rows[i] + n, "\n", 2);
    if (results) memcpy(results + i * s->nstats, values, sizeof(double) * (size_t)s->nstats);
    (*nkept)++;
    *valid = (size_t)(nl + 1 - buf);
  }
done:
  free(values);
  return rc;
}

/* mkdir -p of the folder of path. */
static int make_folder(const char *path, ttb_error *err) {
  const char *slash = strrchr(path, '/');
  char *dir;
  int rc;
  if (!slash || slash == path) return 0;
  if (!(dir = malloc((size_t)(slash - path) + 1)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory");
  memcpy(dir, path, (size_t)(slash - path));
  dir[slash - path] = '\0';
  rc = ttb_mkdirs(dir, err);
  free(dir);
  return rc;
}

int ttb_sweep_file_open(const ttb_sweep *s, const char *path, int resume, char **rows,
                        double *results, long *nkept, int *fd, FILE *log, ttb_error *err) {
  char *header = ttb_sweep_file_header(s), *buf = NULL;
  size_t valid = 0;
  int rc = 0, fresh = 1;
  *nkept = 0;
  *fd = -1;
  if (!header) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  if ((rc = make_folder(path, err))) {
    free(header);
    return rc;
  }
  if (resume && (rc = slurp(path, &buf, err)) == 0) {
    fresh = 0;
    rc = keep_rows(s, path, buf, header, rows, results, nkept, &valid, log, err);
  } else if (rc == 1) {
    if (log) fprintf(log, "%s: nothing to resume, starting afresh\n", path);
    rc = 0;
  }
  if (rc == 0 && fresh) {
    ttb_atomic a;
    if ((rc = ttb_atomic_open(&a, path, err)) == 0) {
      fputs(header, a.fp);
      rc = ttb_atomic_commit(&a, err);
    }
  }
  if (rc == 0 && ((*fd = open(path, O_WRONLY | O_APPEND)) < 0 ||
                  (!fresh && ftruncate(*fd, (off_t)valid) != 0)))
    rc = ttb_fail(err, TTB_EIO, "cannot append to %s: %s", path, strerror(errno));
  free(header);
  free(buf);
  return rc;
}

int ttb_sweep_file_append(int fd, const char *path, const char *row, ttb_error *err) {
  size_t len = strlen(row);
  ssize_t n = write(fd, row, len);
  if (n != (ssize_t)len)
    return ttb_fail(err, TTB_EIO, "cannot append to %s: %s", path,
                    n < 0 ? strerror(errno) : "short write (disk full?)");
  return 0;
}

int ttb_sweep_file_finish(const ttb_sweep *s, const char *path, char *const *rows,
                          ttb_error *err) {
  char *header = ttb_sweep_file_header(s);
  ttb_atomic a;
  long i;
  int rc;
  if (!header) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  if ((rc = ttb_atomic_open(&a, path, err)) == 0) {
    fputs(header, a.fp);
    for (i = 0; i < s->npoints; i++)
      if (rows[i]) fputs(rows[i], a.fp);
    rc = ttb_atomic_commit(&a, err);
  }
  free(header);
  return rc;
}
