/* ttb_check_report.c: the report of a check: Markdown, HTML and the envelopes. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_check_report.h"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_figure.h"
#include "ttb_fs.h"
#include "ttb_sperling.h"
#include "ttb_text.h"

#define MAX_RESONANCES 4
#define LIMIT_MARKS 240 /* the limit as a dotted grey line of marks */
#define COMFORT_VERY_GOOD 1.0 /* m/s^2, EN 1990 Table A2.9: the level drawn on the comfort envelope */

/* The one way text from the user (the bridge's name, the bridge file's path
 * and name) reaches the report, by where it stands. ttb_check_report refuses
 * text holding a control byte before any of them runs. */

/* text with Markdown's punctuation escaped (a heading, a table cell). */
static void md_text(FILE *fp, const char *text) {
  for (; *text; text++) {
    if (strchr("\\`*_[]|#<>&!()\"'~$", *text)) fputc('\\', fp);
    fputc(*text, fp);
  }
}

/* text as a Markdown code span: fenced by one backtick more than its longest
 * run of backticks, padded by a space on each side, so no backtick in it
 * closes the span (CommonMark 6.1). */
static void md_code(FILE *fp, const char *text) {
  int run = 0, longest = 0, i;
  const char *c;
  for (c = text; *c; c++) {
    run = *c == '`' ? run + 1 : 0;
    if (run > longest) longest = run;
  }
  for (i = 0; i <= longest; i++) fputc('`', fp);
  fprintf(fp, " %s ", text);
  for (i = 0; i <= longest; i++) fputc('`', fp);
}

/* name + suffix as the target of a Markdown link or image: every byte but
 * letters, digits and - . _ percent-encoded (RFC 3986), so a space, a
 * parenthesis or a quote in a file name neither ends the target nor makes
 * it point elsewhere. */
static void md_target(FILE *fp, const char *name, const char *suffix) {
  const char *parts[2] = {name, suffix};
  int k;
  for (k = 0; k < 2; k++)
    for (const char *c = parts[k]; *c; c++) {
      unsigned char u = (unsigned char)*c;
      if (isalnum(u) || strchr("-._", u)) fputc(u, fp);
      else fprintf(fp, "%%%02X", u);
    }
}

/* text as HTML character data (the page's title). */
static void html_text(FILE *fp, const char *text) {
  for (; *text; text++) {
    switch (*text) {
    case '<': fputs("&lt;", fp); break;
    case '>': fputs("&gt;", fp); break;
    case '&': fputs("&amp;", fp); break;
    case '"': fputs("&quot;", fp); break;
    default: fputc(*text, fp);
    }
  }
}

static const char *verdict(int pass) { return pass ? "**pass**" : "**FAIL**"; }

static void bridge_table(FILE *fp, const ttb_bridge *b, const ttb_check_result *r) {
  double lo, hi;
  int j;
  fprintf(fp, "| bridge | |\n|---|---|\n");
  fprintf(fp, "| span L | %g m (simply supported) |\n", b->span);
  fprintf(fp, "| bending stiffness EI | %.4g N m² |\n", b->EI);
  fprintf(fp, "| mass per length | %.4g kg/m |\n", b->mass);
  fprintf(fp, "| structure | %s |\n", ttb_en_structure_name(b->structure));
  fprintf(fp, "| track | %s, %s maintenance |\n", b->ballasted ? "ballasted" : "direct fastening",
          b->careful_track ? "careful" : "standard");
  fprintf(fp, "| maximum line speed | %g km/h; checked %g to %g km/h in steps of %g km/h "
          "(%ld speeds) |\n", b->line_speed, b->lowest_speed, 1.2 * b->line_speed, b->speed_step,
          r->nspeeds);
  fprintf(fp, "| first frequency n₀ | %.3f Hz |\n", r->n0);
  fprintf(fp, "| modes | %d (up to %.1f Hz = max(30 Hz, 1.5 n₀, n₃), EN 1991-2 6.4.6.1.1(7)) |\n",
          r->modes, r->f_max);
  fprintf(fp, "| damping ζ | %.3f %% = %.3f %% (Table 6.6) + %.3f %% (Δζ, eq. 6.13) |\n",
          100 * r->zeta, 100 * r->zeta_table, 100 * r->dzeta);
  if (r->fe_deck)
    fprintf(fp, "| deck | a beam of %d finite elements (Euler–Bernoulli, lumped mass); Rayleigh "
            "damping C = a M + b K, a = %.4g 1/s, b = %.4g s: ζ at n₀ and mode %d, %.3f %% at "
            "mode %d between them (the lowest), more above |\n", r->elements, r->rayleigh_a,
            r->rayleigh_b, r->modes, 100 * r->zeta_low, r->zeta_low_mode);
  else
    fprintf(fp, "| deck | its %d sine modes, ζ in each |\n", r->modes);
  fprintf(fp, "| dynamic factors | Φ₂ = %.3f, Φ₃ = %.3f (L_Φ = L), used: %s |\n", r->phi2,
          r->phi3, b->careful_track ? "Φ₂" : "Φ₃");
  lo = hi = r->y_stat[0];
  for (j = 1; j < TTB_HSLM_TRAINS; j++) {
    if (r->y_stat[j] < lo) lo = r->y_stat[j];
    if (r->y_stat[j] > hi) hi = r->y_stat[j];
  }
  fprintf(fp, "| static midspan deflection | LM71 (α = 1): %.3f mm; HSLM-A: %.3f to %.3f mm |\n\n",
          1e3 * r->y_lm71, 1e3 * lo, 1e3 * hi);
}

