/* ttb_fit_report.c: tables, result files and the plot of a fit. */
#include "ttb_fit_report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_figure.h"
#include "ttb_fs.h"
#include "ttb_text.h"

static double rms(const double *r, const ttb_fit_problem *pb, int ds) {
  double s = 0.0;
  long i, n = 0;
  for (i = 0; i < pb->nobs; i++)
    if (pb->obs[i].dataset == ds) s += r[i] * r[i], n++;
  return n ? sqrt(s / (double)n) : 0.0;
}

/* The time of observation o, NAN for a statistic over a run. */
static double obs_time(const ttb_fit_problem *pb, const ttb_fit_obs *o) {
  return o->stat <= TTB_STAT_AT ? pb->runs[o->run].t[o->it] : NAN;
}

void ttb_fit_report_print(FILE *fp, const ttb_fit_problem *pb, const ttb_fit_result *res,
                          long max_rows) {
  const int nf = pb->nf;
  int i, j;
  long k;
  fprintf(fp, "\n%s after %d iterations, %ld evaluations, %.3g s: cost %.6g -> %.6g\n",
          res->converged ? "converged" : "stopped", res->iterations, res->evaluations,
          res->seconds, res->cost0, res->cost);
  fprintf(fp, "  (%s)\n", res->message);
  fprintf(fp, "\n  %-16s %14s %14s %14s %s\n", "parameter", "start", "fitted", "std. error",
          "space");
  for (i = 0; i < nf; i++)
    fprintf(fp, "  %-16s %14.8g %14.8g %14.4g %s\n", pb->par[i].name, res->start[i],
            res->value[i], res->se[i], pb->par[i].log ? "log" : "linear");
  if (nf > 1) {
    fprintf(fp, "\n  correlation\n  %-16s", "");
    for (j = 0; j < nf; j++) fprintf(fp, " %10.10s", pb->par[j].name);
    for (i = 0; i < nf; i++) {
      fprintf(fp, "\n  %-16s", pb->par[i].name);
      for (j = 0; j < nf; j++) fprintf(fp, " %10.4f", res->corr[i + j * nf]);
    }
    fputc('\n', fp);
  }
  if (res->warnings[0]) fprintf(fp, "\n%s", res->warnings);
  fprintf(fp, "\n  %-48s %8s %14s %14s\n", "data set", "points", "RMS res before", "after");
  for (i = 0; i < pb->ndata; i++) {
    long n = 0;
    for (k = 0; k < pb->nobs; k++) n += pb->obs[k].dataset == i;
    fprintf(fp, "  %-48s %8ld %14.6g %14.6g\n", pb->data[i].label, n, rms(res->r0, pb, i),
            rms(res->r, pb, i));
  }
  if (pb->nobs > max_rows) return;
  fprintf(fp, "\n  %-28s %-16s %-8s %10s %12s %12s %12s %12s\n", "observation", "output", "stat",
          "t [s]", "data", "model before", "model after", "residual");
  for (k = 0; k < pb->nobs; k++) {
    const ttb_fit_obs *o = &pb->obs[k];
    const char *f = strrchr(pb->data[o->dataset].file, '/');
    char where[64];
    snprintf(where, sizeof where, "%s:%ld", f ? f + 1 : pb->data[o->dataset].file, o->line);
    fprintf(fp, "  %-28.28s %-16.16s %-8s %10.4g %12.5g %12.5g %12.5g %12.4g\n", where,
            pb->m->output_names[o->output], ttb_fit_stat_name(o->stat), obs_time(pb, o),
            o->value, res->model0[k], res->model[k], res->r[k]);
  }
}

static int write_values(const char *path, const ttb_fit_problem *pb, const ttb_fit_result *res,
                        ttb_error *err) {
  ttb_atomic a;
  int i, rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fprintf(a.fp, "# ttb fit of model %s: cost %.10g -> %.10g in %d iterations%s\n", pb->m->name,
          res->cost0, res->cost, res->iterations, res->converged ? "" : " (not converged)");
  for (i = 0; i < pb->nf; i++)
    fprintf(a.fp, "# %s: standard error %.6g%s\n%s=%.17g\n", pb->par[i].name, res->se[i],
            res->identifiable[i] ? "" : " (not identifiable)", pb->par[i].name, res->value[i]);
  return ttb_atomic_commit(&a, err);
}

static int write_residuals(const char *path, const ttb_fit_problem *pb,
                           const ttb_fit_result *res, ttb_error *err) {
  ttb_atomic a;
  long k;
  int rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fprintf(a.fp, "dataset,line,run,output,stat,t [s],value,weight,model_before,model_after,"
                "residual_before,residual_after\n");
  for (k = 0; k < pb->nobs; k++) {
    const ttb_fit_obs *o = &pb->obs[k];
    ttb_text_csv(a.fp, pb->data[o->dataset].file);
    fprintf(a.fp, ",%ld,", o->line);
    ttb_text_csv(a.fp, pb->runs[o->run].label);
    fprintf(a.fp, ",%s,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n",
            pb->m->output_names[o->output], ttb_fit_stat_name(o->stat), obs_time(pb, o),
            o->value, o->weight, res->model0[k], res->model[k], res->r0[k], res->r[k]);
  }
  return ttb_atomic_commit(&a, err);
}

/* The y label of data set d: its output and unit (time histories), or the
   features' common unit ("value [-]" when relative or of several units). */
