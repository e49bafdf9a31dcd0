#include "fit_test.h"

#include <stdio.h>
#include <stdlib.h>

#include "ttb_fit_eval.h"
#include "ttb_fit_file.h"
#include "ttb_random.h"
#include "ttb_shipped.h"

void fit_test_write(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  if (!fp || fputs(text, fp) < 0 || fclose(fp) != 0) {
    fprintf(stderr, "cannot write %s\n", path);
    exit(2);
  }
}

void fit_test_grid(const char *path, const char *unit, double dt, int n) {
  FILE *fp = fopen(path, "w");
  int k;
  if (!fp) {
    fprintf(stderr, "cannot write %s\n", path);
    exit(2);
  }
  fprintf(fp, "t [s],y [%s]\n", unit);
  for (k = 0; k <= n; k++) fprintf(fp, "%.10g,0\n", k * dt);
  fclose(fp);
}

int fit_test_load(const char *path, const char *text, ttb_fit_problem *pb, ttb_model_handle *h,
                  ttb_error *err) {
  ttb_fit_spec spec;
  int rc;
  fit_test_write(path, text);
  h->model = NULL;
  if ((rc = ttb_fit_spec_load(path, &spec, err)) == 0 &&
      (rc = ttb_model_open(spec.model, ttb_shipped_models, h, err)) == 0 &&
      (rc = ttb_fit_problem_build(h->model, &spec, pb, err)) != 0) {
    ttb_model_close(h);
    h->model = NULL;
  }
  ttb_fit_spec_free(&spec);
  return rc;
}

int fit_test_synthesise(ttb_fit_problem *pb, const double *theta, double sigma, uint64_t seed) {
  double *y = malloc(sizeof(double) * (size_t)pb->nobs);
  ttb_rng nz;
  ttb_error err;
  long i;
  int rc;
  if (!y) return TTB_ENOMEM;
  ttb_rng_seed(&nz, seed);
  if ((rc = ttb_fit_eval(pb, theta, y, NULL, &err)) != 0) fprintf(stderr, "%s\n", err.msg);
  for (i = 0; !rc && i < pb->nobs; i++) pb->obs[i].value = y[i] + sigma * ttb_rng_gauss(&nz);
  free(y);
  return rc;
}
