/*
 * ttb_plot.h: PNG plots of a time history through gnuplot (pngcairo).
 *
 * The gnuplot program is $TTB_GNUPLOT, else `gnuplot` on the PATH.
 */
#ifndef TTB_PLOT_H
#define TTB_PLOT_H

#include "ttb_history.h"
#include "ttb_status.h"

/*
 * Writes path as a PNG with one panel per column cols[0..ncols) of r (every
 * column when cols is NULL), each titled "<name> [<unit>]" over t, atomically.
 * Each curve goes to gnuplot decimated to the panel's pixel columns
 * (ttb_decimate.h): drawn alike, with at most 4 points a column, however many
 * rows r has. TTB_ENOGNUPLOT (nothing written) when gnuplot is not installed, so callers
 * can warn and go on; TTB_EPLOT when it fails.
 */
int ttb_plot(const char *path, const ttb_history *r, const int *cols, int ncols,
             const char *title, ttb_error *err);

#endif