static void criteria_table(FILE *fp, const ttb_hslm_train *trains, const ttb_check_result *r,
                           const char *phi) {
  const ttb_check_peak *a = &r->acc_max, *f = &r->factor_max;
  double cover = r->phi * r->y_lm71;
  fprintf(fp, "| criterion | value | limit | governing | result | margin |\n"
              "|---|---|---|---|---|---|\n");
  fprintf(fp, "| peak deck acceleration (EN 1990 A2.4.4.2.1) | %.3f m/s² | %.1f m/s² | HSLM-%s at "
          "%.1f km/h | %s | %+.1f %% |\n", a->value, r->acc_limit, trains[a->train].name,
          3.6 * a->speed, verdict(a->value <= r->acc_limit),
          100 * (r->acc_limit - a->value) / r->acc_limit);
  fprintf(fp, "| dynamic factor 1 + φ'dyn of the midspan deflection (EN 1991-2 6.4.6.5) | %.3f | "
          "%s = %.3f | HSLM-%s at %.1f km/h | %s | %+.1f %% |\n", f->value, phi, r->phi,
          trains[f->train].name, 3.6 * f->speed, verdict(f->value <= r->phi),
          100 * (r->phi - f->value) / r->phi);
  fprintf(fp, "| dynamic deflection (1 + φ'dyn) y_stat against %s y_LM71 (EN 1991-2 6.4.6.5(3)) | "
          "%.3f mm | %.3f mm | HSLM-%s | %s | %+.1f %% |\n\n", phi, 1e3 * r->dyn_deflection,
          1e3 * cover, trains[r->dyn_train].name, verdict(r->dyn_deflection <= cover),
          100 * (cover - r->dyn_deflection) / cover);
  if (!r->coupled) return;
  fprintf(fp, "| passengers' comfort | value | levels | governing | result |\n|---|---|---|---|---|\n");
  fprintf(fp, "| peak car-body vertical acceleration (EN 1990 A2.4.4.3.1, Table A2.9) | %.3f m/s² | "
          "1.0 very good, 1.3 good, 2.0 acceptable | HSLM-%s at %.1f km/h | %s |\n",
          r->body_max.value, trains[r->body_max.train].name, 3.6 * r->body_max.speed,
          ttb_en_comfort_level(r->body_max.value));
  fprintf(fp, "| Sperling's ride index Wz of a car body's record | %.2f | 1 very good, 2 good, 3 "
          "satisfactory, 4 acceptable for running | HSLM-%s at %.1f km/h | %s |\n\n", r->wz_max.value,
          trains[r->wz_max.train].name, 3.6 * r->wz_max.speed, ttb_sperling_grade(r->wz_max.value));
}

