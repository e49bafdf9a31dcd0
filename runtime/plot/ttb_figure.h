/*
 * ttb_figure.h: paper-style multi-panel figures as PNG through gnuplot
 * (pngcairo): panels in a grid, each with its title, axis labels and one
 * legend for its labelled curves. Each curve goes to gnuplot decimated to its
 * panel's pixel columns (ttb_decimate.h): drawn alike, however long.
 *
 * The gnuplot program is $TTB_GNUPLOT, else `gnuplot` on the PATH. Text is
 * taken literally (UTF-8 welcome: "Δt", "x₁/L"; no markup).
 */
#ifndef TTB_FIGURE_H
#define TTB_FIGURE_H

#include "ttb_status.h"

/* n points (x[i s], y[i s]), s = stride (0 means 1), so a curve can point into
   a column of a ttb_history: x = &TTB_HISTORY_AT(r, 0, -1), y = &TTB_HISTORY_AT(r,
   0, j), stride = r->ncol + 1. A NULL label leaves the curve out of the legend.
   style: TTB_CURVE_AUTO, lines dashed by the curve's place in its panel (the
   paper's figures); SOLID or DASHED lines; POINTS, marks that no line joins
   (scalars); DATA, grey marks under the other curves (measurements).
   colour: 0, by the curve's place in its panel; k >= 1, the panel's k-th
   colour (so that several curves of one case share it; not for DATA). */
typedef enum ttb_curve_style {
  TTB_CURVE_AUTO = 0,
  TTB_CURVE_SOLID,
  TTB_CURVE_DASHED,
  TTB_CURVE_POINTS,
  TTB_CURVE_DATA
} ttb_curve_style;

typedef struct ttb_curve {
  const char *label;
  const double *x, *y;
  long n;
  long stride;
  ttb_curve_style style;
  int colour;
} ttb_curve;

/* title, xlabel, ylabel may be NULL (none); ylabel and xlabel carry their unit,
   e.g. "t [s]". */
typedef struct ttb_panel {
  const char *title, *xlabel, *ylabel;
  const ttb_curve *curves;
  int ncurves;
} ttb_panel;

/*
 * Writes path as a PNG of panels[0..npanels) laid out row by row in `columns`
 * columns under the figure title (NULL: none), atomically. TTB_EINVAL for a
 * panel without curves or a curve without points; TTB_ENOGNUPLOT (nothing
 * written) when gnuplot is not installed, so callers can warn and go on;
 * TTB_EPLOT when it fails (the previous file at path is left in place).
 */
int ttb_figure(const char *path, const ttb_panel *panels, int npanels, int columns,
               const char *title, ttb_error *err);

#endif
