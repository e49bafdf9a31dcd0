/* ttbi_irregular.c: Figs. 12-14, the train at v_cr over random rails (eq. 10). */
#define _POSIX_C_SOURCE 200809L
#include "ttbi_irregular.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "published.h"
#include "study.h"
#include "ttb_csv.h"
#include "ttb_decimate.h"
#include "ttb_figure.h"
#include "ttb_fs.h"
#include "ttb_irregularity.h"
#include "ttb_parallel.h"
#include "ttb_params.h"
#include "ttb_psd.h"
#include "ttb_spectrum_plot.h"
#include "ttb_summary.h"
#include "ttbi.h"

#ifndef PUBLISHED_CSV
#define PUBLISHED_CSV "examples/data/published-responses.csv"
#endif

#define NFIELD 5
#define NCROSS (NFIELD + 1) /* the last: smooth rails, H_m = 0 */
#define DT 1e-4             /* the paper's RK4 step [s] */
#define CSV_COLUMNS 1000    /* the CSVs keep every extremum at this resolution in x1/L */
#define TWO_PI 6.283185307179586

static const double field[NFIELD] = {0, 5, 10, 20, 30};

enum { DISP, ACC, PITCH, ROLL, X1L, NOUT };
static const char *const out_names[NOUT] = {"car_disp", "car_acc", "car_pitch", "car_roll",
                                            "x1_over_L"};
static const char *const out_what[NOUT] = {
    "car body vertical displacement [m]", "car body vertical acceleration [m/s²]",
    "car body pitch [rad]", "car body roll [rad]", "x₁(t)/L"};

typedef struct crossing {
  ttb_summary_stat stat[NOUT];
  ttb_history rec;
} crossing;

typedef struct study {
  double v_cr, L;
  int cols[NOUT];
  const char *units[NOUT];
  ttb_irregularity_opts g;
  ttb_irregularity rails;
  double *x; /* the rails' positions */
  crossing c[NCROSS];
} study;

static double mean_square(const double *y, long n) {
  double sum = 0;
  long j;
  for (j = 0; j < n; j++) sum += y[j] * y[j];
  return sum / (double)n;
}