static void resonance_table(FILE *fp, const ttb_hslm_train *trains, const ttb_check_result *r) {
  int j, i;
  fprintf(fp, "| train | N | D [m] | d [m] | P [kN] | axles | resonance speeds n₀ D / i in range "
              "[km/h] | peak acceleration [m/s²] at [km/h] |\n|---|---|---|---|---|---|---|---|\n");
  for (j = 0; j < TTB_HSLM_TRAINS; j++) {
    double v[MAX_RESONANCES], best = 0.0, at = 0.0;
    long k;
    int n = ttb_check_resonances(r->n0, trains[j].D, r->speeds[0], r->speeds[r->nspeeds - 1], v,
                                 MAX_RESONANCES);
    for (k = 0; k < r->nspeeds; k++)
      if (r->acc[j * r->nspeeds + k] > best) best = r->acc[j * r->nspeeds + k], at = r->speeds[k];
    fprintf(fp, "| HSLM-%s | %d | %g | %g | %g | %d | ", trains[j].name, trains[j].N, trains[j].D,
            trains[j].d, trains[j].P / 1e3, trains[j].naxles);
    for (i = 0; i < n; i++) fprintf(fp, "%s%.1f (i = %d)", i ? ", " : "", 3.6 * v[i], (int)(r->n0 * trains[j].D / v[i] + 0.5));
    fprintf(fp, "%s | %.3f at %.1f |\n", n ? "" : "none", best, 3.6 * at);
  }
  fputc('\n', fp);
}

static void markdown(FILE *fp, const ttb_bridge *b, const ttb_hslm_train *trains,
                     const ttb_check_result *r, const char *name, int figures) {
  const char *phi = b->careful_track ? "Φ₂" : "Φ₃";
  int pass = r->acc_max.value <= r->acc_limit && r->factor_max.value <= r->phi;
  fprintf(fp, "# Dynamic check: ");
  md_text(fp, b->name[0] ? b->name : name);
  fprintf(fp, "\n\nEN 1991-2 6.4.6 dynamic analysis against the ten HSLM-A trains (Annex E) as "
              "%s on the simply supported span ",
          r->coupled ? "coupled vehicles (car bodies and bogies on their suspensions, wheelsets on "
                       "the deck, the axle forces P of the moving-force train; docs/hslm.md)"
                     : "moving axle loads");
  if (r->fe_deck) fprintf(fp, "as a beam of %d finite elements", r->elements);
  else fprintf(fp, "in %d sine modes", r->modes);
  fprintf(fp, ", every speed from %g to %g km/h. Bridge file: ", b->lowest_speed,
          1.2 * b->line_speed);
  md_code(fp, b->file);
  fprintf(fp, ". **Overall: %s.**\n\n", pass ? "passes" : "FAILS");
  bridge_table(fp, b, r);
  criteria_table(fp, trains, r, phi);
  if (figures) {
    fputs("![peak deck acceleration against speed](", fp);
    md_target(fp, name, "_check_acc.png");
    fputs(")\n![peak midspan deflection against speed](", fp);
    md_target(fp, name, "_check_disp.png");
    fputs(")\n", fp);
    if (r->coupled) {
      fputs("![peak car-body acceleration against speed](", fp);
      md_target(fp, name, "_check_comfort.png");
      fputs(")\n", fp);
    }
    fputc('\n', fp);
  }
  resonance_table(fp, trains, r);
  fprintf(fp, "Not covered here: track irregularities (φ''), continuous or skew spans, torsion and "
              "deck twist, %sreal trains other than HSLM-A. Sources of every number: docs/check.md and "
              "docs/hslm.md. Envelopes as data: ", r->coupled ? "" : "coupled vehicles and passenger "
          "comfort (`ttb check --vehicles coupled`), ");
  {
    char csv[4200];
    snprintf(csv, sizeof csv, "%s_check_sweep%s.csv", name, r->coupled ? "_A1" : "");
    md_code(fp, csv);
    if (r->coupled) {
      fputs(" … ", fp);
      snprintf(csv, sizeof csv, "%s_check_sweep_A10.csv", name);
      md_code(fp, csv);
    }
  }
  fprintf(fp, " (%ld crossings in %.2f s on %d threads).\n", r->nspeeds * TTB_HSLM_TRAINS,
          r->seconds, r->threads);
}

