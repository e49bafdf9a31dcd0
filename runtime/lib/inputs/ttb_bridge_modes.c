/* ttb_bridge_modes.c: a modal bridge's frequencies, masses, damping ratios
   and shapes from files (ttb_bridge_modes.h). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_bridge_modes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_profile.h"
#include "ttb_table.h"

#define MAX_MODES 10000
#define MAX_LINES 64

/* The bridge's modes and rail lines in the model. */
typedef struct bridge {
  const ttb_model *m;
  const char *name;
  int modes;                 /* parameters NAME_f1 .. NAME_f<modes> */
  int nline;
  const char *line[MAX_LINES]; /* the LINE of inputs NAME_<LINE>_phi1 (into input_names) */
  size_t line_len[MAX_LINES];
} bridge;

static int has_param(const ttb_model *m, const char *name) {
  int i;
  for (i = 0; i < m->np; i++)
    if (strcmp(m->param_names[i], name) == 0) return 1;
  return 0;
}

static int find_bridge(const ttb_model *m, const char *name, bridge *b, ttb_error *err) {
  char pname[300];
  size_t n = strlen(name);
  int k;
  memset(b, 0, sizeof *b);
  b->m = m, b->name = name;
  for (;;) {
    snprintf(pname, sizeof pname, "%s_f%d", name, b->modes + 1);
    if (b->modes >= MAX_MODES || !has_param(m, pname)) break;
    b->modes++;
  }
  for (k = 0; k < m->ninput && b->nline < MAX_LINES; k++) {
    const char *in = m->input_names[k], *tail;
    size_t len = strlen(in);
    if (strncmp(in, name, n) != 0 || in[n] != '_' || len < n + 7) continue;
    tail = in + len - 5;
    if (strcmp(tail, "_phi1") != 0) continue;
    b->line[b->nline] = in + n + 1;
    b->line_len[b->nline++] = (size_t)(tail - (in + n + 1));
  }
  if (!b->modes || !b->nline)
    return ttb_fail(err, TTB_EINVAL, "model %s has no bridge '%s' given by modes (parameters "
                    "%s_f1, ... and inputs %s_<LINE>_phi1, ...: models/ttb/modal_bridge.lua)",
                    m->name, name, name, name);
  return 0;
}

/* The modes file's columns: the mode's number (no unit), then the values. */
static const char *const col_name[] = {"mode", "f", "m", "zeta"};
static const char *const col_unit[] = {"", "Hz", "kg", "1"};
static const char *const col_what[] = {"number", "natural frequency", "modal mass",
                                       "damping ratio"};
/* The range of each value: a bridge's modes lie between a slow swing and
   the kilohertz of its rails; beyond these the modal stiffness
   (2 pi f)^2 m is 0 or beyond a double to the solvers, and the run fails
   for a cause it cannot name. Shapes scaled to 1 give masses of about half
   the deck's; mass-normalised ones 1 kg. */
static const double col_lo[] = {0, 1e-3, 1e-3, 0}, col_hi[] = {0, 1e5, 1e12, 1};

/* Column i of the modes file in t, or TTB_EINVAL naming the header. */
static int column(const ttb_table *t, int i, ttb_error *err) {
  int c = ttb_table_column(t, col_name[i]), rc;
  if (c < 0)
    return ttb_fail(err, TTB_EINVAL, "%s:%ld: no column for the %s of each mode: a mode file has "
                    "'mode, f [Hz], m [kg], zeta [1]'", t->file, t->header_line, col_what[i]);
  if (i > 0 && (rc = ttb_table_check_unit(t, c, col_unit[i], col_what[i], err))) return rc;
  return c;
}

/* The modes file: f, m, zeta of each mode into the instance; *n modes. */
static int read_modes(ttb_instance *in, const bridge *b, const char *path, int *n,
                      ttb_error *err) {
  ttb_table t;
  int c[4], i, rc;
  long r;
  if ((rc = ttb_table_read(path, &t, err))) return rc;
  for (i = 0; i < 4; i++)
    if ((c[i] = column(&t, i, err)) < 0) {
      rc = c[i];
      goto done;
    }
  if (t.nrow == 0) {
    rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: no modes: one row per mode follows the header", path,
                  t.header_line);
    goto done;
  }
  for (r = 0; r < t.nrow; r++) {
    double v[4];
    char where[600], pname[300];
    for (i = 0; i < 4; i++)
      if ((rc = ttb_table_number(&t, r, c[i], &v[i], err))) goto done;
    if (v[0] != (double)(r + 1)) {
      rc = ttb_fail(err, TTB_EINVAL, "%s: mode %.10g where mode %ld belongs: the modes are "
                    "numbered 1, 2, ... in order", ttb_table_where(&t, r, c[0], where, sizeof where),
                    v[0], r + 1);
      goto done;
    }
    if (r + 1 > b->modes) {
      rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: mode %ld, but bridge %s of model %s has %d modes: "
                    "give at most %d, or build the model with more", path, t.line[r], r + 1,
                    b->name, b->m->name, b->modes, b->modes);
      goto done;
    }
    for (i = 1; i < 4; i++) {
      if (i < 3 ? !(v[i] > 0) : !(v[i] >= 0 && v[i] < 1)) {
        rc = ttb_fail(err, TTB_EINVAL, "%s: %s %.10g%s%s %s", ttb_table_where(&t, r, c[i], where,
                      sizeof where), col_what[i], v[i], i < 3 ? " " : "", i < 3 ? col_unit[i] : "",
                      i < 3 ? "must be positive" : "must lie in [0, 1)");
        goto done;
      }
      if (i < 3 && !(v[i] >= col_lo[i] && v[i] <= col_hi[i])) {
        rc = ttb_fail(err, TTB_EINVAL, "%s: %s %.10g %s is beyond what a bridge's mode can be: "
                      "give %g to %g %s", ttb_table_where(&t, r, c[i], where, sizeof where),
                      col_what[i], v[i], col_unit[i], col_lo[i], col_hi[i], col_unit[i]);
        goto done;
      }
      snprintf(pname, sizeof pname, "%s_%s%ld", b->name, col_name[i], r + 1);
      if ((rc = ttb_instance_set(in, pname, v[i], err))) goto done;
    }
  }
  *n = (int)t.nrow;
