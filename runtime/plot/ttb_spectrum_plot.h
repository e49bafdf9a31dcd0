/*
 * ttb_spectrum_plot.h: a power spectral density figure through gnuplot
 * (pngcairo): curves of G over the spatial circular frequency W on log-log
 * axes, with the wavelengths 2 pi / W on the top axis.
 */
#ifndef TTB_SPECTRUM_PLOT_H
#define TTB_SPECTRUM_PLOT_H

#include "ttb_status.h"

/* n points (omega[i], G[i]); points with omega or G not positive (the mean's
   bin of an estimate) are left out. dots draws points, else a line. */
typedef struct ttb_spectrum_curve {
  const char *label;
  const double *omega, *G;
  long n;
  int dots;
} ttb_spectrum_curve;

/* Writes path as a PNG of curves[0..n) over omega in [lo, hi] rad/m, G in
   `unit` (e.g. "m^2/(rad/m)"), down to a hundredth of curves[0] (the
   reference) there, atomically; TTB_ENOGNUPLOT (nothing written)
   without gnuplot, TTB_EPLOT when it fails. */
int ttb_spectrum_plot(const char *path, const char *title, const char *unit,
                      const ttb_spectrum_curve *curves, int n, double lo, double hi,
                      ttb_error *err);

#endif
