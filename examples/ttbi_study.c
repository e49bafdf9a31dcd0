/*
 * ttbi_study.c: the paper's Section 4.2, Figs. 4-8: a high-speed train
 * crossing a two-beam steel bridge in a longitudinal magnetic field.
 *
 * Problem (spec ttbi-model.md, model models/ttbi.lua, generated/ttbi.c).
 *   One vehicle (car body, two bogies, four wheelsets: 24 DOF) on a layered
 *   track (rail, sleepers, ballast) over two simply supported bridge beams of
 *   span L = 50 m (right and left, 4 sine modes per layer: 32 DOF), linearised
 *   Hertz wheel-rail springs, smooth rails: M q'' = f(t, q, q'), 56 coordinates.
 *   The field adds kappa_m int w_b,x^2 dx / 2 to the potential of each beam,
 *     kappa_m = H_m D_b / L^2,  D_b = E_b h^3 / (12 (1 - nu^2)),
 *   so that the bare beam's omega_j^2 = [E_b I_b (j pi/L)^4 + kappa_m (j pi/L)^2] / mu_b.
 *   Speeds v = 0.1, 0.25, 0.5, 1 v_cr with v_cr = v_cr,2 = d f_2 of the right
 *   beam without field (d = 20 m; the model's report vcr_R2), intensities
 *   H_m = 0, 5, 10, 20, 30: 20 crossings, each from the static equilibrium
 *   with the front wheelset at x = 0 (t = 0) to x_1 / L = v t / L = 2, with
 *   classical RK4 at the paper's step dt = 1e-4 s, outputs at every step.
 *
 * Computed, against the horizontal axis x_1(t) / L, one curve per H_m, four
 *   panels (a)-(d) for the four speeds:
 *     Fig. 4 car body vertical displacement (from the initial equilibrium),
 *     Fig. 5 its vertical acceleration, Fig. 6 pitch, Fig. 7 roll,
 *     Fig. 8 the right beam's midspan deflection over w_st = F L^3 / (48 E_b I_b)
 *            (signed; DAF = max_t |.| in the legend).
 *   Per crossing: max |car_disp|, RMS and max |car_acc|, max |car_pitch|,
 *   max |car_roll|, DAF of the right beam; and, for every smooth-rail row of
 *   figures 4-8 in examples/data/published-responses.csv, the published value,
 *   ours and their ratio. The parameters are the spec's reconstruction (the
 *   paper's Tables 2-3 are lost): the ratios measure the distance from the
 *   paper, nothing is tuned to it.
 *
 * Usage: ttbi_study [output directory [published CSV]]
 *   (defaults out/ttbi_study and the source tree's examples/data copy)
 *   writes fig4.png .. fig8.png, fig4a.csv .. fig8d.csv (one per panel:
 *   t, x1_over_L, one column per H_m), summary.csv (the quantities of every
 *   crossing) and published_vs_computed.csv, and prints both tables.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "published.h"
#include "study.h"
#include "ttb_csv.h"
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
#define DT 1e-4         /* the paper's RK4 step [s] */
#define PLOT_ROWS 2000  /* about this many rows per curve in the figures and panel CSVs */

static const double speed_factor[NSPEED] = {0.1, 0.25, 0.5, 1.0};
static const double field[NFIELD] = {0, 5, 10, 20, 30};

/* The recorded outputs; x1_over_L is the horizontal axis of every figure. */
enum { DISP, ACC, PITCH, ROLL, DAF, X1L, NOUT };
static const char *const out_names[NOUT] = {"car_disp", "car_acc", "car_pitch", "car_roll",
                                            "daf_signed_right", "x1_over_L"};

typedef struct figure_spec {
  int number, col;
  const char *what, *ylabel;
} figure_spec;

static const figure_spec figures[] = {
    {4, DISP, "vertical displacement of the car body", "car body vertical displacement [m]"},
    {5, ACC, "vertical acceleration of the car body", "car body vertical acceleration [m/s²]"},
    {6, PITCH, "pitch of the car body", "car body pitch [rad]"},
    {7, ROLL, "roll of the car body", "car body roll [rad]"},
    {8, DAF, "midspan deflection of the right bridge beam over its static value",
     "w_b(L/2, t) / w_st, right beam [-]"},
};
#define NFIG ((int)(sizeof figures / sizeof figures[0]))

