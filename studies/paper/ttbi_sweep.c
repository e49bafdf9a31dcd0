/* ttbi_sweep.c: the Figs. 4-8 sweep of ttbi, its figures, summary and published table. */
#define _POSIX_C_SOURCE 200809L
#include "ttbi_sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "published.h"
#include "study.h"
#include "ttbi_speed.h"
#include "ttb_parallel.h"
#include "ttb_csv.h"
#include "ttb_decimate.h"
#include "ttb_figure.h"
#include "ttb_fs.h"
#include "ttb_summary.h"
#include "ttbi.h"

#ifndef PUBLISHED_CSV
#define PUBLISHED_CSV "examples/data/published-responses.csv"
#endif

#define NSPEED 4
#define NFIELD 5
#define NCASE (NSPEED * NFIELD)
#define DT 1e-4            /* the paper's RK4 step [s] */
#define CSV_COLUMNS 1000   /* the panel CSVs keep every extremum at this resolution in x1/L */

static const double speed_factor[NSPEED] = {0.1, 0.25, 0.5, 1.0};
static const double field[NFIELD] = {0, 5, 10, 20, 30};

/* The recorded outputs; x1_over_L is the horizontal axis of every figure. */
enum { DISP, ACC, PITCH, ROLL, DAF, X1L, NOUT };
static const char *const out_names[NOUT] = {"car_disp", "car_acc", "car_pitch", "car_roll",
                                            "daf_signed_right", "x1_over_L"};

/* A scalar of a crossing as named in published-responses.csv: the RMS (1) or
   max |.| (0) of the figure's output. */
typedef struct quantity {
  const char *name;
  int rms;
} quantity;

typedef struct figure {
  int number, col;            /* col: the output plotted */
  const char *what, *ylabel;  /* the ylabel carries the unit */
  const char *legend;         /* NULL, or the name of max |.| shown in each curve's label */
  quantity q[2];
  int nq;
} figure;

static const figure figures[] = {
    {4, DISP, "vertical displacement of the car body", "car body vertical displacement [m]",
     NULL, {{"body_disp_max", 0}}, 1},
    {5, ACC, "vertical acceleration of the car body", "car body vertical acceleration [m/s²]",
     NULL, {{"body_acc_rms", 1}, {"body_acc_max", 0}}, 2},
    {6, PITCH, "pitch of the car body", "car body pitch [rad]", NULL, {{"body_pitch_max", 0}}, 1},
    {7, ROLL, "roll of the car body", "car body roll [rad]", NULL, {{"body_roll_max", 0}}, 1},
    {8, DAF, "midspan deflection of the right bridge beam over its static value",
     "w_b(L/2, t) / w_st, right beam [-]", "DAF", {{"daf", 0}}, 1},
};
#define NFIG ((int)(sizeof figures / sizeof figures[0]))

typedef struct crossing {
  ttb_summary_stat stat[NOUT]; /* over every step */
  ttb_history rec;              /* every step */
} crossing;

typedef struct sweep {
  double v_cr;
  int cols[NOUT];
  const char *units[NOUT];
  crossing c[NCASE]; /* case i: speed i / NFIELD, field i % NFIELD */
} sweep;

static double value_of(const crossing *c, const figure *f, const quantity *q) {
  return q->rms ? c->stat[f->col].rms : c->stat[f->col].max_abs;
}

/* Crossing i of the sweep (a ttb_job). */
static int run_case(void *ctx, int i, ttb_error *err) {
  sweep *s = ctx;
  static const char *const names[2] = {"v", "H_m"};
  double values[2];
  ttb_instance *in;
  int rc;
  values[0] = speed_factor[i / NFIELD] * s->v_cr;
  values[1] = field[i % NFIELD];
  if (!(in = study_instance(&ttbi_model, names, values, 2, 0, err))) rc = err->status;
  else
    rc = study_kept_crossing(in, DT, s->cols, NOUT, out_names, s->units, &s->c[i].rec,
                             s->c[i].stat, err);
  ttb_instance_free(in);
  if (rc) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err->msg);
    ttb_fail(err, rc, "v = %g v_cr, H_m = %g: %s", speed_factor[i / NFIELD], field[i % NFIELD],
             msg);
  }
  return rc;
}

/* Panel (speed k) of figure f as CSV: t, x1_over_L, one column per H_m, at
   the rows that keep every curve's extrema at CSV_COLUMNS columns over x1/L
   (ttb_decimate.h, the union over the curves). */
