/* ttb_sweep_montecarlo.c: a sweep over seeds as a Monte Carlo: the groups'
   statistics, their file and their table. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_sweep_montecarlo.h"

#include <stdlib.h>
#include <string.h>

#include "ttb_fs.h"
#include "ttb_sample.h"
#include "ttb_sweep_file.h"

long ttb_montecarlo_point(const ttb_sweep *s, long g, long j) {
  long i = 0, stride = 1;
  int a;
  for (a = 0; a < s->naxes; a++) {
    const long n = s->axes[a].n;
    if (a == s->seed_axis) {
      i += j * stride;
    } else {
      i += (g % n) * stride;
      g /= n;
    }
    stride *= n;
  }
  return i;
}

void ttb_montecarlo_free(ttb_montecarlo *mc) {
  free(mc->mean);
  free(mc->values);
  memset(mc, 0, sizeof *mc);
}

/* x as the sweep's file writes it (%.10g) and reads it back. */
static double as_written(double x) {
  char buf[40];
  snprintf(buf, sizeof buf, "%.10g", x);
  return strtod(buf, NULL);
}

int ttb_montecarlo_compute(const ttb_sweep *s, const double *results, ttb_montecarlo *mc,
                           ttb_error *err) {
  long g, j;
  int k;
  memset(mc, 0, sizeof *mc);
  if (s->seed_axis < 0) return ttb_fail(err, TTB_EINVAL, "a Monte Carlo needs a seed axis");
  mc->nseeds = s->axes[s->seed_axis].n;
  mc->ngroups = s->npoints / mc->nseeds;
  mc->nstats = s->nstats;
  mc->mean = malloc(sizeof(double) * 3 * (size_t)(mc->ngroups * s->nstats + 1));
  mc->values = malloc(sizeof(double) * (size_t)(s->npoints * s->nstats + 1));
  if (!mc->mean || !mc->values) {
    ttb_montecarlo_free(mc);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the Monte Carlo of %ld points",
                    s->npoints);
  }
  mc->sd = mc->mean + mc->ngroups * s->nstats;
  mc->q95 = mc->sd + mc->ngroups * s->nstats;
  for (g = 0; g < mc->ngroups; g++)
    for (k = 0; k < s->nstats; k++) {
      const long c = g * s->nstats + k;
      double *x = mc->values + c * mc->nseeds;
      for (j = 0; j < mc->nseeds; j++)
        x[j] = as_written(results[ttb_montecarlo_point(s, g, j) * s->nstats + k]);
      mc->mean[c] = ttb_sample_mean(x, mc->nseeds);
      mc->sd[c] = ttb_sample_sd(x, mc->nseeds);
      ttb_sample_sort(x, mc->nseeds);
      mc->q95[c] = ttb_sample_quantile_sorted(x, mc->nseeds, TTB_MONTECARLO_P);
    }
  return 0;
}

/* The sweep's '#' lines and the Monte Carlo's. */
static int comment_lines(const ttb_sweep *s, FILE *fp, ttb_error *err) {
  char *header = ttb_sweep_file_header(s), *last;
  if (!header) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  last = strrchr(header, '\n');
  while (last > header && last[-1] != '\n') last--; /* the column line */
  fwrite(header, 1, (size_t)(last - header), fp);
  free(header);
  fprintf(fp, "# monte carlo over %s (%ld seeds), per combination of the other axes: the mean, "
          "the standard deviation (n - 1) and q95, the 95 %% quantile (linear between order "
          "statistics: Hyndman and Fan's type 7) of each statistic\n",
          s->axes[s->seed_axis].text, s->axes[s->seed_axis].n);
  return 0;
}

int ttb_montecarlo_write(const ttb_sweep *s, const ttb_montecarlo *mc, const char *path,
                         ttb_error *err) {
  static const char *const what[3] = {"mean", "std", "q95"};
  ttb_atomic a;
  char num[32];
  long g;
  int ax, k, q, rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  if ((rc = comment_lines(s, a.fp, err))) {
    ttb_atomic_abort(&a);
    return rc;
  }
  for (ax = 0; ax < s->naxes; ax++) {
    const ttb_sweep_axis *x = &s->axes[ax];
    if (ax == s->seed_axis) continue;
    if (x->report >= 0) fprintf(a.fp, "%s/%s [1],", x->name, s->m->report_names[x->report]);
    fprintf(a.fp, "%s [%s],", x->name, x->unit);
  }
  fputs("seeds [1]", a.fp);
  for (k = 0; k < s->nstats; k++)
    for (q = 0; q < 3; q++) fprintf(a.fp, ",%s:%s [%s]", s->stats[k].name, what[q], s->stats[k].unit);
  fputc('\n', a.fp);
  for (g = 0; g < mc->ngroups; g++) {
    const long i = ttb_montecarlo_point(s, g, 0);
    for (ax = 0; ax < s->naxes; ax++) {
      const ttb_sweep_axis *x = &s->axes[ax];
      const long j = ttb_sweep_index(s, i, ax);
      if (ax == s->seed_axis) continue;
      if (x->report >= 0) fprintf(a.fp, "%s,", ttb_number_text(x->factors[j], num, sizeof num));
      fprintf(a.fp, "%s,", ttb_number_text(ttb_sweep_value(s, ax, j), num, sizeof num));
    }
    fprintf(a.fp, "%ld", mc->nseeds);
    for (k = 0; k < s->nstats; k++) {
      const long c = g * s->nstats + k;
      fprintf(a.fp, ",%.10g,%.10g,%.10g", mc->mean[c], mc->sd[c], mc->q95[c]);
    }
    fputc('\n', a.fp);
  }
  return ttb_atomic_commit(&a, err);
}

void ttb_montecarlo_print(const ttb_sweep *s, const ttb_montecarlo *mc, long max, FILE *fp) {
  long g;
  int k;
  fprintf(fp, "Monte Carlo over %ld seeds (%s): mean, standard deviation, 95 %% quantile\n",
          mc->nseeds, s->axes[s->seed_axis].text);
  for (g = 0; g < mc->ngroups && g < max; g++) {
    char label[1024];
    ttb_sweep_label_except(s, ttb_montecarlo_point(s, g, 0), 0, s->seed_axis, label,
                           sizeof label);
    if (label[0]) fprintf(fp, "  %s\n", label);
    for (k = 0; k < s->nstats; k++) {
      const long c = g * s->nstats + k;
      fprintf(fp, "    %-32s %12.5g +- %-12.5g q95 %-12.5g %s\n", s->stats[k].name, mc->mean[c],
              mc->sd[c], mc->q95[c], s->stats[k].unit);
    }
  }
  if (g < mc->ngroups) fprintf(fp, "  ... %ld groups more in the file\n", mc->ngroups - g);
}