static void value_label(const ttb_fit_problem *pb, int d, char *buf, size_t size) {
  const ttb_model *m = pb->m;
  const char *unit = NULL;
  long k;
  if (!pb->data[d].features) {
    snprintf(buf, size, "%s [%s]", m->output_names[pb->data[d].output],
             m->output_units[pb->data[d].output]);
    return;
  }
  for (k = 0; k < pb->nobs; k++) {
    const char *u = m->output_units[pb->obs[k].output];
    if (pb->obs[k].dataset != d) continue;
    if (!unit) unit = u;
    else if (strcmp(unit, u) != 0) unit = "";
  }
  if (pb->data[d].relative) snprintf(buf, size, "value / |data value| [-]");
  else if (unit && *unit) snprintf(buf, size, "feature value [%s]", unit);
  else snprintf(buf, size, "feature value (several units)");
}

/* Two panels per data set: data (grey marks), initial (dashed) and fitted
   model (solid, drawn last) over t or the observation number, features as
   marks only; beside, the weighted residuals before and after. */
static int plot(const char *path, const ttb_fit_problem *pb, const ttb_fit_result *res,
                ttb_error *err) {
  enum { NC = 3, NR = 2 }; /* curves of a value panel, of a residual panel */
  ttb_panel *panels = calloc((size_t)pb->ndata * 2, sizeof *panels);
  ttb_curve *curves = calloc((size_t)pb->ndata * (NC + NR), sizeof *curves);
  double *x = malloc(sizeof(double) * (size_t)pb->nobs * 6), *ys[5];
  char (*ylabels)[160] = calloc((size_t)pb->ndata, sizeof *ylabels);
  int d, c, rc = 0;
  long k, n = 0;
  if (!panels || !curves || !x || !ylabels) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory for the plot");
    goto done;
  }
  for (c = 0; c < 5; c++) ys[c] = x + (size_t)(c + 1) * (size_t)pb->nobs;
  for (d = 0; d < pb->ndata; d++) {
    static const char *const labels[] = {"data", "initial", "fitted", "residual, initial",
                                         "residual, fitted"};
    ttb_curve *cv = &curves[d * (NC + NR)];
    long first = n;
    int features = pb->data[d].features;
    for (k = 0; k < pb->nobs; k++) {
      const ttb_fit_obs *o = &pb->obs[k];
      if (o->dataset != d) continue;
      double scale = pb->data[d].relative && o->value != 0.0 ? fabs(o->value) : 1.0;
      x[n] = features ? (double)(n - first + 1) : obs_time(pb, o);
      ys[0][n] = o->value / scale, ys[1][n] = res->model0[k] / scale;
      ys[2][n] = res->model[k] / scale;
      ys[3][n] = res->r0[k], ys[4][n] = res->r[k];
      n++;
    }
    for (c = 0; c < NC + NR; c++) {
      cv[c].label = labels[c], cv[c].x = x + first, cv[c].y = ys[c] + first, cv[c].n = n - first;
      cv[c].stride = 1;
      cv[c].style = c == 0    ? TTB_CURVE_DATA
                    : features || c >= NC ? TTB_CURVE_POINTS
                    : c == 1 ? TTB_CURVE_DASHED
                             : TTB_CURVE_SOLID;
    }
    value_label(pb, d, ylabels[d], sizeof ylabels[d]);
    panels[2 * d].title = pb->data[d].label;
    panels[2 * d].xlabel = features ? "observation" : "t [s]";
    panels[2 * d].ylabel = ylabels[d];
    panels[2 * d].curves = cv;
    panels[2 * d].ncurves = NC;
    panels[2 * d + 1].title = "weighted residuals";
    panels[2 * d + 1].xlabel = panels[2 * d].xlabel;
    panels[2 * d + 1].ylabel = "weight x (model - data)";
    panels[2 * d + 1].curves = cv + NC;
    panels[2 * d + 1].ncurves = NR;
  }
  rc = ttb_figure(path, panels, 2 * pb->ndata, 2, "fit: data, initial and fitted model", err);
done:
  free(panels);
  free(curves);
  free(x);
  free(ylabels);
  return rc;
}

int ttb_fit_report_write(const char *out_dir, const char *name, const ttb_fit_problem *pb,
                         const ttb_fit_result *res, FILE *log, ttb_error *err) {
  size_t len = strlen(out_dir) + strlen(name) + 32;
  char *path = malloc(len);
  int rc;
  if (!path) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  if ((rc = ttb_mkdirs(out_dir, err))) goto done;
  snprintf(path, len, "%s/%s_fit.txt", out_dir, name);
  if ((rc = write_values(path, pb, res, err))) goto done;
  if (log) fprintf(log, "\nwrote %s (name=value overrides for ttb run --set)\n", path);
  snprintf(path, len, "%s/%s_residuals.csv", out_dir, name);
  if ((rc = write_residuals(path, pb, res, err))) goto done;
  if (log) fprintf(log, "wrote %s\n", path);
  snprintf(path, len, "%s/%s_fit.png", out_dir, name);
  rc = plot(path, pb, res, err);
  if (rc == TTB_ENOGNUPLOT) {
    fprintf(log ? log : stderr, "warning: %s\n", err ? err->msg : "gnuplot not found");
    ttb_error_clear(err);
    rc = 0;
  } else if (rc == 0 && log) {
    fprintf(log, "wrote %s\n", path);
  }
done:
  free(path);
  return rc;
}
