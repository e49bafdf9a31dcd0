/* ttb_figure.c: multi-panel figures, each curve decimated to the panel's
   pixel columns (ttb_decimate.h). */
#include "ttb_figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_decimate.h"
#include "ttb_gnuplot.h"

#define PANEL_WIDTH 560  /* pixels */
#define PANEL_HEIGHT 400
#define TITLE_HEIGHT 40

typedef struct figure {
  const ttb_panel *panels;
  int npanels, columns, rows;
  const char *title;
  unsigned char *keep; /* flags for the longest curve */
} figure;

/* `set <what> 'text'`, or `unset <what>` for NULL text. */
static void set_text(FILE *gp, const char *what, const char *text) {
  if (!text) {
    fprintf(gp, "unset %s\n", what);
    return;
  }
  fprintf(gp, "set %s ", what);
  ttb_gnuplot_string(gp, text);
  fputc('\n', gp);
}

/* The x range [*lo, *hi] of panel pn's curves (gnuplot's, autoscale xfix). */
static void x_range(const ttb_panel *pn, double *lo, double *hi) {
  int c;
  long i;
  *lo = INFINITY, *hi = -INFINITY;
  for (c = 0; c < pn->ncurves; c++) {
    const ttb_curve *cv = &pn->curves[c];
    long s = cv->stride > 0 ? cv->stride : 1;
    for (i = 0; i < cv->n; i++) *lo = fmin(*lo, cv->x[i * s]), *hi = fmax(*hi, cv->x[i * s]);
  }
}

/* Curve c of panel p, decimated over [lo, hi], as the datablock $d<p>_<c>. */
static void write_curve(FILE *gp, const figure *f, int p, int c, double lo, double hi) {
  const ttb_curve *cv = &f->panels[p].curves[c];
  long s = cv->stride > 0 ? cv->stride : 1, i;
  memset(f->keep, 0, (size_t)cv->n);
  ttb_decimate_mark(cv->n, cv->x, cv->y, s, lo, hi, PANEL_WIDTH, f->keep);
  fprintf(gp, "$d%d_%d << EOD\n", p, c);
  for (i = 0; i < cv->n; i++)
    if (f->keep[i]) fprintf(gp, "%.10g %.10g\n", cv->x[i * s], cv->y[i * s]);
  fputs("EOD\n", gp);
}

static void write_script(FILE *gp, const void *ctx) {
  const figure *f = ctx;
  int p, c;
  for (p = 0; p < f->npanels; p++) {
    double lo, hi;
    x_range(&f->panels[p], &lo, &hi);
    for (c = 0; c < f->panels[p].ncurves; c++) write_curve(gp, f, p, c, lo, hi);
  }
  fprintf(gp, "set multiplot layout %d,%d", f->rows, f->columns);
  if (f->title) {
    fputs(" title ", gp);
    ttb_gnuplot_string(gp, f->title);
    fputs(" font ',12'", gp);
  }
  fputs("\nset grid\nset autoscale xfix\nset key below horizontal samplen 3\n", gp);
  /* curve colours in the paper's order (its figures: red, green, blue, magenta, cyan) */
  fputs("set linetype 1 lc rgb '#d62728'\nset linetype 2 lc rgb '#2ca02c'\n"
        "set linetype 3 lc rgb '#1f4fd6'\nset linetype 4 lc rgb '#c51bc5'\n"
        "set linetype 5 lc rgb '#17becf'\nset linetype cycle 5\n", gp);
  for (p = 0; p < f->npanels; p++) {
    const ttb_panel *pn = &f->panels[p];
    set_text(gp, "title", pn->title);
    set_text(gp, "xlabel", pn->xlabel);
    set_text(gp, "ylabel", pn->ylabel);
    fputs("plot", gp);
    for (c = 0; c < pn->ncurves; c++) {
      static const char *const styles[] = {"lines lw 1.5 dt %d", "lines lw 1.5 dt 1",
                                           "lines lw 1.5 dt 2", "points pt 7 ps 0.5",
                                           "points pt 7 ps 0.4 lc rgb '#909090'"};
      fprintf(gp, "%s $d%d_%d using 1:2 with ", c ? "," : "", p, c);
      fprintf(gp, styles[pn->curves[c].style], c % 5 + 1);
      if (pn->curves[c].colour > 0 && pn->curves[c].style != TTB_CURVE_DATA)
        fprintf(gp, " lc %d", (pn->curves[c].colour - 1) % 5 + 1);
      fputc(' ', gp);
      if (pn->curves[c].label) {
        fputs("title ", gp);
        ttb_gnuplot_string(gp, pn->curves[c].label);
      } else {
        fputs("notitle", gp);
      }
    }
    fputc('\n', gp);
  }
  fputs("unset multiplot\n", gp);
}

int ttb_figure(const char *path, const ttb_panel *panels, int npanels, int columns,
               const char *title, ttb_error *err) {
  figure f;
  long longest = 0;
  int p, c, rc;
  if (npanels < 1 || columns < 1)
    return ttb_fail(err, TTB_EINVAL, "figure %s: %d panels in %d columns", path, npanels,
                    columns);
  for (p = 0; p < npanels; p++) {
    if (panels[p].ncurves < 1)
      return ttb_fail(err, TTB_EINVAL, "figure %s: panel %d has no curves", path, p + 1);
    for (c = 0; c < panels[p].ncurves; c++)
      if (panels[p].curves[c].n < 1)
        return ttb_fail(err, TTB_EINVAL, "figure %s: panel %d, curve %d has no points", path,
                        p + 1, c + 1);
      else if ((unsigned)panels[p].curves[c].style > TTB_CURVE_DATA)
        return ttb_fail(err, TTB_EINVAL, "figure %s: panel %d, curve %d has no style %d", path,
                        p + 1, c + 1, (int)panels[p].curves[c].style);
      else if (panels[p].curves[c].n > longest)
        longest = panels[p].curves[c].n;
  }
  f.panels = panels;
  f.npanels = npanels;
  f.columns = columns < npanels ? columns : npanels;
  f.rows = (npanels + f.columns - 1) / f.columns;
  f.title = title;
  if (!(f.keep = malloc((size_t)longest)))
    return ttb_fail(err, TTB_ENOMEM, "figure %s: out of memory for %ld points", path, longest);
  rc = ttb_gnuplot_png(path, PANEL_WIDTH * f.columns,
                       PANEL_HEIGHT * f.rows + (title ? TITLE_HEIGHT : 0), 10, write_script, &f,
                       err);
  free(f.keep);
  return rc;
}