/* The quantities of published-responses.csv this study computes. */
typedef struct quantity {
  const char *name;
  int col, rms; /* from column col: its RMS (1) or max |.| (0) */
} quantity;

static const quantity quantities[] = {
    {"body_disp_max", DISP, 0}, {"body_acc_rms", ACC, 1},   {"body_acc_max", ACC, 0},
    {"body_pitch_max", PITCH, 0}, {"body_roll_max", ROLL, 0}, {"daf", DAF, 0},
};
#define NQUANT ((int)(sizeof quantities / sizeof quantities[0]))

typedef struct crossing {
  ttb_summary_stat stat[NOUT]; /* over every step */
  ttb_record plot;             /* thinned to about PLOT_ROWS rows */
} crossing;

typedef struct study {
  double v_cr;
  int cols[NOUT];
  const char *units[NOUT];
  crossing c[NCASE]; /* case i: speed i / NFIELD, field i % NFIELD */
} study;

static double value_of(const crossing *c, const quantity *q) {
  return q->rms ? c->stat[q->col].rms : c->stat[q->col].max_abs;
}

/* Crossing i of the sweep (a study_job). */
static int run_case(void *ctx, int i, ttb_error *err) {
  study *s = ctx;
  static const char *const names[2] = {"v", "H_m"};
  double values[2];
  study_problem pb;
  ttb_recorder r;
  int rc;
  values[0] = speed_factor[i / NFIELD] * s->v_cr;
  values[1] = field[i % NFIELD];
  if ((rc = study_problem_init(&pb, &ttbi_model, names, values, 2, 1, err))) return rc;
  if ((rc = study_crossing(&pb, DT, s->cols, NOUT, &r, err)) == 0) {
    ttb_summary_compute(&r.rec, s->c[i].stat);
    rc = study_thin(&r.rec, r.rec.nrow / PLOT_ROWS, out_names, s->units, &s->c[i].plot, err);
    ttb_recorder_free(&r);
  }
  study_problem_free(&pb);
  if (rc) {
    char msg[TTB_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err->msg);
    ttb_fail(err, rc, "v = %g v_cr, H_m = %g: %s", speed_factor[i / NFIELD], field[i % NFIELD],
             msg);
  }
  return rc;
}

/* Panel (speed k) of figure f as CSV: t, x1_over_L, one column per H_m. */
static int write_panel_csv(const char *dir, const study *s, const figure_spec *f, int k,
                           ttb_error *err) {
  const ttb_record *first = &s->c[k * NFIELD].plot;
  char names[NFIELD + 1][48], path[4096];
  const char *name_ptr[NFIELD + 1], *unit_ptr[NFIELD + 1];
  double row[NFIELD + 1];
  ttb_record rec;
  long i;
  int j, rc;
  name_ptr[0] = out_names[X1L];
  unit_ptr[0] = s->units[X1L];
  for (j = 0; j < NFIELD; j++) {
    snprintf(names[j + 1], sizeof names[j + 1], "%s_Hm%g", out_names[f->col], field[j]);
    name_ptr[j + 1] = names[j + 1];
    unit_ptr[j + 1] = s->units[f->col];
    if (s->c[k * NFIELD + j].plot.nrow != first->nrow)
      return ttb_fail(err, TTB_EINVAL, "v = %g v_cr: crossings with different output times",
                      speed_factor[k]);
  }
  if ((rc = ttb_record_init(&rec, NFIELD + 1, name_ptr, unit_ptr, first->nrow, err))) return rc;
  for (i = 0; i < first->nrow && rc == 0; i++) {
    row[0] = TTB_RECORD_AT(first, i, X1L);
    for (j = 0; j < NFIELD; j++) row[j + 1] = TTB_RECORD_AT(&s->c[k * NFIELD + j].plot, i, f->col);
    rc = ttb_record_append(&rec, TTB_RECORD_AT(first, i, -1), row, err);
  }
  snprintf(path, sizeof path, "%s/fig%d%c.csv", dir, f->number, 'a' + k);
  if (rc == 0) rc = ttb_csv_write(path, &rec, err);
  ttb_record_free(&rec);
  return rc;
}