done:
  ttb_table_free(&t);
  return rc;
}

/* Line index and mode of a shape column "LINE_MODE", or -1. */
static int shape_column(const bridge *b, const char *name, int *mode) {
  const char *us = strrchr(name, '_');
  char *end;
  long j;
  int l;
  if (!us || us == name || !us[1]) return -1;
  j = strtol(us + 1, &end, 10);
  if (*end != '\0' || j < 1 || j > MAX_MODES) return -1;
  for (l = 0; l < b->nline; l++)
    if (b->line_len[l] == (size_t)(us - name) && strncmp(b->line[l], name, b->line_len[l]) == 0) {
      *mode = (int)j;
      return l;
    }
  return -1;
}

/* The shapes file: every column checked, each (line, mode <= n) attached. */
static int read_shapes(ttb_instance *in, const bridge *b, const char *path, int n,
                       const char *modes_path, ttb_error *err) {
  ttb_table t;
  char where[600], name[300], lines[400] = "";
  size_t at = 0;
  int c, l, j, rc;
  for (l = 0; l < b->nline && at < sizeof lines; l++)
    at += (size_t)snprintf(lines + at, sizeof lines - at, "%s%.*s", l ? ", " : "",
                           (int)b->line_len[l], b->line[l]);
  if ((rc = ttb_table_read(path, &t, err))) return rc;
  for (c = 1; c < t.ncol; c++) {
    l = shape_column(b, ttb_table_name(&t, c, name, sizeof name), &j);
    if (l < 0) {
      rc = ttb_fail(err, TTB_EINVAL, "%s: not a shape column: call it LINE_MODE, e.g. %.*s_1 "
                    "(the lines of bridge %s: %s)", ttb_table_where(&t, -1, c, where, sizeof where),
                    (int)b->line_len[0], b->line[0], b->name, lines);
      goto done;
    }
    if (j > n) {
      rc = ttb_fail(err, TTB_EINVAL, "%s: a shape of mode %d, but %s lists %d mode%s",
                    ttb_table_where(&t, -1, c, where, sizeof where), j, modes_path, n,
                    n == 1 ? "" : "s");
      goto done;
    }
  }
  for (l = 0; l < b->nline; l++)
    for (j = 1; j <= b->modes; j++) {
      char input[300], what[400];
      ttb_profile_data d;
      snprintf(input, sizeof input, "%s_%.*s_phi%d", b->name, (int)b->line_len[l], b->line[l], j);
      if (j > n) {
        if ((rc = ttb_instance_attach_samples(in, input, NULL, err))) goto done;
        continue;
      }
      snprintf(name, sizeof name, "%.*s_%d", (int)b->line_len[l], b->line[l], j);
      if ((c = ttb_table_column(&t, name)) < 1) {
        rc = ttb_fail(err, TTB_EINVAL, "%s:%ld: no column for the shape of mode %d along line "
                      "%.*s: call it '%s [1]' (%s lists %d modes)", path, t.header_line, j,
                      (int)b->line_len[l], b->line[l], name, modes_path, n);
        goto done;
      }
      snprintf(what, sizeof what, "the shape of mode %d along line %.*s", j, (int)b->line_len[l],
               b->line[l]);
      if ((rc = ttb_profile_from_table(&t, c, what, "1", &d, err))) goto done;
      rc = ttb_instance_attach_shape(in, input, &d.s, err);
      ttb_profile_data_free(&d);
      if (rc) goto done;
    }
done:
  ttb_table_free(&t);
  return rc;
}

int ttb_instance_attach_modes(ttb_instance *in, const char *name, const char *modes_path,
                              const char *shapes_path, ttb_error *err) {
  bridge b;
  int n = 0, rc;
  if ((rc = find_bridge(in->model, name, &b, err)) ||
      (rc = read_modes(in, &b, modes_path, &n, err)))
    return rc;
  return read_shapes(in, &b, shapes_path, n, modes_path, err);
}

