/*
 * ttb_check.h: the EN 1991-2 dynamic check of a simply supported bridge
 * against the ten HSLM-A trains (docs/check.md).
 *
 * The bridge (ttb_check_file.h) sets the shipped model hslm_bridge: span,
 * EI, mass, the damping ratio zeta = Table 6.6 + dzeta (6.13), and the modes
 * up to max(30 Hz, 1.5 n_0, n_3). One sweep (ttb_sweep.h, ttb_sweep_run.h)
 * runs every train (the model's parameter train) at every speed from the
 * lowest to 1.2 x the maximum line speed, collecting the peak deck
 * acceleration (the largest of midspan and quarter points) and the peak
 * midspan deflection. From them:
 *   acceleration   max over trains and speeds against 3.5 / 5 m/s^2
 *   dynamic factor 1 + phi'_dyn = max_v y_dyn / y_stat per train (y_stat the
 *                  static midspan deflection under that train, same modes),
 *                  against Phi_3 (standard track) or Phi_2 (careful)
 *   deflection     max (1 + phi'_dyn) y_stat,HSLM against Phi y_LM71: whether
 *                  the static design with Phi and Load Model 71 covers the
 *                  dynamic effect of the HSLM trains (EN 1991-2 6.4.6.5(3))
 *   resonance      v_i = n_0 D / i of each train, marked on the envelopes.
 * With a deck of finite elements (b->fe_deck: models/hslm_fe_bridge.lua,
 * arguments SPAN = L and ELEMENTS) the span is a beam of Hermite elements,
 * 4 per half-wave of the top mode unless the bridge gives its own count (the
 * top mode's frequency then within 0.9 % of the beam's: lumped mass, error
 * about 0.134 (i / N)^2, measured with ttb modes), and the damping is
 * Rayleigh's C = a M + b K through n_0 and the top mode n_modes at zeta:
 *   a = 2 zeta w1 w2 / (w1 + w2),  b = 2 zeta / (w1 + w2),
 * so that the modes in between have zeta_i = a / (2 w_i) + b w_i / 2 < zeta
 * (the lowest reported) and those above more. y_stat is then the beam's own
 * (FE_STATIC_MODES sine modes, within 3e-5 of the exact beam).
 * With coupled vehicles (b->coupled: one model per train,
 * models/hslm_coupled.lua, argument TRAIN) each train is its own sweep over the speeds, and the
 * passengers' comfort is collected as well: for every car body k the peak
 * max |car<k>_acc| and Sperling's Wz of its record (ttb_sweep.h's sperling
 * statistic, ttb_sperling.h); per crossing the largest over the cars, judged
 * against EN 1990 Table A2.9 (ttb_en_comfort_level) and Sperling's grades.
 */
#ifndef TTB_CHECK_H
#define TTB_CHECK_H

#include "ttb_check_file.h"
#include "ttb_integrate.h"
#include "ttb_model.h"
#include "ttb_status.h"

typedef struct ttb_check_opts {
  ttb_integrate_opts integ; /* dopri5, rtol 1e-4, atol from the acceleration limit by default */
  int user_atol;            /* integ.atol was given: keep it */
  int user_method;          /* integ.method was given: keep it (else bdf for a
                               finite-element deck, whose element modes make
                               dopri5's steps small) */
  int threads;              /* 0: every core */
  int resume;               /* keep the rows of an interrupted check's sweep file */
  const char *sweep_path;   /* the sweep's result file, or NULL; with coupled vehicles
                               each train's sweep writes PATH less .csv + _<train>.csv */
} ttb_check_opts;

void ttb_check_defaults(ttb_check_opts *o);

/* Extremes over the grid: the value, the train (index) and the speed [m/s]. */
typedef struct ttb_check_peak {
  double value;
  int train;
  double speed;
} ttb_check_peak;

typedef struct ttb_check_result {
  double n0, f_max;     /* first frequency, the bound of the modes [Hz] */
  int modes;
  double zeta_table, dzeta, zeta; /* ratios */
  double phi, phi2, phi3, acc_limit;
  double y_lm71;        /* static midspan deflection under LM71 [m] */
  double y_stat[TTB_HSLM_TRAINS];
  long nspeeds;
  double *speeds;       /* [m/s] */
  double *acc, *disp;   /* [train * nspeeds + j]: peak deck acceleration, midspan deflection */
  int coupled;          /* the trains ran as coupled vehicles: */
  double *body, *wz;    /* [train * nspeeds + j]: the largest car-body max |b| [m/s^2] and
                           Sperling Wz over the train's cars (NULL with moving forces) */
  ttb_check_peak body_max, wz_max;
  ttb_check_peak acc_max, disp_max, factor_max; /* factor: 1 + phi'_dyn */
  double dyn_deflection; /* (1 + phi'_dyn) y_stat of the governing train, the largest [m] */
  int dyn_train;
  int fe_deck, elements; /* the deck of finite elements and its elements (0: sine modes) */
  double rayleigh_a, rayleigh_b; /* its damping C = a M + b K [1/s, s] */
  double zeta_low;      /* its lowest modal damping ratio among the modes in use */
  int zeta_low_mode;
  double seconds;       /* wall time of the sweep */
  int threads;
} ttb_check_result;

/* *n = the elements of b's finite-element deck: b->elements, or 4 per
   half-wave of the top mode the standard asks for (4 x its number);
   TTB_EINVAL, naming the bridge's first frequency, when that is more than
   TTB_CHECK_ELEMENTS_MAX (a very soft bridge). */
int ttb_check_elements(const ttb_bridge *b, int *n, ttb_error *err);

/* Runs the check of b against trains with models[0] (hslm_bridge, all trains;
   with b->fe_deck hslm_fe_bridge with SPAN = b->span and ELEMENTS =
   ttb_check_elements) or, when b->coupled, models[j] for train j (hslm_coupled
   with TRAIN = j + 1). A deck of finite elements under coupled vehicles is
   refused. */
int ttb_check_run(const ttb_bridge *b, const ttb_hslm_train *trains,
                  const ttb_model *const *models, const ttb_check_opts *o, ttb_check_result *r,
                  ttb_error *err);
void ttb_check_free(ttb_check_result *r);

/* The result file of train tr's sweep with coupled vehicles, PATH less .csv + _<name>.csv,
   into buf; 1 when it does not fit. */
int ttb_check_train_path(const char *path, const ttb_hslm_train *tr, char *buf, size_t size);

/* The resonance speeds v_i = n0 D / i (i = 1, 2, ...) of a train within [lo, hi]
   into v (at most max); their number. */
int ttb_check_resonances(double n0, double D, double lo, double hi, double *v, int max);

#endif