/* Figure f as PNG: 2 x 2 panels (the speeds), one curve per H_m. */
static int write_figure(const char *dir, const study *s, const figure_spec *f, ttb_error *err) {
  ttb_curve curves[NSPEED][NFIELD];
  ttb_panel panels[NSPEED];
  char labels[NSPEED][NFIELD][48], titles[NSPEED][64], title[160], path[4096];
  int k, j;
  for (k = 0; k < NSPEED; k++) {
    for (j = 0; j < NFIELD; j++) {
      const crossing *c = &s->c[k * NFIELD + j];
      ttb_curve *cv = &curves[k][j];
      if (f->col == DAF)
        snprintf(labels[k][j], sizeof labels[k][j], "H_m = %g (DAF %.2f)", field[j],
                 c->stat[DAF].max_abs);
      else
        snprintf(labels[k][j], sizeof labels[k][j], "H_m = %g", field[j]);
      cv->label = labels[k][j];
      cv->x = &TTB_RECORD_AT(&c->plot, 0, X1L);
      cv->y = &TTB_RECORD_AT(&c->plot, 0, f->col);
      cv->n = c->plot.nrow;
      cv->stride = c->plot.ncol + 1;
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

/* summary.csv and its table: every quantity of every crossing. */
static int write_summary(const char *dir, const study *s, ttb_error *err) {
  char path[4096];
  ttb_atomic a;
  int i, q, rc;
  snprintf(path, sizeof path, "%s/summary.csv", dir);
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("speed_factor,v [m/s],hm", a.fp);
  printf("\n%-6s %5s", "v/v_cr", "H_m");
  for (q = 0; q < NQUANT; q++) {
    fprintf(a.fp, ",%s [%s]", quantities[q].name, s->units[quantities[q].col]);
    printf(" %14s", quantities[q].name);
  }
  fputc('\n', a.fp);
  printf("\n");
  for (i = 0; i < NCASE; i++) {
    fprintf(a.fp, "%g,%.10g,%g", speed_factor[i / NFIELD], speed_factor[i / NFIELD] * s->v_cr,
            field[i % NFIELD]);
    printf("%-6g %5g", speed_factor[i / NFIELD], field[i % NFIELD]);
    for (q = 0; q < NQUANT; q++) {
      fprintf(a.fp, ",%.10g", value_of(&s->c[i], &quantities[q]));
      printf(" %14.4e", value_of(&s->c[i], &quantities[q]));
    }
    fputc('\n', a.fp);
    printf("\n");
  }
  return ttb_atomic_commit(&a, err);
}

/* The crossing and quantity a published row refers to, or -1 (not in this sweep). */
static int match(const published_row *r, int *quant) {
  int k, j, fig = atoi(r->figure);
  if (fig < 4 || fig > 8 || r->irregular) return -1;
  for (*quant = 0; *quant < NQUANT; (*quant)++)
    if (strcmp(quantities[*quant].name, r->quantity) == 0) break;
  if (*quant == NQUANT) return -1;
  for (k = 0; k < NSPEED; k++)
    for (j = 0; j < NFIELD; j++)
      if (fabs(r->speed_factor - speed_factor[k]) < 1e-9 && r->hm == field[j])
        return k * NFIELD + j;
  return -1;
}

/* published_vs_computed.csv and its table. */
static int write_comparison(const char *dir, const study *s, const char *csv, ttb_error *err) {
  published_row *rows;
  char path[4096];
  ttb_atomic a;
  int n, i, q, c, used = 0, rc;
  if ((rc = published_read(csv, &rows, &n, err))) return rc;
  snprintf(path, sizeof path, "%s/published_vs_computed.csv", dir);
  if ((rc = ttb_atomic_open(&a, path, err))) {
    free(rows);
    return rc;
  }
  fputs("figure,quantity,speed_factor,hm,unit,published,computed,ratio\n", a.fp);
  printf("\npublished (paper, Section 4.2) vs computed (reconstructed parameters, not tuned)\n");
  printf("%-4s %-15s %6s %5s %12s %12s %8s %s\n", "fig", "quantity", "v/v_cr", "H_m",
         "published", "computed", "ratio", "unit");
  for (i = 0; i < n; i++) {
    double ours;
    if ((c = match(&rows[i], &q)) < 0) continue;
    ours = value_of(&s->c[c], &quantities[q]);
    fprintf(a.fp, "%s,%s,%g,%g,%s,%.10g,%.10g,%.6g\n", rows[i].figure, rows[i].quantity,
            rows[i].speed_factor, rows[i].hm, rows[i].unit, rows[i].value, ours,
            ours / rows[i].value);
    printf("%-4s %-15s %6g %5g %12.4e %12.4e %8.3f %s\n", rows[i].figure, rows[i].quantity,
           rows[i].speed_factor, rows[i].hm, rows[i].value, ours, ours / rows[i].value,
           rows[i].unit);
    used++;
  }
  printf("%d of %d published rows compared; the others need track irregularity or a speed "
         "sweep (later studies)\n", used, n);
  free(rows);
  return ttb_atomic_commit(&a, err);
}

static int setup(study *s, ttb_error *err) {
  study_problem pb;
  int k, rc;
  for (k = 0; k < NOUT; k++) {
    if ((s->cols[k] = study_index(&ttbi_model, 'y', out_names[k], err)) < 0) return s->cols[k];
    s->units[k] = ttbi_model.output_units[s->cols[k]];
  }
  if ((rc = study_problem_init(&pb, &ttbi_model, NULL, NULL, 0, 0, err))) return rc;
  rc = study_report(&pb, "vcr_R2", &s->v_cr, err); /* the defaults have H_m = 0 */
  study_problem_free(&pb);
  return rc;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "out/ttbi_study";
  static study s;
  ttb_error err;
  double t0, wall;
  int f, k, i, rc, threads = study_cores();

  if ((rc = setup(&s, &err))) goto done;
  printf("ttbi: %d crossings (v = 0.1, 0.25, 0.5, 1 v_cr; H_m = 0, 5, 10, 20, 30), "
         "v_cr = vcr_R2 = %.4f m/s, RK4 dt = %g s, x1/L from 0 to 2, %d threads\n",
         NCASE, s.v_cr, DT, threads);
  printf("parameters: the spec's reconstruction (shared/spec/ttbi-model.md), not fitted to "
         "the paper\n");
  t0 = study_now();
  rc = study_parallel(run_case, &s, NCASE, threads, &err);
  wall = study_now() - t0;
  if (rc || (rc = ttb_mkdirs(dir, &err))) goto done;
  printf("sweep: %.2f s wall time\n", wall);
  for (f = 0; f < NFIG; f++) {
    for (k = 0; k < NSPEED; k++)
      if ((rc = write_panel_csv(dir, &s, &figures[f], k, &err))) goto done;
    rc = write_figure(dir, &s, &figures[f], &err);
    if (rc == TTB_ENOGNUPLOT) {
      fprintf(stderr, "warning: %s\n", err.msg);
      rc = 0;
    } else if (rc) {
      goto done;
    }
  }
  if ((rc = write_summary(dir, &s, &err)) ||
      (rc = write_comparison(dir, &s, argc > 2 ? argv[2] : PUBLISHED_CSV, &err)))
    goto done;
  printf("\nresults in %s/: fig4.png .. fig%d.png, fig4a.csv .. fig%dd.csv, summary.csv, "
         "published_vs_computed.csv\n", dir, figures[NFIG - 1].number, figures[NFIG - 1].number);
done:
  if (rc) fprintf(stderr, "ttbi_study: %s\n", err.msg);
  for (i = 0; i < NCASE; i++) ttb_record_free(&s.c[i].plot);
  return rc ? 1 : 0;
}
