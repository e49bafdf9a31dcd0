#include "ttb_work.h"

#include <stdlib.h>

#include "ttb_names.h"
#include "ttb_spline.h"

double *ttb_work_new(const ttb_model *m, const double *p, const ttb_profile *const *profiles,
                     ttb_error *err) {
  long size = m->nwork > 0 ? m->nwork : 1, at;
  double *w;
  int k, rc;
  for (k = 0; profiles && k < m->ninput; ++k)
    if (profiles[k]) {
      if (profiles[k]->n < 2 || !(profiles[k]->h > 0)) {
        ttb_fail(err, TTB_EINVAL, "model %s: input %s needs at least two samples and a positive spacing",
                 m->name, m->input_names[k]);
        return NULL;
      }
      size += TTB_SPLINE_SIZE(profiles[k]->n);
    }
  w = calloc((size_t)size, sizeof(double));
  if (!w) {
    ttb_fail(err, TTB_ENOMEM, "model %s: no memory for a work array of %ld values", m->name, size);
    return NULL;
  }
  rc = m->precompute(p, w);
  if (rc != 0) {
    ttb_model_fail(err, m, "precompute", rc, "with these parameters");
    free(w);
    return NULL;
  }
  at = m->nwork > 0 ? m->nwork : 1;
  for (k = 0; profiles && k < m->ninput; ++k) {
    const ttb_profile *pr = profiles[k];
    if (!pr) continue;
    if (ttb_spline_build(pr->x0, pr->h, pr->n, pr->values, w + at) != 0) {
      ttb_fail(err, TTB_EINVAL, "model %s: input %s has a sample that is not a finite number",
               m->name, m->input_names[k]);
      free(w);
      return NULL;
    }
    w[m->input_base + k] = (double)at;
    at += TTB_SPLINE_SIZE(pr->n);
  }
  return w;
}
