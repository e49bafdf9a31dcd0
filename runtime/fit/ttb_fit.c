/* ttb_fit.c: the fit job and the `ttb fit` command. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_fit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_fit_eval.h"
#include "ttb_fit_report.h"
#include "ttb_fit_file.h"
#include "ttb_lsq.h"

#define ZERO_COLUMN 1e-12 /* |J e_k| below this times the largest column: no effect */
#define RCOND_MIN 1e-10   /* smallest / largest eigenvalue of the scaled J^T J */
#define WEAK_ENTRY 0.3    /* eigenvector entries naming the unidentifiable parameters */

static int lsq_eval(void *ctx, const double *theta, double *r, double *J, ttb_error *err) {
  return ttb_fit_residuals((const ttb_fit_problem *)ctx, theta, r, J, err);
}

void ttb_fit_result_free(ttb_fit_result *res) {
  free(res->theta);
  free(res->model0);
  free(res->identifiable);
  memset(res, 0, sizeof *res);
}

static void warn(ttb_fit_result *res, const char *fmt, const char *name) {
  size_t n = strlen(res->warnings);
  snprintf(res->warnings + n, sizeof res->warnings - n, fmt, name);
}

/* Flags parameters with a zero Jacobian column or in a near null space of J. */
static void identifiability(const ttb_fit_problem *pb, const double *J, const ttb_lsq_result *lr,
                            ttb_fit_result *res) {
  const int nf = pb->nf;
  double *cn = malloc(sizeof(double) * (size_t)(nf + nf + nf * nf)), big = 0.0;
  double *ev = cn ? cn + nf : NULL, *vec = ev ? ev + nf : NULL;
  int k;
  if (!cn) return;
  ttb_lsq_scaled_eigen(pb->nobs, nf, J, cn, ev, vec);
  for (k = 0; k < nf; k++) big = fmax(big, cn[k]);
  for (k = 0; k < nf; k++)
    if (!(cn[k] > ZERO_COLUMN * big)) {
      res->identifiable[k] = 0;
      warn(res, "warning: %s is not identifiable: it has no effect on the data (zero Jacobian "
                "column)\n", pb->par[k].name);
    }
  if (!(ev[0] >= RCOND_MIN * ev[nf - 1]))
    for (k = 0; k < nf; k++)
      if (res->identifiable[k] && fabs(vec[k]) > WEAK_ENTRY) {
        res->identifiable[k] = 0;
        warn(res, "warning: %s is not identifiable: the data determine it only in combination "
                  "with others (ill-conditioned covariance)\n", pb->par[k].name);
      }
  if (!lr->cov_ok)
    for (k = 0; k < nf; k++)
      if (res->identifiable[k]) {
        res->identifiable[k] = 0;
        warn(res, "warning: %s: no covariance (singular or ill-conditioned J^T J)\n",
             pb->par[k].name);
      }
  free(cn);
}

static void statistics(const ttb_fit_problem *pb, const ttb_lsq_result *lr, ttb_fit_result *res) {
  const int nf = pb->nf;
  double s2 = pb->nobs > nf ? 2.0 * lr->cost / (double)(pb->nobs - nf) : NAN;
  int i, j;
  for (i = 0; i < nf; i++) {
    double scale = pb->par[i].log ? res->value[i] : 1.0;
    res->se[i] = res->identifiable[i] ? scale * sqrt(s2 * lr->cov[i + i * nf]) : NAN;
    for (j = 0; j < nf; j++)
      res->corr[i + j * nf] =
          res->identifiable[i] && res->identifiable[j]
              ? lr->cov[i + j * nf] / sqrt(lr->cov[i + i * nf] * lr->cov[j + j * nf])
              : NAN;
  }
}

int ttb_fit_solve(const ttb_fit_problem *pb, FILE *log, ttb_fit_result *res, ttb_error *err) {
  const int nf = pb->nf;
  const long n = pb->nobs;
  ttb_lsq_problem lp;
  ttb_lsq_result lr;
  double *lower, *upper, *J;
  int k, rc;
  long i;
  memset(res, 0, sizeof *res);
  memset(&lr, 0, sizeof lr);
  res->nf = nf;
  res->nobs = n;
  res->theta = malloc(sizeof(double) * (size_t)(nf * (6 + 2 * nf)));
  res->model0 = malloc(sizeof(double) * (size_t)n * (size_t)(4 + nf));
  res->identifiable = malloc(sizeof(int) * (size_t)nf);
  if (!res->theta || !res->model0 || !res->identifiable) {
    ttb_fit_result_free(res);
    return ttb_fail(err, TTB_ENOMEM, "out of memory for %ld observations", n);
  }
  res->start = res->theta + nf, res->value = res->start + nf, res->se = res->value + nf;
  res->corr = res->se + nf, lower = res->corr + nf * nf, upper = lower + nf;
  lr.cov = upper + nf;
  res->model = res->model0 + n, res->r0 = res->model + n, res->r = res->r0 + n;
  J = res->r + n;
  ttb_fit_theta_start(pb, res->theta);
  ttb_fit_theta_bounds(pb, lower, upper);
  for (k = 0; k < nf; k++) res->start[k] = pb->par[k].start, res->identifiable[k] = 1;
  if ((rc = ttb_fit_eval(pb, res->theta, res->model0, NULL, err))) goto fail;

  memset(&lp, 0, sizeof lp);
  lp.n = nf, lp.m = n, lp.lower = lower, lp.upper = upper;
  lp.loss = pb->loss, lp.loss_scale = pb->loss_scale;
  lp.max_iterations = pb->max_iterations, lp.tolerance = pb->tolerance;
  lp.log = log, lp.eval = lsq_eval, lp.ctx = (void *)pb;
  if ((rc = ttb_lsq_solve(&lp, res->theta, &lr, err))) goto fail;
  res->iterations = lr.iterations, res->evaluations = lr.evaluations;
  res->cost0 = lr.cost0, res->cost = lr.cost, res->seconds = lr.seconds;
  res->converged = lr.converged;
  snprintf(res->message, sizeof res->message, "%s", lr.message);

  if ((rc = ttb_fit_eval(pb, res->theta, res->model, J, err))) goto fail;
  for (i = 0; i < n; i++) {
    const ttb_fit_obs *o = &pb->obs[i];
    res->r0[i] = o->weight * (res->model0[i] - o->value);
    res->r[i] = o->weight * (res->model[i] - o->value);
    for (k = 0; k < nf; k++) J[i * nf + k] *= o->weight;
  }
  for (k = 0; k < nf; k++) res->value[k] = ttb_fit_param_value(pb, k, res->theta[k]);
  identifiability(pb, J, &lr, res);
  statistics(pb, &lr, res);
  return 0;
fail:
  ttb_fit_result_free(res);
  return rc;
}