static int write_panel_csv(const char *dir, const sweep *s, const figure *f, int k,
                           ttb_error *err) {
  const ttb_history *first = &s->c[k * NFIELD].rec;
  const double *x = &TTB_HISTORY_AT(first, 0, X1L);
  char names[NFIELD + 1][48], path[4096];
  const char *name_ptr[NFIELD + 1], *unit_ptr[NFIELD + 1];
  double row[NFIELD + 1];
  unsigned char *keep;
  ttb_history rec;
  long i;
  int j, rc;
  name_ptr[0] = out_names[X1L];
  unit_ptr[0] = s->units[X1L];
  if (!(keep = calloc((size_t)first->nrow + 1, 1)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the panel of fig. %d", f->number);
  for (j = 0; j < NFIELD; j++) {
    const ttb_history *c = &s->c[k * NFIELD + j].rec;
    snprintf(names[j + 1], sizeof names[j + 1], "%s_Hm%g", out_names[f->col], field[j]);
    name_ptr[j + 1] = names[j + 1];
    unit_ptr[j + 1] = s->units[f->col];
    if (c->nrow != first->nrow) {
      free(keep);
      return ttb_fail(err, TTB_EINVAL, "v = %g v_cr: crossings with different output times",
                      speed_factor[k]);
    }
    ttb_decimate_mark(c->nrow, x, &TTB_HISTORY_AT(c, 0, f->col), c->ncol + 1, x[0],
                      TTB_HISTORY_AT(first, first->nrow - 1, X1L), CSV_COLUMNS, keep);
  }
  if ((rc = ttb_history_init(&rec, NFIELD + 1, name_ptr, unit_ptr, 4 * CSV_COLUMNS, err))) {
    free(keep);
    return rc;
  }
  for (i = 0; i < first->nrow && rc == 0; i++) {
    if (!keep[i]) continue;
    row[0] = TTB_HISTORY_AT(first, i, X1L);
    for (j = 0; j < NFIELD; j++) row[j + 1] = TTB_HISTORY_AT(&s->c[k * NFIELD + j].rec, i, f->col);
    rc = ttb_history_append(&rec, TTB_HISTORY_AT(first, i, -1), row, err);
  }
  snprintf(path, sizeof path, "%s/fig%d%c.csv", dir, f->number, 'a' + k);
  if (rc == 0) rc = ttb_csv_write(path, &rec, err);
  ttb_history_free(&rec);
  free(keep);
  return rc;
}

/* Figure f as PNG: 2 x 2 panels (the speeds), one curve per H_m. */
static int write_png(const char *dir, const sweep *s, const figure *f, ttb_error *err) {
  ttb_curve curves[NSPEED][NFIELD];
  ttb_panel panels[NSPEED];
  char labels[NSPEED][NFIELD][48], titles[NSPEED][64], title[160], path[4096];
  int k, j;
  memset(curves, 0, sizeof curves);
  for (k = 0; k < NSPEED; k++) {
    for (j = 0; j < NFIELD; j++) {
      const crossing *c = &s->c[k * NFIELD + j];
      ttb_curve *cv = &curves[k][j];
      if (f->legend)
        snprintf(labels[k][j], sizeof labels[k][j], "H_m = %g (%s %.2f)", field[j], f->legend,
                 c->stat[f->col].max_abs);
      else
        snprintf(labels[k][j], sizeof labels[k][j], "H_m = %g", field[j]);
      cv->label = labels[k][j];
      cv->x = &TTB_HISTORY_AT(&c->rec, 0, X1L);
      cv->y = &TTB_HISTORY_AT(&c->rec, 0, f->col);
      cv->n = c->rec.nrow;
      cv->stride = c->rec.ncol + 1;
    }
    snprintf(titles[k], sizeof titles[k], "(%c) v = %g v_cr = %.2f m/s", 'a' + k,
             speed_factor[k], speed_factor[k] * s->v_cr);
    panels[k].title = titles[k];
    panels[k].xlabel = "x₁(t)/L";
    panels[k].ylabel = f->ylabel;
    panels[k].curves = curves[k];
    panels[k].ncurves = NFIELD;
  }
  snprintf(title, sizeof title, "Fig. %d: %s, L = 50 m, v_cr = %.2f m/s (reconstructed "
           "parameters)", f->number, f->what, s->v_cr);
  snprintf(path, sizeof path, "%s/fig%d.png", dir, f->number);
  return ttb_figure(path, panels, NSPEED, 2, title, err);
}

/* Figure f: its panel CSVs and its PNG (without gnuplot, a warning). */
static int write_figure(const char *dir, const sweep *s, const figure *f, ttb_error *err) {
  int k, rc;
  for (k = 0; k < NSPEED; k++)
    if ((rc = write_panel_csv(dir, s, f, k, err))) return rc;
  rc = write_png(dir, s, f, err);
  if (rc == TTB_ENOGNUPLOT) {
    fprintf(stderr, "warning: %s\n", err->msg);
    rc = 0;
  }
  return rc;
}

/* The summary file and its table: the scalars of figs[0..nfig) for every crossing. */
static int write_summary(const char *path, const sweep *s, const figure *figs, int nfig,
                         ttb_error *err) {
  ttb_atomic a;
  int i, f, q, rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("speed_factor,v [m/s],hm", a.fp);
  printf("\n%-6s %5s", "v/v_cr", "H_m");
  for (f = 0; f < nfig; f++)
    for (q = 0; q < figs[f].nq; q++) {
      fprintf(a.fp, ",%s [%s]", figs[f].q[q].name, s->units[figs[f].col]);
      printf(" %14s", figs[f].q[q].name);
    }
  fputc('\n', a.fp);
  printf("\n");
  for (i = 0; i < NCASE; i++) {
    fprintf(a.fp, "%g,%.10g,%g", speed_factor[i / NFIELD], speed_factor[i / NFIELD] * s->v_cr,
            field[i % NFIELD]);
    printf("%-6g %5g", speed_factor[i / NFIELD], field[i % NFIELD]);
    for (f = 0; f < nfig; f++)
      for (q = 0; q < figs[f].nq; q++) {
        fprintf(a.fp, ",%.10g", value_of(&s->c[i], &figs[f], &figs[f].q[q]));
        printf(" %14.4e", value_of(&s->c[i], &figs[f], &figs[f].q[q]));
      }
    fputc('\n', a.fp);
    printf("\n");
  }
  return ttb_atomic_commit(&a, err);
}

/* The crossing, figure (of figs[0..nfig)) and quantity a published row refers
   to, or -1 (not in this study). */
static int match(const published_row *r, const figure *figs, int nfig, const figure **f,
                 const quantity **q) {
  int k, j, i, fig = atoi(r->figure);
  if (r->irregular) return -1;
  for (*f = NULL, i = 0; i < nfig; i++)
    if (figs[i].number == fig) *f = &figs[i];
  if (!*f) return -1;
  for (*q = NULL, i = 0; i < (*f)->nq; i++)
    if (strcmp((*f)->q[i].name, r->quantity) == 0) *q = &(*f)->q[i];
  if (!*q) return -1;
  for (k = 0; k < NSPEED; k++)
    for (j = 0; j < NFIELD; j++)
      if (fabs(r->speed_factor - speed_factor[k]) < 1e-9 && r->hm == field[j])
        return k * NFIELD + j;
  return -1;
}

/* Our value of published row r (and the speed factor it is at): from a
   crossing of figs[0..nfig), or a peak of the speed sweep sp (NULL: none);
   0 when the row is of neither. */
static int computed(const published_row *r, const sweep *s, const figure *figs, int nfig,
                    const ttbi_speed *sp, double *value, double *at) {
  const figure *f;
  const quantity *q;
  int c = nfig ? match(r, figs, nfig, &f, &q) : -1;
  if (c >= 0) {
    *value = value_of(&s->c[c], f, q);
    *at = r->speed_factor;
    return 1;
  }
  return sp && ttbi_speed_quote(sp, r, value, at);
}

/* The published-vs-computed file for figs[0..nfig) and sp, and its table. */
static int write_comparison(const char *path, const sweep *s, const figure *figs, int nfig,
                            const ttbi_speed *sp, const char *csv, ttb_error *err) {
  published_row *rows;
  double *ours, *at;
  int n, i, used = 0, rc;
  if ((rc = published_read(csv, &rows, &n, err))) return rc;
  ours = malloc(sizeof *ours * (size_t)(n ? n : 1));
  at = malloc(sizeof *at * (size_t)(n ? n : 1));
  if (!ours || !at) {
    rc = ttb_fail(err, TTB_ENOMEM, "out of memory comparing with %s", csv);
    goto done;
  }
  for (i = 0; i < n; i++)
    if (computed(&rows[i], s, figs, nfig, sp, &ours[used], &at[used])) rows[used++] = rows[i];
  printf("\npublished (paper, Section 4.2) vs computed (reconstructed parameters, not tuned)\n");
  if ((rc = published_compare_write(path, 0, rows, ours, at, used, err))) goto done;
  printf("%d of %d published rows compared (\"at\": the v/v_cr of our value; for Figs. 9-11 "
         "the peak's); the others are of other figures or need track irregularity (later "
         "studies)\n", used, n);
done:
  free(rows);
  free(ours);
  free(at);
  return rc;
}

/* Output columns, units and v_cr; then the 20 crossings on every core. */
static int run_sweep(sweep *s, ttb_error *err) {
  ttb_instance *in;
  double t0;
  int k, rc, threads = ttb_cores();
  for (k = 0; k < NOUT; k++) {
    if ((s->cols[k] = study_output(&ttbi_model, out_names[k], err)) < 0) return s->cols[k];
    s->units[k] = ttbi_model.output_units[s->cols[k]];
  }
  if (!(in = study_instance(&ttbi_model, NULL, NULL, 0, 0, err))) return err->status;
  rc = ttb_instance_report(in, "vcr_R2", &s->v_cr, err); /* the defaults have H_m = 0 */
  ttb_instance_free(in);
  if (rc) return rc;
  printf("ttbi: %d crossings (v = 0.1, 0.25, 0.5, 1 v_cr; H_m = 0, 5, 10, 20, 30), "
         "v_cr = vcr_R2 = %.4f m/s, RK4 dt = %g s, x1/L from 0 to 2, %d threads\n",
         NCASE, s->v_cr, DT, threads);
  printf("parameters: the reconstruction of docs/model.md, not fitted to "
         "the paper\n");
  t0 = ttb_now();
  if ((rc = ttb_parallel(run_case, s, NCASE, threads, err)) == 0)
    printf("sweep: %.2f s wall time\n", ttb_now() - t0);
  return rc;
}

/* dir/name into path (of size 4096). */
static const char *join(char *path, const char *dir, const char *name) {
  snprintf(path, 4096, "%s/%s", dir, name);
  return path;
}

int ttbi_sweep_main(const ttbi_sweep_study *st, int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : st->dir;
  const figure *figs = &figures[st->first - figures[0].number];
  static sweep s;
  ttbi_speed sp;
  char path[4096];
  ttb_error err;
  int f, i, rc;

  ttb_error_clear(&err);
  memset(&sp, 0, sizeof sp);
  if (st->first < figures[0].number || st->nfig < 0 || (st->nfig == 0 && !st->speed) ||
      st->first - figures[0].number + st->nfig > NFIG) {
    rc = ttb_fail(&err, TTB_EINVAL, "figures %d to %d: only 4 to 8 come from this sweep",
                  st->first, st->first + st->nfig - 1);
    goto done;
  }
  if ((rc = ttb_mkdirs(dir, &err)) || (st->nfig && (rc = run_sweep(&s, &err)))) goto done;
  for (f = 0; f < st->nfig; f++)
    if ((rc = write_figure(dir, &s, &figs[f], &err))) goto done;
  if ((st->speed && (rc = ttbi_speed_run(&sp, dir, &err))) ||
      (st->summary && (rc = write_summary(join(path, dir, st->summary), &s, figs, st->nfig,
                                          &err))) ||
      (rc = write_comparison(join(path, dir, st->table), &s, figs, st->nfig,
                             st->speed ? &sp : NULL, argc > 2 ? argv[2] : PUBLISHED_CSV, &err)))
    goto done;
  printf("\nresults in %s/:", dir);
  if (st->nfig) printf(" fig%d.png", figs[0].number);
  if (st->nfig > 1) printf(" .. fig%d.png", figs[st->nfig - 1].number);
  if (st->nfig) printf(", fig%da.csv .. fig%dd.csv,", figs[0].number, figs[st->nfig - 1].number);
  if (st->speed) printf(" fig9.png .. fig11.png, fig9_11_sweep.csv,");
  if (st->summary) printf(" %s,", st->summary);
  printf(" %s\n", st->table);
done:
  if (rc) fprintf(stderr, "%s: %s\n", st->name, err.msg);
  for (i = 0; i < NCASE; i++) ttb_history_free(&s.c[i].rec);
  ttbi_speed_free(&sp);
  return rc ? 1 : 0;
}
