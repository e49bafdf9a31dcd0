/* ttbi_speed.c: the Figs. 9-11 speed sweep of ttbi, its figures and its published peaks. */
#define _POSIX_C_SOURCE 200809L
#include "ttbi_speed.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ttb_sweep_plot.h"
#include "ttb_sweep_run.h"
#include "ttbi.h"

#define PAPER_MU "0.05:3:0.01"
#define FIELDS "H_m=0,5,10,20,30"

static const char *const collected[TTBI_SPEED_NSTAT] = {
    "car_disp:max_abs", "car_acc:max_abs", "car_pitch:max_abs", "car_roll:max_abs",
    "daf_signed_right:max_abs"};

/* A panel of a figure: the statistic, its title and axis label. */
typedef struct panel_text {
  int stat;
  const char *title, *ylabel;
} panel_text;

typedef struct figure {
  int number, npanels;
  const char *what;
  panel_text panels[2];
} figure;

static const figure figures[] = {
    {9, 2, "maximum vertical displacement and acceleration of the car body",
     {{TTBI_SPEED_DISP, "(a) vertical displacement of the car body",
       "max |car body vertical displacement| [m]"},
      {TTBI_SPEED_ACC, "(b) vertical acceleration of the car body",
       "max |car body vertical acceleration| [m/s²]"}}},
    {10, 2, "maximum pitch and roll of the car body",
     {{TTBI_SPEED_PITCH, "(a) pitch of the car body", "max |car body pitch| [rad]"},
      {TTBI_SPEED_ROLL, "(b) roll of the car body", "max |car body roll| [rad]"}}},
    {11, 1, "DAF of the right bridge beam",
     {{TTBI_SPEED_DAF, NULL, "DAF = max |w_b(L/2, t)| / w_st, right beam [-]"}}},
};
#define NFIG ((int)(sizeof figures / sizeof figures[0]))

int ttbi_speed_define(ttb_sweep *s, const char *mu, double rtol, double atol, long samples,
                      ttb_error *err) {
  char speeds[TTB_SWEEP_TEXT];
  int k, rc = ttb_sweep_init(s, &ttbi_model, NULL, 0, err);
  if (rc) return rc;
  s->integ.rtol = rtol;
  s->integ.atol = atol;
  s->samples = samples;
  snprintf(speeds, sizeof speeds, "v=%s*vcr_R2", mu ? mu : PAPER_MU);
  if ((rc = ttb_sweep_vary(s, speeds, err)) == 0) rc = ttb_sweep_vary(s, FIELDS, err);
  for (k = 0; rc == 0 && k < TTBI_SPEED_NSTAT; k++) rc = ttb_sweep_collect(s, collected[k], err);
  if (rc) ttb_sweep_free(s);
  return rc;
}

/* Figure f as dir/fig<N>.png: its panels from the sweep's curves. */
static int write_figure(const char *dir, const ttbi_speed *sp, const figure *f, ttb_error *err) {
  ttb_sweep_panel p[2];
  ttb_panel panels[2];
  char path[4096], title[256];
  int k, made = 0, rc = 0;
  for (k = 0; k < f->npanels && rc == 0; k++) {
    if ((rc = ttb_sweep_panel_make(&sp->sweep, sp->results, f->panels[k].stat, &p[k], err))) break;
    made++;
    panels[k] = p[k].panel;
    panels[k].title = f->panels[k].title;
    panels[k].xlabel = "speed parameter μ = v / v_cr";
    panels[k].ylabel = f->panels[k].ylabel;
  }
  snprintf(title, sizeof title, "Fig. %d: %s against μ, v_cr = %.2f m/s", f->number, f->what,
           sp->sweep.axes[0].scale);
  snprintf(path, sizeof path, "%s/fig%d.png", dir, f->number);
  if (rc == 0) rc = ttb_figure(path, panels, f->npanels, 2, title, err);
  if (rc == TTB_ENOGNUPLOT) {
    fprintf(stderr, "warning: %s\n", err->msg);
    rc = 0;
  }
  for (k = 0; k < made; k++) ttb_sweep_panel_free(&p[k]);
  return rc;
}

int ttbi_speed_run(ttbi_speed *sp, const char *dir, ttb_error *err) {
  ttb_sweep *s = &sp->sweep;
  ttb_sweep_run_opts o;
  ttb_sweep_report rep;
  char path[4096];
  int f, rc;
  memset(sp, 0, sizeof *sp);
  rc = ttbi_speed_define(s, NULL, TTBI_SPEED_RTOL, TTBI_SPEED_ATOL, TTBI_SPEED_SAMPLES, err);
  if (rc) return rc;
  if (!(sp->results = malloc(sizeof(double) * (size_t)(s->npoints * s->nstats))))
    return ttb_fail(err, TTB_ENOMEM, "out of memory for %ld crossings", s->npoints);
  snprintf(path, sizeof path, "%s/fig9_11_sweep.csv", dir);
  ttb_sweep_run_defaults(&o);
  o.path = path;
  o.progress = isatty(STDERR_FILENO);
  printf("\nttbi: %ld crossings for Figs. 9-11 (mu = v / vcr_R2 = 0.05 .. 3 step 0.01, "
         "H_m = 0, 5, 10, 20, 30), dopri5 rtol %g, atol %g, %ld samples a crossing at least\n",
         s->npoints, s->integ.rtol, s->integ.atol, s->samples);
  fflush(stdout);
  if ((rc = ttb_sweep_run(s, &o, sp->results, &rep, err))) return rc;
  sp->seconds = rep.seconds;
  printf("speed sweep: %.2f s wall time on %d threads\n", rep.seconds, rep.threads);
  for (f = 0; f < NFIG && rc == 0; f++) rc = write_figure(dir, sp, &figures[f], err);
  return rc;
}

int ttbi_speed_quote(const ttbi_speed *sp, const published_row *r, double *value, double *mu) {
  const ttb_sweep *s = &sp->sweep;
  const ttb_sweep_axis *speed = &s->axes[0], *field = &s->axes[1];
  int stat, h;
  long j;
  if (r->irregular) return 0;
  if (strcmp(r->figure, "9a") == 0 && strcmp(r->quantity, "body_disp_max_over_speed") == 0)
    stat = TTBI_SPEED_DISP;
  else if (strcmp(r->figure, "11") == 0 && strcmp(r->quantity, "daf_max_over_speed") == 0)
    stat = TTBI_SPEED_DAF;
  else
    return 0;
  for (h = 0; h < field->n && field->factors[h] != r->hm; h++) {}
  if (h == field->n) return 0;
  *value = -1.0;
  for (j = 0; j < speed->n; j++) {
    double y = sp->results[(h * speed->n + j) * s->nstats + stat];
    if (y > *value) *value = y, *mu = speed->factors[j];
  }
  return 1;
}

void ttbi_speed_free(ttbi_speed *sp) {
  ttb_sweep_free(&sp->sweep);
  free(sp->results);
  memset(sp, 0, sizeof *sp);
}
