/*
 * ttb_fit_report.h: what a fit tells its user: the table of fitted values,
 * standard errors and correlations, the warnings, the residuals before and
 * after, the result file of name=value lines, and the plot of data, initial
 * and fitted model.
 */
#ifndef TTB_FIT_REPORT_H
#define TTB_FIT_REPORT_H

#include <stdio.h>

#include "ttb_fit.h"

/* Fitted values, correlations, warnings and per data set RMS residuals; every
   residual too when there are at most max_rows observations. */
void ttb_fit_report_print(FILE *fp, const ttb_fit_problem *pb, const ttb_fit_result *res,
                          long max_rows);

/*
 * Writes, in out_dir (created if missing), atomically:
 *   <name>_fit.txt        name=value per fitted parameter (comments: se, cost),
 *                         the overrides `ttb run` takes with --set;
 *   <name>_residuals.csv  every observation: data set, line, output, statistic,
 *                         time, value, weight, model and residual before and after;
 *   <name>_fit.png        one panel per data set (a missing gnuplot: a warning on log).
 */
int ttb_fit_report_write(const char *out_dir, const char *name, const ttb_fit_problem *pb,
                         const ttb_fit_result *res, FILE *log, ttb_error *err);

#endif