int ttb_instance_modes_assign(ttb_instance *in, const char *assignment, ttb_error *err) {
  const char *eq = strchr(assignment, '='), *comma = eq ? strchr(eq, ',') : NULL;
  char name[256], modes[4096];
  if (!eq || eq == assignment || !comma || comma == eq + 1 || !comma[1] || strchr(comma + 1, ',') ||
      (size_t)(eq - assignment) >= sizeof name || (size_t)(comma - eq) >= sizeof modes)
    return ttb_fail(err, TTB_EINVAL, "modes '%.200s': expected NAME=MODES.csv,SHAPES.csv, e.g. "
                    "bridge=modes.csv,shapes.csv", assignment);
  snprintf(name, sizeof name, "%.*s", (int)(eq - assignment), assignment);
  snprintf(modes, sizeof modes, "%.*s", (int)(comma - eq - 1), eq + 1);
  return ttb_instance_attach_modes(in, name, modes, comma + 1, err);
}

int ttb_bridge_modes_param(const char *bridge, const char *param) {
  size_t n = strlen(bridge);
  int i;
  if (strncmp(param, bridge, n) != 0 || param[n] != '_') return 0;
  param += n + 1;
  for (i = 1; i < 4; i++) {
    size_t len = strlen(col_name[i]);
    const char *j = param + len;
    if (strncmp(param, col_name[i], len) == 0 && *j >= '1' && *j <= '9' &&
        j[strspn(j, "0123456789")] == '\0')
      return 1;
  }
  return 0;
}

/* TTB_EINVAL naming the first value of d that read_modes would refuse (a
   frequency or mass outside what a modes file holds: col_lo, col_hi; a
   damping ratio outside [0, 1)), or a shape value that is not finite, or a
   line twice. */
static int writable(const ttb_bridge_modal_data *d, const double *x, long nx, ttb_error *err) {
  long i;
  int j, l;
  for (j = 0; j < d->n; j++) {
    if (!(d->f[j] >= col_lo[1] && d->f[j] <= col_hi[1] && d->m[j] >= col_lo[2] &&
          d->m[j] <= col_hi[2]))
      return ttb_fail(err, TTB_EINVAL, "mode %d: f = %g Hz, m = %g kg is beyond what a modes "
                      "file holds (f %g to %g Hz, m %g to %g kg): fewer modes, or a stiffer or "
                      "lighter bridge; not written", j + 1, d->f[j], d->m[j], col_lo[1], col_hi[1],
                      col_lo[2], col_hi[2]);
    if (!(d->zeta[j] >= 0 && d->zeta[j] < 1))
      return ttb_fail(err, TTB_EINVAL, "mode %d: %s %g does not lie in [0, 1): not written", j + 1,
                      col_what[3], d->zeta[j]);
  }
  for (l = 0; l < d->nlines; l++)
    for (j = 0; j < l; j++)
      if (strcmp(d->lines[j], d->lines[l]) == 0)
        return ttb_fail(err, TTB_EINVAL, "line %s is given twice", d->lines[l]);
  for (l = 0; l < d->nlines; l++)
    for (j = 0; j < d->n; j++)
      for (i = 0; i < nx; i++)
        if (!isfinite(d->shape(d->ctx, l, j, x[i])))
          return ttb_fail(err, TTB_EINVAL, "the shape of mode %d along line %s at x = %g m is not "
                          "a finite number: not written", j + 1, d->lines[l], x[i]);
  return 0;
}

int ttb_bridge_modes_write(const char *modes_path, const char *shapes_path,
                           const ttb_bridge_modal_data *d, const double *x, long nx,
                           const char *comment, ttb_error *err) {
  ttb_atomic a;
  long i;
  int j, l, rc;
  if ((rc = writable(d, x, nx, err)) || (rc = ttb_atomic_open(&a, modes_path, err))) return rc;
  if (comment) fprintf(a.fp, "# %s\n", comment);
  fputs("mode, f [Hz], m [kg], zeta [1]\n", a.fp);
  for (j = 0; j < d->n; j++)
    fprintf(a.fp, "%d, %.17g, %.17g, %.17g\n", j + 1, d->f[j], d->m[j], d->zeta[j]);
  if ((rc = ttb_atomic_commit(&a, err)) || (rc = ttb_atomic_open(&a, shapes_path, err))) return rc;
  if (comment) fprintf(a.fp, "# %s\n", comment);
  fputs("x [m]", a.fp);
  for (l = 0; l < d->nlines; l++)
    for (j = 0; j < d->n; j++) fprintf(a.fp, ", %s_%d [1]", d->lines[l], j + 1);
  fputc('\n', a.fp);
  for (i = 0; i < nx; i++) {
    fprintf(a.fp, "%.17g", x[i]);
    for (l = 0; l < d->nlines; l++)
      for (j = 0; j < d->n; j++) fprintf(a.fp, ", %.17g", d->shape(d->ctx, l, j, x[i]));
    fputc('\n', a.fp);
  }
  return ttb_atomic_commit(&a, err);
}
