/* ttb_sweep_montecarlo_plot.c: a Monte Carlo's figures: mean, mean +- std
   and the 95 % quantile against an axis, or the histogram over the seeds. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_sweep_montecarlo.h"
#include "ttb_sweep_plot.h"

#define MIN_BINS 5
#define MAX_BINS 40

typedef struct figure {
  ttb_panel panel;
  ttb_curve *curves;
  double *xy;
  char (*labels)[TTB_SWEEP_LABEL];
  char title[TTB_SWEEP_LABEL], xlabel[TTB_SWEEP_LABEL], ylabel[TTB_SWEEP_LABEL];
} figure;

static void figure_free(figure *f) {
  free(f->curves);
  free(f->xy);
  free(f->labels);
}

static int figure_alloc(figure *f, int ncurves, long npoints, ttb_error *err) {
  memset(f, 0, sizeof *f);
  f->curves = calloc((size_t)ncurves, sizeof *f->curves);
  f->xy = malloc(sizeof(double) * 2 * (size_t)npoints);
  f->labels = calloc((size_t)ncurves, sizeof *f->labels);
  if (!f->curves || !f->xy || !f->labels) {
    figure_free(f);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for a Monte Carlo figure");
  }
  f->panel.curves = f->curves;
  f->panel.ncurves = ncurves;
  f->panel.title = f->title, f->panel.xlabel = f->xlabel, f->panel.ylabel = f->ylabel;
  return 0;
}

/* Curve c of f: n points from xy, its style, colour and label (NULL: none). */
static void curve(figure *f, int c, double *xy, long n, ttb_curve_style style, int colour,
                  const char *label) {
  ttb_curve *cv = &f->curves[c];
  cv->x = xy, cv->y = xy + 1, cv->n = n, cv->stride = 2, cv->style = style, cv->colour = colour;
  if (label) snprintf(f->labels[c], sizeof f->labels[c], "%s", label), cv->label = f->labels[c];
}

/* The first axis other than the seed's with more than one value, or -1. */
static int x_axis(const ttb_sweep *s) {
  int a;
  for (a = 0; a < s->naxes; a++)
    if (a != s->seed_axis && s->axes[a].n > 1) return a;
  return -1;
}

/* Statistic k against axis xa: per combination c of the remaining axes,
   mean, mean - std, mean + std and q95 (curves 4 c .. 4 c + 3). */
static int against(const ttb_sweep *s, const ttb_montecarlo *mc, int k, int xa, figure *f,
                   ttb_error *err) {
  const ttb_sweep_axis *x = &s->axes[xa];
  const long nx = x->n, ncomb = mc->ngroups / nx;
  long g;
  int c, q, rc;
  if ((rc = figure_alloc(f, (int)(4 * ncomb), 4 * mc->ngroups, err))) return rc;
  for (c = 0; c < ncomb; c++) {
    static const char *const what[4] = {"mean", "mean ± std", NULL, "95 % quantile"};
    static const ttb_curve_style style[4] = {TTB_CURVE_SOLID, TTB_CURVE_DASHED, TTB_CURVE_DASHED,
                                             TTB_CURVE_POINTS};
    char label[TTB_SWEEP_LABEL], with[TTB_SWEEP_LABEL / 2];
    ttb_sweep_label_except(s, ttb_montecarlo_point(s, (long)c * nx, 0), xa + 1, s->seed_axis,
                           with, sizeof with);
    for (q = 0; q < 4; q++) {
      if (what[q]) snprintf(label, sizeof label, "%s%s%s", what[q], with[0] ? ", " : "", with);
      curve(f, 4 * c + q, f->xy + 2 * nx * (4 * c + q), nx, style[q], c + 1,
            what[q] ? label : NULL);
    }
  }
  for (g = 0; g < mc->ngroups; g++) { /* g = j + nx c: the axes before xa have one value */
    const long j = g % nx, comb = g / nx, cm = g * mc->nstats + k;
    for (q = 0; q < 4; q++) {
      double *p = f->xy + 2 * (nx * (4 * comb + q) + j);
      p[0] = x->report >= 0 ? x->factors[j] : ttb_sweep_value(s, xa, j);
      p[1] = q == 0 ? mc->mean[cm] : q == 1 ? mc->mean[cm] - mc->sd[cm]
           : q == 2 ? mc->mean[cm] + mc->sd[cm] : mc->q95[cm];
    }
  }
  ttb_sweep_axis_label(s, x, f->xlabel, sizeof f->xlabel);
  snprintf(f->ylabel, sizeof f->ylabel, "%s [%s]", s->stats[k].name, s->stats[k].unit);
  snprintf(f->title, sizeof f->title, "%s: %s over %ld seeds", s->m->name, s->stats[k].name,
           mc->nseeds);
  return 0;
}

