/*
 * ttb_fit_file.h: a fit description as read from FIT.lua, before it is
 * checked against a model.
 *
 * A fit file is Lua 5.4 run in the sandbox (ttb_sandbox.h: no os, io, require, load);
 * it calls, in any order:
 *
 *   model "two_mass_chain"            -- a shipped name or a model file (.lua,
 *                                     -- relative to the fit file)
 *   fit { "c1", start = 1, lower = 1e-3, upper = 100, log = true }
 *   fix { F0 = 1.0, W = 15 }          -- overrides for every run
 *   input { zeta_R = "rails.csv" }    -- input profiles for every run (relative
 *                                     -- to the fit file; ttb_profile.h)
 *   data { "y1.csv", output = "y1", column = "y1", weights = "w",
 *          weight = 1, set = { F0 = 2 }, length = "L", speed = "v" }
 *   features { "published-responses.csv",
 *              quantities = { body_disp_max = { "body_disp", "max_abs" },
 *                             y_at_2 = { "y1", "at", time = 2.0 } },
 *              columns = { speed_factor = { "v", 72.32 }, hm = "H_m" },
 *              select = { with_irregularity = 0 }, ignore = { "figure", "unit" },
 *              relative = true, set = { ... } }
 *   curve { "daf_curve.csv", x = "mu", y = "daf", param = "v", scale = 72.32,
 *           output = "daf_signed_right", stat = "max_abs",
 *           select = { H_m = 0 }, relative = true, set = { ... } }
 *   -- data, features and curve take irregularity = "paper,seed=1": random rails
 *   -- of ttb_rails.h (the spec of ttb sweep --irregularity) for their runs alone
 *   loss { "huber", scale = 1e-3 }    -- "none" (default), "huber", "cauchy"
 *   solver { method = "dopri5", dt = 0, rtol = 1e-8, atol = 1e-12,
 *            linear_solver = "auto", max_order = 2, hht_alpha = -0.05, max_iterations = 100,
 *            threads = 0, from_rest = false,
 *            t_end = 0, feature_outputs = 1000, tolerance = 1e-10 }
 *
 * data: a time history CSV (header line; first column t [s] or x1/L, the
 * latter turned into t = x1/L * <length> / <speed>); the value column is
 * `column`, else the one named like `output`, else the second; `weights`
 * names an optional column multiplying each residual (1/sigma), `weight` a
 * factor for the whole set. features: one row per scalar feature, columns
 * `quantity` and `value` (optionally `weight`, `time`), every other column a
 * model parameter, a column mapped by `columns` to a parameter (times a
 * scale), a `select`ed or an `ignore`d one; relative = true divides each
 * residual by |value| (features of different units fitted together). Rows whose quantity is not in
 * `quantities` are skipped; without `quantities`, quantity "<output>_max" is
 * max |output|, "<output>_rms" its RMS. curve: one statistic over a grid of a
 * parameter (a resonance curve, a `ttb sweep` file), a features table in
 * which every row is a run at parameter `param` = scale * x (default: the
 * parameter named x, scale 1) and measures the statistic `stat` of `output`
 * (default: from a column y named "OUTPUT:STAT", as ttb sweep writes them),
 * its value in column y; other columns named like parameters set them, the
 * rest are ignored.
 */
#ifndef TTB_FIT_FILE_H
#define TTB_FIT_FILE_H

#include "ttb_rails.h"
#include "ttb_status.h"

#define TTB_WHERE_MAX 320 /* "file:line:" of a call in the fit file */

typedef struct ttb_fit_spec_param {
  char *name;
  double start, lower, upper; /* lower = -HUGE_VAL / upper = HUGE_VAL: unbounded */
  int log;                    /* fitted as log(value) */
  char where[TTB_WHERE_MAX];
} ttb_fit_spec_param;

typedef struct ttb_fit_assign { /* name = value */
  char *name;
  double value;
} ttb_fit_assign;

typedef struct ttb_fit_input { /* input = "profile.csv" */
  char *name, *file;           /* file resolved against the fit file's directory */
} ttb_fit_input;

typedef struct ttb_fit_quantity { /* a features row's quantity and what it measures */
  char *quantity, *output, *stat; /* stat: max_abs, max, min, rms, at */
  double time;                    /* for stat "at" (a time column overrides it) */
} ttb_fit_quantity;

typedef struct ttb_fit_colmap { /* a features column that sets a parameter */
  char *column, *param;
  double scale;
} ttb_fit_colmap;

typedef struct ttb_fit_spec_data {
  int features;       /* 0: time history, 1: features table */
  int curve;          /* features of a curve: quantities[0] for every row, value column
                         `column`, columns not named like parameters ignored */
  int relative;       /* features: residuals relative to each value (weight / |value|) */
  char *file;         /* resolved against the fit file's directory */
  char where[TTB_WHERE_MAX];
  char *output, *column, *weights, *length, *speed;
  double weight;
  ttb_fit_assign *sets;
  int nsets;
  ttb_fit_quantity *quantities;
  int nquantities;
  ttb_fit_colmap *columns;
  int ncolumns;
  ttb_fit_assign *select;
  int nselect;
  char **ignore;
  int nignore;
  ttb_rails *rails;   /* irregularity = "SPEC": random rails of this set's runs, or NULL */
} ttb_fit_spec_data;

typedef enum ttb_fit_loss { TTB_LOSS_NONE = 0, TTB_LOSS_HUBER, TTB_LOSS_CAUCHY } ttb_fit_loss;

typedef struct ttb_fit_spec {
  char *file;  /* the fit file */
  char *model; /* as given, a .lua path resolved against the fit file */
  char model_where[TTB_WHERE_MAX];
  ttb_fit_spec_param *params;
  int nparams;
  ttb_fit_assign *fixed;
  int nfixed;
  ttb_fit_input *inputs;
  int ninputs;
  char inputs_where[TTB_WHERE_MAX];
  ttb_fit_spec_data *data;
  int ndata;
  ttb_fit_loss loss;
  double loss_scale;
  /* solver */
  char solver_where[TTB_WHERE_MAX];
  char *method, *linear_solver; /* NULL: the defaults */
  double dt, rtol, atol, t_end, tolerance, hht_alpha;
  int max_order, max_iterations, threads, from_rest, feature_outputs;
} ttb_fit_spec;

/* Empty spec with the solver defaults: dopri5, rtol 1e-8, atol 1e-12,
   100 iterations, threads 0 (= all cores), 1000 feature output intervals,
   tolerance 1e-10 (relative change of the cost and of the step). */
void ttb_fit_spec_init(ttb_fit_spec *s);

/* Runs fit file `path` in the sandbox into s (initialised here). A Lua error,
   an unknown call or field, or a value of the wrong type is TTB_EINVAL with
   "file:line: message". Nothing is checked against a model yet. */
int ttb_fit_spec_load(const char *path, ttb_fit_spec *s, ttb_error *err);

void ttb_fit_spec_free(ttb_fit_spec *s);

#endif