static int write_text(const char *path, const char *text, size_t len, FILE *log, ttb_error *err) {
  ttb_atomic a;
  int rc;
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  fwrite(text, 1, len, a.fp);
  if ((rc = ttb_atomic_commit(&a, err))) return rc;
  if (log) fprintf(log, "wrote %s\n", path);
  return 0;
}

static int write_html(const char *path, const char *md, size_t len, const char *title, FILE *log,
                      ttb_error *err) {
  cmark_parser *p;
  cmark_node *doc;
  char *body;
  ttb_atomic a;
  int rc;
  cmark_gfm_core_extensions_ensure_registered();
  if (!(p = cmark_parser_new(CMARK_OPT_DEFAULT)))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for %s", path);
  cmark_parser_attach_syntax_extension(p, cmark_find_syntax_extension("table"));
  cmark_parser_feed(p, md, len);
  doc = cmark_parser_finish(p);
  body = doc ? cmark_render_html(doc, CMARK_OPT_DEFAULT, cmark_parser_get_syntax_extensions(p)) : NULL;
  rc = body ? ttb_atomic_open(&a, path, err) : ttb_fail(err, TTB_ENOMEM, "out of memory for %s", path);
  if (rc == 0) {
    fputs("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>", a.fp);
    html_text(a.fp, title);
    fputs("</title><style>body{font-family:sans-serif;max-width:60em;margin:1em auto;font-size:"
          "10.5pt}table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;"
          "padding:2px 6px;text-align:left}img{width:49%}</style></head><body>\n", a.fp);
    fputs(body, a.fp);
    fputs("</body></html>\n", a.fp);
    if ((rc = ttb_atomic_commit(&a, err)) == 0 && log) fprintf(log, "wrote %s\n", path);
  }
  free(body);
  if (doc) cmark_node_free(doc);
  cmark_parser_free(p);
  return rc;
}

/* One envelope figure: values[train * nspeeds + j] against speed in km/h. */
static int envelope(const char *path, const ttb_hslm_train *trains, const ttb_check_result *r,
                    const double *values, double scale, const char *ylabel, const char *title,
                    double limit, const char *limit_label, ttb_error *err) {
  ttb_curve curves[TTB_HSLM_TRAINS + 2];
  char labels[TTB_HSLM_TRAINS][32];
  double *xy = malloc(sizeof(double) * 2 * (size_t)(r->nspeeds * TTB_HSLM_TRAINS + 4));
  double marks[2 * TTB_HSLM_TRAINS * MAX_RESONANCES], line[2 * LIMIT_MARKS];
  long n = 0, k;
  int j, i, nc = 0, rc;
  ttb_panel panel;
  if (!xy) return ttb_fail(err, TTB_ENOMEM, "out of memory for %s", path);
  for (j = 0; j < TTB_HSLM_TRAINS; j++) {
    double v[MAX_RESONANCES];
    int nr = ttb_check_resonances(r->n0, trains[j].D, r->speeds[0], r->speeds[r->nspeeds - 1], v,
                                  MAX_RESONANCES);
    double *c = xy + 2 * j * r->nspeeds;
    for (k = 0; k < r->nspeeds; k++) {
      c[2 * k] = 3.6 * r->speeds[k];
      c[2 * k + 1] = scale * values[j * r->nspeeds + k];
    }
    for (i = 0; i < nr; i++) { /* the mark on the curve, between the two speeds around it */
      long hi = 1;
      while (hi < r->nspeeds - 1 && r->speeds[hi] < v[i]) hi++;
      marks[2 * n] = 3.6 * v[i];
      marks[2 * n + 1] = c[2 * (hi - 1) + 1] + (c[2 * hi + 1] - c[2 * (hi - 1) + 1]) *
                         (v[i] - r->speeds[hi - 1]) / (r->speeds[hi] - r->speeds[hi - 1]);
      n++;
    }
    snprintf(labels[j], sizeof labels[j], "HSLM-%s", trains[j].name);
    curves[nc++] = (ttb_curve){labels[j], c, c + 1, r->nspeeds, 2, TTB_CURVE_AUTO, 0};
  }
  if (limit > 0.0) {
    for (i = 0; i < LIMIT_MARKS; i++) {
      line[2 * i] = 3.6 * (r->speeds[0] + (r->speeds[r->nspeeds - 1] - r->speeds[0]) * i /
                                              (LIMIT_MARKS - 1));
      line[2 * i + 1] = scale * limit;
    }
    curves[nc++] = (ttb_curve){limit_label, line, line + 1, LIMIT_MARKS, 2, TTB_CURVE_DATA, 0};
  }
  if (n > 0) curves[nc++] = (ttb_curve){"resonance n₀ D / i", marks, marks + 1, n, 2, TTB_CURVE_POINTS, 0};
  panel.title = title;
  panel.xlabel = "speed [km/h]";
  panel.ylabel = ylabel;
  panel.curves = curves;
  panel.ncurves = nc;
  rc = ttb_figure(path, &panel, 1, 1, NULL, err);
  free(xy);
  return rc;
}