/* The histogram of statistic k of the one group, with its mean, mean +- std
   and q95 as vertical lines. */
static int histogram(const ttb_sweep *s, const ttb_montecarlo *mc, int k, figure *f,
                     ttb_error *err) {
  const long n = mc->nseeds;
  const double *x = mc->values + (long)k * n; /* sorted */
  const double m = mc->mean[k], sd = mc->sd[k], q = mc->q95[k];
  const double lines[4] = {m, m - sd, m + sd, q};
  long bins = (long)ceil(sqrt((double)n)), b, i, top = 0, *count;
  double lo = x[0], hi = x[n - 1], w, *p;
  int rc, c;
  if (bins < MIN_BINS) bins = MIN_BINS;
  if (bins > MAX_BINS) bins = MAX_BINS;
  if (!(hi > lo)) lo -= fmax(fabs(lo), 1e-300) * 0.5, hi += fmax(fabs(hi), 1e-300) * 0.5;
  w = (hi - lo) / (double)bins;
  if (!(count = calloc((size_t)bins, sizeof *count)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for a histogram");
  for (i = 0; i < n; i++) {
    b = (long)((x[i] - lo) / w);
    count[b < bins ? b : bins - 1]++;
  }
  for (b = 0; b < bins; b++) top = count[b] > top ? count[b] : top;
  if ((rc = figure_alloc(f, 5, 2 * bins + 2 + 8, err))) {
    free(count);
    return rc;
  }
  p = f->xy;
  for (b = 0; b <= bins; b++) { /* the steps: up and down at each edge */
    p[4 * b] = p[4 * b + 2] = lo + (double)b * w;
    p[4 * b + 1] = b > 0 ? (double)count[b - 1] : 0.0;
    p[4 * b + 3] = b < bins ? (double)count[b] : 0.0;
  }
  curve(f, 0, p, 2 * bins + 2, TTB_CURVE_SOLID, 1, "seeds per bin");
  for (c = 0; c < 4; c++) {
    static const char *const what[4] = {"mean", "mean ± std", NULL, "95 % quantile"};
    double *v = f->xy + 2 * (2 * bins + 2) + 4 * c;
    v[0] = v[2] = lines[c], v[1] = 0.0, v[3] = (double)top;
    curve(f, 1 + c, v, 2, c == 0 ? TTB_CURVE_SOLID : TTB_CURVE_DASHED, c == 0 ? 2 : c < 3 ? 3 : 4,
          what[c]);
  }
  free(count);
  snprintf(f->xlabel, sizeof f->xlabel, "%s [%s]", s->stats[k].name, s->stats[k].unit);
  snprintf(f->ylabel, sizeof f->ylabel, "seeds");
  snprintf(f->title, sizeof f->title, "%s: %s over %ld seeds (%s)", s->m->name, s->stats[k].name,
           n, s->axes[s->seed_axis].text);
  return 0;
}

int ttb_montecarlo_plot(const ttb_sweep *s, const ttb_montecarlo *mc, const char *dir,
                        const char *name, FILE *log, ttb_error *err) {
  const int xa = x_axis(s);
  int k, rc = 0, none = 0;
  for (k = 0; k < s->nstats && rc == 0 && !none; k++) {
    figure f;
    char path[4096];
    ttb_sweep_png_path(dir, name, "montecarlo", s->stats[k].name, path, sizeof path);
    rc = xa >= 0 ? against(s, mc, k, xa, &f, err) : histogram(s, mc, k, &f, err);
    if (rc) break;
    rc = ttb_sweep_figure(path, &f.panel, log, &none, err);
    figure_free(&f);
  }
  return rc;
}
