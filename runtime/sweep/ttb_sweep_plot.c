/* ttb_sweep_plot.c: a sweep's statistics as curves against its first axis. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sweep_plot.h"

#include <stdlib.h>
#include <string.h>

int ttb_sweep_panel_make(const ttb_sweep *s, const double *results, int k, ttb_sweep_panel *p,
                         ttb_error *err) {
  const ttb_sweep_axis *x = &s->axes[0];
  const ttb_sweep_stat *st = &s->stats[k];
  long ncurves = s->npoints / x->n, c, j;
  memset(p, 0, sizeof *p);
  p->curves = calloc((size_t)ncurves, sizeof *p->curves);
  p->labels = calloc((size_t)ncurves, sizeof *p->labels);
  p->xy = malloc(sizeof(double) * 2 * (size_t)s->npoints);
  if (!p->curves || !p->labels || !p->xy) {
    ttb_sweep_panel_free(p);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the plot of %s", st->name);
  }
  for (c = 0; c < ncurves; c++) {
    double *xy = p->xy + 2 * c * x->n;
    for (j = 0; j < x->n; j++) {
      xy[2 * j] = x->report >= 0 ? x->factors[j] : x->factors[j] * x->scale;
      xy[2 * j + 1] = results[(c * x->n + j) * s->nstats + k];
    }
    ttb_sweep_label(s, c * x->n, 1, p->labels[c], sizeof p->labels[c]);
    p->curves[c].label = s->naxes > 1 ? p->labels[c] : NULL;
    p->curves[c].x = xy;
    p->curves[c].y = xy + 1;
    p->curves[c].n = x->n;
    p->curves[c].stride = 2;
  }
  ttb_sweep_axis_label(s, x, p->xlabel, sizeof p->xlabel);
  snprintf(p->ylabel, sizeof p->ylabel, "%s [%s]", st->name, st->unit);
  snprintf(p->title, sizeof p->title, "%s: %s", s->m->name, st->name);
  p->panel.title = p->title;
  p->panel.xlabel = p->xlabel;
  p->panel.ylabel = p->ylabel;
  p->panel.curves = p->curves;
  p->panel.ncurves = (int)ncurves;
  return 0;
}

const char *ttb_sweep_axis_label(const ttb_sweep *s, const ttb_sweep_axis *x, char *buf,
                                 size_t size) {
  if (x->report >= 0) snprintf(buf, size, "%s / %s", x->name, s->m->report_names[x->report]);
  else snprintf(buf, size, "%s [%s]", x->name, x->unit);
  return buf;
}

void ttb_sweep_panel_free(ttb_sweep_panel *p) {
  free(p->curves);
  free(p->labels);
  free(p->xy);
  memset(p, 0, sizeof *p);
}

void ttb_sweep_png_path(const char *dir, const char *name, const char *kind, const char *stat,
                        char *buf, size_t size) {
  char part[TTB_SWEEP_TEXT + 16];
  size_t n = 0;
  for (; *stat && n + 5 < sizeof part; stat++) {
    if (*stat == '@') memcpy(part + n, "_at_", 4), n += 4;
    else part[n++] = *stat == ':' ? '_' : *stat;
  }
  part[n] = '\0';
  snprintf(buf, size, "%s/%s_%s_%s.png", dir, name, kind, part);
}

int ttb_sweep_plot(const ttb_sweep *s, const double *results, const char *dir,
                   const char *name, FILE *log, ttb_error *err) {
  int k, rc = 0, none = 0;
  for (k = 0; k < s->nstats && rc == 0 && !none; k++) {
    ttb_sweep_panel p;
    char path[4096];
    ttb_sweep_png_path(dir, name, "sweep", s->stats[k].name, path, sizeof path);
    if ((rc = ttb_sweep_panel_make(s, results, k, &p, err))) break;
    rc = ttb_sweep_figure(path, &p.panel, log, &none, err);
    ttb_sweep_panel_free(&p);
  }
  return rc;
}

int ttb_sweep_figure(const char *path, const ttb_panel *panel, FILE *log, int *none,
                     ttb_error *err) {
  int rc = ttb_figure(path, panel, 1, 1, NULL, err);
  if (rc == TTB_ENOGNUPLOT) {
    if (log) fprintf(log, "warning: %s; no plots\n", err ? err->msg : "gnuplot not found");
    ttb_error_clear(err);
    *none = 1;
    return 0;
  }
  if (rc == 0 && log) fprintf(log, "wrote %s\n", path);
  return rc;
}