int ttb_check_report(const ttb_bridge *b, const ttb_hslm_train *trains,
                     const ttb_check_result *r, const char *dir, const char *name, FILE *log,
                     ttb_error *err) {
  char path[4096], limit[64], title[TTB_CHECK_TEXT + 64];
  char *md = NULL;
  size_t len = 0;
  FILE *fp;
  int rc, figures = 1;
  const char *texts[3] = {b->name, b->file, name};
  for (rc = 0; rc < 3; rc++)
    if (ttb_text_has_control(texts[rc], 0)) {
      char shown[256];
      return ttb_fail(err, TTB_EINVAL, "the bridge's %s holds a control character: \"%s\"",
                      rc == 0 ? "name" : rc == 1 ? "file's path" : "file's name",
                      ttb_text_shown(shown, sizeof shown, texts[rc], 0));
    }
  if ((rc = ttb_mkdirs(dir, err))) return rc;
  snprintf(limit, sizeof limit, "limit %.1f m/s²", r->acc_limit);
  snprintf(title, sizeof title, "%s: peak deck acceleration", b->name[0] ? b->name : name);
  snprintf(path, sizeof path, "%s/%s_check_acc.png", dir, name);
  rc = envelope(path, trains, r, r->acc, 1.0, "peak deck acceleration [m/s²]", title,
                r->acc_limit, limit, err);
  if (rc == 0) {
    if (log) fprintf(log, "wrote %s\n", path);
    snprintf(limit, sizeof limit, "%s y_LM71", b->careful_track ? "Φ₂" : "Φ₃");
    snprintf(title, sizeof title, "%s: peak midspan deflection", b->name[0] ? b->name : name);
    snprintf(path, sizeof path, "%s/%s_check_disp.png", dir, name);
    rc = envelope(path, trains, r, r->disp, 1e3, "peak midspan deflection [mm]", title,
                  r->phi * r->y_lm71, limit, err);
    if (rc == 0 && log) fprintf(log, "wrote %s\n", path);
  }
  if (rc == 0 && r->coupled) {
    snprintf(title, sizeof title, "%s: peak car-body acceleration", b->name[0] ? b->name : name);
    snprintf(path, sizeof path, "%s/%s_check_comfort.png", dir, name);
    rc = envelope(path, trains, r, r->body, 1.0, "peak car-body acceleration [m/s²]", title,
                  COMFORT_VERY_GOOD, "EN 1990 A2.9: very good", err);
    if (rc == 0 && log) fprintf(log, "wrote %s\n", path);
  }
  if (rc == TTB_ENOGNUPLOT) {
    if (log) fprintf(log, "ttb: warning: %s; the report has no figures\n", err ? err->msg : "no gnuplot");
    figures = 0;
    rc = 0;
  }
  if (rc) return rc;
  if (!(fp = open_memstream(&md, &len))) return ttb_fail(err, TTB_ENOMEM, "out of memory");
  markdown(fp, b, trains, r, name, figures);
  fclose(fp);
  snprintf(path, sizeof path, "%s/%s_check.md", dir, name);
  rc = write_text(path, md, len, log, err);
  snprintf(path, sizeof path, "%s/%s_check.html", dir, name);
  snprintf(title, sizeof title, "Dynamic check: %s", b->name[0] ? b->name : name);
  if (rc == 0) rc = write_html(path, md, len, title, log, err);
  free(md);
  return rc;
}
