/* ttb_spectrum_plot.c: spectra on log-log axes. */
#include "ttb_spectrum_plot.h"

#include <stdio.h>

#include "ttb_gnuplot.h"

typedef struct figure {
  const char *title, *unit;
  const ttb_spectrum_curve *c;
  int n;
  double lo, hi, ymin; /* ymin: a hundredth of the first curve's lowest point in [lo, hi] */
} figure;

static void write_script(FILE *gp, const void *ctx) {
  const figure *f = ctx;
  int k;
  long i;
  for (k = 0; k < f->n; k++) {
    fprintf(gp, "$d%d << EOD\n", k);
    for (i = 0; i < f->c[k].n; i++)
      if (f->c[k].omega[i] > 0 && f->c[k].G[i] > 0)
        fprintf(gp, "%.10g %.10g\n", f->c[k].omega[i], f->c[k].G[i]);
    fputs("EOD\n", gp);
  }
  fputs("set title ", gp);
  ttb_gnuplot_string(gp, f->title);
  if (f->ymin > 0) fprintf(gp, "\nset yrange [%.6g:*]", f->ymin);
  fprintf(gp, "\nset logscale xy\nset grid xtics ytics mxtics mytics\nset format y '%%.0e'\n"
              "set xrange [%.10g:%.10g]\nset xlabel 'spatial circular frequency Ω [rad/m]'\n"
              "set x2range [%.10g:%.10g] reverse\nset logscale x2\nset x2tics\n"
              "set x2label 'wavelength 2π/Ω [m]'\nset ylabel ",
          f->lo, f->hi, 6.283185307179586 / f->lo, 6.283185307179586 / f->hi);
  {
    char label[128];
    snprintf(label, sizeof label, "PSD G(Ω) [%s]", f->unit);
    ttb_gnuplot_string(gp, label);
  }
  fputs("\nset key top right\nset linetype 1 lc rgb '#1f4fd6'\nset linetype 2 lc rgb '#d62728'\n"
        "set linetype 3 lc rgb '#2ca02c'\nplot", gp);
  for (k = 0; k < f->n; k++) {
    fprintf(gp, "%s $d%d using 1:2 %s title ", k ? "," : "", k,
            f->c[k].dots ? "with points pt 7 ps 0.4" : "with lines lw 2");
    ttb_gnuplot_string(gp, f->c[k].label);
  }
  fputc('\n', gp);
}

int ttb_spectrum_plot(const char *path, const char *title, const char *unit,
                      const ttb_spectrum_curve *curves, int n, double lo, double hi,
                      ttb_error *err) {
  figure f;
  long i;
  if (n < 1 || !(lo > 0 && hi > lo))
    return ttb_fail(err, TTB_EINVAL, "spectrum figure %s: %d curves over %g to %g rad/m", path, n,
                    lo, hi);
  f.title = title, f.unit = unit, f.c = curves, f.n = n, f.lo = lo, f.hi = hi, f.ymin = 0;
  for (i = 0; i < curves[0].n; i++)
    if (curves[0].omega[i] >= lo && curves[0].omega[i] <= hi && curves[0].G[i] > 0 &&
        (f.ymin == 0 || curves[0].G[i] / 100 < f.ymin))
      f.ymin = curves[0].G[i] / 100;
  return ttb_gnuplot_png(path, 900, 600, 10, write_script, &f, err);
}
