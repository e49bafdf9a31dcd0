/*
 * ttb_gnuplot.h: running gnuplot (pngcairo) to write one PNG atomically;
 * shared by the plot and figure writers, not part of the public API.
 *
 * The gnuplot program is $TTB_GNUPLOT, else `gnuplot` on the PATH.
 */
#ifndef TTB_GNUPLOT_H
#define TTB_GNUPLOT_H

#include <stdio.h>

#include "ttb_status.h"

/* Writes the commands that draw the picture to gp (terminal and output are set). */
typedef void (*ttb_gnuplot_script_fn)(FILE *gp, const void *ctx);

/*
 * Writes path as a width x height PNG (sans font of font_pt points, text taken
 * literally: no enhanced-text markup) drawn by script(gp, ctx), atomically.
 * TTB_ENOGNUPLOT (nothing written) when gnuplot is not installed, so callers
 * can warn and go on; TTB_EPLOT when it fails, writes nothing or writes a
 * PNG without its end (the IEND chunk: a full disk), the old file kept.
 */
int ttb_gnuplot_png(const char *path, int width, int height, int font_pt,
                    ttb_gnuplot_script_fn script, const void *ctx, ttb_error *err);

/*
 * The one way text (a title, a label, a unit, a path: anything that may come
 * from a user's file or its name) reaches gnuplot: s as a single-quoted
 * string ('' stands for '), in which nothing but the quote is special. A
 * control byte (below 0x20, or 0x7f) would end gnuplot's command and start
 * the next, so s holding one is not written: the ttb_gnuplot_png drawing it
 * fails with TTB_EINVAL naming the text, before gnuplot is started.
 */
void ttb_gnuplot_string(FILE *gp, const char *s);

#endif
