/* ttb_plot.c: one panel per output over t, each curve decimated to the
   panel's pixel columns (ttb_decimate.h): drawn alike, read fast. */
#include "ttb_plot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_decimate.h"
#include "ttb_gnuplot.h"

#define PANEL_WIDTH 640 /* pixels */
#define PANEL_HEIGHT 220
#define TITLE_HEIGHT 60

typedef struct plot {
  const ttb_history *r;
  const int *cols; /* NULL: every column */
  int n, nrows, ncolumns;
  const char *title;
  unsigned char *keep; /* r->nrow flags */
} plot;

/* Panel k's curve, decimated, as the datablock $d<k>. */
static void write_curve(FILE *gp, const plot *pl, int k) {
  const ttb_history *r = pl->r;
  const int j = pl->cols ? pl->cols[k] : k;
  long i;
  memset(pl->keep, 0, (size_t)r->nrow);
  if (r->nrow > 0)
    ttb_decimate_mark(r->nrow, &TTB_HISTORY_AT(r, 0, -1), &TTB_HISTORY_AT(r, 0, j), r->ncol + 1,
                      TTB_HISTORY_AT(r, 0, -1), TTB_HISTORY_AT(r, r->nrow - 1, -1), PANEL_WIDTH,
                      pl->keep);
  fprintf(gp, "$d%d << EOD\n", k);
  for (i = 0; i < r->nrow; i++)
    if (pl->keep[i])
      fprintf(gp, "%.10g %.10g\n", TTB_HISTORY_AT(r, i, -1), TTB_HISTORY_AT(r, i, j));
  fputs("EOD\n", gp);
}

static void write_script(FILE *gp, const void *ctx) {
  const plot *pl = ctx;
  const ttb_history *r = pl->r;
  int k;
  for (k = 0; k < pl->n; k++) write_curve(gp, pl, k);
  fprintf(gp, "set multiplot layout %d,%d title ", pl->nrows, pl->ncolumns);
  ttb_gnuplot_string(gp, pl->title);
  fputs("\nset grid\nset xlabel 't [s]'\n", gp);
  for (k = 0; k < pl->n; k++) {
    int j = pl->cols ? pl->cols[k] : k;
    char label[512];
    snprintf(label, sizeof label, "%s [%s]", r->names[j], r->units[j]);
    fputs("set title ", gp);
    ttb_gnuplot_string(gp, label);
    fprintf(gp, "\nplot $d%d using 1:2 with lines lw 1.2 notitle\n", k);
  }
  fputs("unset multiplot\n", gp);
}

int ttb_plot(const char *path, const ttb_history *r, const int *cols, int ncols,
             const char *title, ttb_error *err) {
  plot pl;
  int rc;
  pl.r = r;
  pl.cols = cols;
  pl.n = cols ? ncols : r->ncol;
  pl.ncolumns = pl.n <= 4 ? 1 : pl.n <= 16 ? 2 : 3;
  pl.nrows = (pl.n + pl.ncolumns - 1) / pl.ncolumns;
  pl.title = title;
  if (!(pl.keep = malloc((size_t)r->nrow + 1)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory plotting %ld rows", r->nrow);
  rc = ttb_gnuplot_png(path, PANEL_WIDTH * pl.ncolumns, TITLE_HEIGHT + PANEL_HEIGHT * pl.nrows, 9,
                       write_script, &pl, err);
  free(pl.keep);
  return rc;
}