/* The rails of ttbi_irregular.h. */
static int make_rails(study *s, ttb_error *err) {
  long j;
  int rc;
  ttb_irregularity_defaults(&s->g);
  if ((rc = ttb_spectrum_named("paper", &s->g.spectrum, err))) return rc;
  s->g.x0 = -30, s->g.length = 150, s->g.seed = 1;
  if ((rc = ttb_irregularity_generate(&s->g, &s->rails, err))) return rc;
  if (!(s->x = malloc(sizeof(double) * (size_t)s->rails.n)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for the rails");
  for (j = 0; j < s->rails.n; j++) s->x[j] = s->rails.x0 + (double)j * s->rails.dx;
  return 0;
}

/* Crossing i (a ttb_job): H_m = field[i] on the rails, i = NFIELD smooth. */
static int run_case(void *ctx, int i, ttb_error *err) {
  study *s = ctx;
  ttb_instance *in = ttb_instance_new(&ttbi_model, err);
  int side, rc = in ? 0 : TTB_ENOMEM;
  if (!rc) rc = ttb_instance_set(in, "v", s->v_cr, err);
  if (!rc) rc = ttb_instance_set(in, "H_m", i < NFIELD ? field[i] : 0, err);
  for (side = 0; !rc && i < NFIELD && side < 2; side++) {
    ttb_samples smp = {s->rails.n, s->x, s->rails.rail[side], NULL, 0, 0};
    rc = ttb_instance_attach_samples(in, side ? "zeta_L" : "zeta_R", &smp, err);
  }
  if (!rc) /* update, coverage of the rails, equilibrium: ttb_simulate */
    rc = study_kept_crossing(in, DT, s->cols, NOUT, out_names, s->units, &s->c[i].rec,
                             s->c[i].stat, err);
  ttb_instance_free(in);
  return rc;
}

static int run_all(study *s, ttb_error *err) {
  ttb_instance *in;
  double t0;
  int k, rc, threads = ttb_cores();
  char text[400];
  for (k = 0; k < NOUT; k++) {
    if ((s->cols[k] = study_output(&ttbi_model, out_names[k], err)) < 0) return s->cols[k];
    s->units[k] = ttbi_model.output_units[s->cols[k]];
  }
  if (!(in = study_instance(&ttbi_model, NULL, NULL, 0, 0, err))) return err->status;
  rc = ttb_instance_report(in, "vcr_R2", &s->v_cr, err);
  s->L = in->p[ttb_param_index(&ttbi_model, "L")];
  ttb_instance_free(in);
  if (rc || (rc = make_rails(s, err))) return rc;
  printf("rails (eq. 10): %s\n", ttb_spectrum_describe(&s->g.spectrum, text, sizeof text));
  printf("  wavelengths %g to %g m: N = %ld lines w_k = k dw, k = %ld to %ld, dw = %.6g rad/m; "
         "seed %llu, independent rails; RMS %.3f mm over the band (right %.3f, left %.3f mm "
         "over x = %g to %g m)\n", s->g.lambda_min, s->g.lambda_max,
         s->rails.k_hi - s->rails.k_lo + 1, s->rails.k_lo, s->rails.k_hi, s->rails.domega,
         (unsigned long long)s->g.seed, 1e3 * sqrt(s->rails.variance),
         1e3 * sqrt(mean_square(s->rails.rail[0], s->rails.n)),
         1e3 * sqrt(mean_square(s->rails.rail[1], s->rails.n)), s->g.x0,
         s->g.x0 + s->g.length);
  printf("ttbi at v = v_cr = %.4f m/s over them, H_m = 0, 5, 10, 20, 30, and on smooth rails "
         "at H_m = 0: %d crossings, RK4 dt = %g s, %d threads\n", s->v_cr, NCROSS, DT, threads);
  t0 = ttb_now();
  if ((rc = ttb_parallel(run_case, s, NCROSS, threads, err)) == 0)
    printf("crossings: %.2f s wall time\n", ttb_now() - t0);
  return rc;
}

/* Fig. 12: the rails against x/L (two panels), their CSV and spectra. */
static int write_fig12(const char *dir, const study *s, ttb_error *err) {
  static const char *const names[3] = {"x_over_L", "zeta_R", "zeta_L"};
  static const char *const units[3] = {"1", "m", "m"};
  const ttb_irregularity *r = &s->rails;
  const double lo = TWO_PI / s->g.lambda_max, hi = TWO_PI / s->g.lambda_min;
  double *xl = malloc(sizeof(double) * (size_t)r->n), W[400], G[400], row[3];
  ttb_curve curves[2] = {{0}};
  ttb_panel panels[2];
  ttb_spectrum_curve sc[3];
  ttb_psd psd[2];
  ttb_history rec;
  char path[4096], title[256];
  long j;
  int k, rc, made = 0;
  if (!xl) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  for (j = 0; j < r->n; j++) xl[j] = s->x[j] / s->L;
  if ((rc = ttb_history_init(&rec, 3, names, units, r->n, err))) goto done;
  for (j = 0; j < r->n && !rc; j++) {
    row[0] = xl[j], row[1] = r->rail[0][j], row[2] = r->rail[1][j];
    rc = ttb_history_append(&rec, s->x[j], row, err); /* the "t" column holds x [m] */
  }
  snprintf(path, sizeof path, "%s/fig12.csv", dir);
  if (!rc) rc = ttb_csv_write(path, &rec, err);
  ttb_history_free(&rec);
  for (k = 0; k < 2 && !rc; k++) {
    curves[k].label = NULL, curves[k].x = xl, curves[k].y = r->rail[k], curves[k].n = r->n;
    curves[k].stride = 1;
    panels[k].title = k ? "(b) left rail" : "(a) right rail";
    panels[k].xlabel = "x/L (x from the bridge's entry, L = 50 m)";
    panels[k].ylabel = k ? "ζ_L [m]" : "ζ_R [m]";
    panels[k].curves = &curves[k], panels[k].ncurves = 1;
  }
  snprintf(title, sizeof title, "Fig. 12: random track irregularity, eq. 10 (A_r = %.4g m²/(rad/m), "
           "λ = %g-%g m, N = %ld, seed %llu)", s->g.spectrum.A, s->g.lambda_min, s->g.lambda_max,
           r->k_hi - r->k_lo + 1, (unsigned long long)s->g.seed);
  snprintf(path, sizeof path, "%s/fig12.png", dir);
  if (!rc) rc = ttb_figure(path, panels, 2, 2, title, err);
  if (rc == TTB_ENOGNUPLOT) goto done;
  for (k = 0; k < 400; k++) {
    W[k] = lo * pow(hi / lo, k / 399.0);
    G[k] = ttb_spectrum_psd(&s->g.spectrum, W[k]);
  }
  sc[0].label = "eq. 10, G = 2 A_r (ω/ω₀)⁻²", sc[0].omega = W, sc[0].G = G, sc[0].n = 400;
  sc[0].dots = 0;
  for (k = 0; k < 2 && !rc; k++, made++) {
    if ((rc = ttb_psd_welch(r->rail[k], r->n, r->dx, (long)(s->g.lambda_max / r->dx) / 2 * 2,
                            &psd[k], err)))
      break;
    sc[k + 1].label = k ? "left rail (periodogram, 120 m)" : "right rail (periodogram, 120 m)";
    sc[k + 1].omega = psd[k].omega, sc[k + 1].G = psd[k].G, sc[k + 1].n = psd[k].nfreq;
    sc[k + 1].dots = 1;
  }
  snprintf(path, sizeof path, "%s/fig12_spectrum.png", dir);
  if (!rc) rc = ttb_spectrum_plot(path, "Fig. 12: the rails' spectra over eq. 10's", "m²/(rad/m)",
                                  sc, 3, lo / 2, hi * 2, err);
  for (k = 0; k < made; k++) ttb_psd_free(&psd[k]);
done:
  free(xl);
  return rc;
}

/* Fig. 13 or 14: outputs a and b of the five irregular crossings, (a) and (b). */
static int write_fig(const char *dir, const study *s, int number, int a, int b, ttb_error *err) {
  const int outs[2] = {a, b};
  const ttb_history *first = &s->c[0].rec;
  const double *x = &TTB_HISTORY_AT(first, 0, X1L);
  char names[2 * NFIELD + 1][48], labels[NFIELD][32], path[4096], title[256];
  const char *name_ptr[2 * NFIELD + 1], *unit_ptr[2 * NFIELD + 1];
  double row[2 * NFIELD + 1];
  ttb_curve curves[2][NFIELD] = {{{0}}};
  ttb_panel panels[2];
  unsigned char *keep = calloc((size_t)first->nrow + 1, 1);
  ttb_history rec;
  long i;
  int j, p, rc;
  if (!keep) return ttb_fail(err, TTB_ENOMEM, "out of memory for fig. %d", number);
  name_ptr[0] = out_names[X1L], unit_ptr[0] = s->units[X1L];
  for (p = 0; p < 2; p++)
    for (j = 0; j < NFIELD; j++) {
      const ttb_history *c = &s->c[j].rec;
      int col = 1 + p * NFIELD + j;
      snprintf(names[col], sizeof names[col], "%s_Hm%g", out_names[outs[p]], field[j]);
      name_ptr[col] = names[col], unit_ptr[col] = s->units[outs[p]];
      ttb_decimate_mark(c->nrow, x, &TTB_HISTORY_AT(c, 0, outs[p]), c->ncol + 1, x[0],
                        TTB_HISTORY_AT(first, first->nrow - 1, X1L), CSV_COLUMNS, keep);
      snprintf(labels[j], sizeof labels[j], "H_m = %g", field[j]);
      curves[p][j].label = labels[j], curves[p][j].x = x;
      curves[p][j].y = &TTB_HISTORY_AT(c, 0, outs[p]);
      curves[p][j].n = c->nrow, curves[p][j].stride = c->ncol + 1;
    }
  if ((rc = ttb_history_init(&rec, 2 * NFIELD + 1, name_ptr, unit_ptr, 4 * CSV_COLUMNS, err))) {
    free(keep);
    return rc;
  }
  for (i = 0; i < first->nrow && rc == 0; i++) {
    if (!keep[i]) continue;
    row[0] = TTB_HISTORY_AT(first, i, X1L);
    for (p = 0; p < 2; p++)
      for (j = 0; j < NFIELD; j++) row[1 + p * NFIELD + j] = TTB_HISTORY_AT(&s->c[j].rec, i, outs[p]);
    rc = ttb_history_append(&rec, TTB_HISTORY_AT(first, i, -1), row, err);
  }
  snprintf(path, sizeof path, "%s/fig%d.csv", dir, number);
  if (rc == 0) rc = ttb_csv_write(path, &rec, err);
  ttb_history_free(&rec);
  free(keep);
  for (p = 0; p < 2; p++) {
    panels[p].title = p ? "(b)" : "(a)";
    panels[p].xlabel = out_what[X1L];
    panels[p].ylabel = out_what[outs[p]];
    panels[p].curves = curves[p], panels[p].ncurves = NFIELD;
  }
  snprintf(title, sizeof title, "Fig. %d: car body at v = v_cr = %.2f m/s on irregular rails "
           "(fig. 12), five H_m", number, s->v_cr);
  snprintf(path, sizeof path, "%s/fig%d.png", dir, number);
  return rc ? rc : ttb_figure(path, panels, 2, 2, title, err);
}

/* The value of published quantity q at H_m = 0 on crossing c. */
static double quantity_of(const crossing *c, const char *q) {
  if (strcmp(q, "body_acc_rms") == 0) return c->stat[ACC].rms;
  if (strcmp(q, "body_pitch_max") == 0) return c->stat[PITCH].max_abs;
  if (strcmp(q, "body_roll_max") == 0) return c->stat[ROLL].max_abs;
  return NAN;
}

/* The summary, the ratios to smooth rails, and the published rows of the
   figures first .. last beside ours. */
static int write_tables(const char *dir, const study *s, const ttbi_irregular_study *st,
                        const char *csv, ttb_error *err) {
  published_row *rows, mine[8];
  double ours[8];
  char path[4096];
  ttb_atomic a;
  int n, i, k, used = 0, rc;
  snprintf(path, sizeof path, "%s/irregular_summary.csv", dir);
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fputs("rails,hm,body_disp_max [m],body_acc_rms [m/s^2],body_acc_max [m/s^2],"
        "body_pitch_max [rad],body_roll_max [rad]\n", a.fp);
  printf("\n%-9s %5s %14s %14s %14s %14s %14s\n", "rails", "H_m", "body_disp_max",
         "body_acc_rms", "body_acc_max", "body_pitch_max", "body_roll_max");
  for (i = 0; i < NCROSS; i++) {
    const ttb_summary_stat *t = s->c[i].stat;
    const char *rails = i < NFIELD ? "irregular" : "smooth";
    double hm = i < NFIELD ? field[i] : 0;
    fprintf(a.fp, "%s,%g,%.10g,%.10g,%.10g,%.10g,%.10g\n", rails, hm, t[DISP].max_abs, t[ACC].rms,
            t[ACC].max_abs, t[PITCH].max_abs, t[ROLL].max_abs);
    printf("%-9s %5g %14.4e %14.4e %14.4e %14.4e %14.4e\n", rails, hm, t[DISP].max_abs, t[ACC].rms,
           t[ACC].max_abs, t[PITCH].max_abs, t[ROLL].max_abs);
  }
  if ((rc = ttb_atomic_commit(&a, err))) return rc;
  printf("\nirregular over smooth rails at v_cr, H_m = 0 (ours; the paper's statements):\n"
         "  RMS car acceleration x %.2f (paper: 0.3665 over 0.1384 m/s², 'about 2.6 times'; "
         "over its other smooth value 0.328, x 1.12)\n"
         "  max pitch x %.2f (paper: 1.35e-3 over 1.18e-3 rad, 'about 15 %%')\n"
         "  max roll x %.1f (paper: 3.28e-4 over 1.87e-5 rad, 'about 17.5 times')\n",
         s->c[0].stat[ACC].rms / s->c[NFIELD].stat[ACC].rms,
         s->c[0].stat[PITCH].max_abs / s->c[NFIELD].stat[PITCH].max_abs,
         s->c[0].stat[ROLL].max_abs / s->c[NFIELD].stat[ROLL].max_abs);
  if ((rc = published_read(csv, &rows, &n, err))) return rc;
  for (i = 0; i < n && used < 8; i++) {
    k = atoi(rows[i].figure);
    if (!rows[i].irregular || k < st->first || k > st->last || rows[i].hm != 0 ||
        fabs(rows[i].speed_factor - 1) > 1e-9 || isnan(quantity_of(&s->c[0], rows[i].quantity)))
      continue;
    mine[used] = rows[i];
    ours[used++] = quantity_of(&s->c[0], rows[i].quantity);
  }
  free(rows);
  if (!used) return 0;
  printf("\npublished (paper, Section 4.4) vs computed (reconstructed parameters, our rails)\n");
  snprintf(path, sizeof path, "%s/%s", dir, st->table);
  return published_compare_write(path, st->append, mine, ours, NULL, used, err);
}

int ttbi_irregular_main(const ttbi_irregular_study *st, int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : st->dir;
  static study s;
  ttb_error err;
  int f, i, rc;
  ttb_error_clear(&err);
  if ((rc = run_all(&s, &err)) || (rc = ttb_mkdirs(dir, &err))) goto done;
  for (f = st->first; f <= st->last && rc == 0; f++) {
    rc = f == 12 ? write_fig12(dir, &s, &err)
                 : write_fig(dir, &s, f, f == 13 ? DISP : PITCH, f == 13 ? ACC : ROLL, &err);
    if (rc == TTB_ENOGNUPLOT) {
      fprintf(stderr, "warning: %s\n", err.msg);
      rc = 0;
    }
  }
  if (rc == 0) rc = write_tables(dir, &s, st, argc > 2 ? argv[2] : PUBLISHED_CSV, &err);
  if (rc == 0) {
    printf("\nresults in %s/: fig%d.png", dir, st->first);
    if (st->last > st->first) printf(" .. fig%d.png", st->last);
    printf(", their CSVs, irregular_summary.csv, %s\n", st->table);
  }
done:
  if (rc) fprintf(stderr, "%s: %s\n", st->name, err.msg);
  for (i = 0; i < NCROSS; i++) ttb_history_free(&s.c[i].rec);
  ttb_irregularity_free(&s.rails);
  free(s.x);
  return rc ? 1 : 0;
}
