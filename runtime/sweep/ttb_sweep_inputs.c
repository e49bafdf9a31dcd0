/* ttb_sweep_inputs.c: a sweep's inputs: profiles from files, and random
   rails made for each point from its seed over one range for the sweep. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_hash.h"
#include "ttb_names.h"
#include "ttb_simulate.h"
#include "ttb_sweep.h"

/* err's message after "<option> <value>: ", status rc. */
static int named(ttb_error *err, int rc, const char *option, const char *value) {
  char msg[TTB_ERROR_MAX];
  snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
  return ttb_fail(err, rc, "%s %.300s: %s", option, value, msg);
}

/* Whether the rails feed input `name`. */
static int fed_by_rails(const ttb_rails *r, const char *name) {
  int k;
  for (k = 0; r && k < r->nrails; k++)
    if (strcmp(r->names[k], name) == 0) return 1;
  return 0;
}

int ttb_sweep_input(ttb_sweep *s, const char *assignment, ttb_error *err) {
  const char *eq = strchr(assignment, '=');
  ttb_sweep_profile in, *grown = NULL;
  uint64_t h = TTB_HASH_START;
  int k, index, rc = 0;
  memset(&in, 0, sizeof in);
  if (!eq || eq == assignment || !eq[1])
    return ttb_fail(err, TTB_EINVAL, "--input %.300s: expected NAME=FILE, e.g. zeta_R=rails.csv",
                    assignment);
  if (!(in.name = malloc((size_t)(eq - assignment) + 1)))
    return ttb_fail(err, TTB_ENOMEM, "--input: out of memory");
  memcpy(in.name, assignment, (size_t)(eq - assignment));
  in.name[eq - assignment] = '\0';
  if ((index = ttb_input_index(s->m, in.name, err)) < 0) rc = index;
  for (k = 0; rc == 0 && k < s->ninputs; k++)
    if (strcmp(s->inputs[k].name, in.name) == 0)
      rc = ttb_fail(err, TTB_EINVAL, "input %s is given twice", in.name);
  if (rc == 0 && fed_by_rails(s->rails, in.name))
    rc = ttb_fail(err, TTB_EINVAL, "input %s is fed by the random rails of --irregularity too; "
                  "drop one, or name other inputs for the rails (names=)", in.name);
  if (rc) rc = named(err, rc, "--input", assignment);
  else if ((rc = ttb_profile_read(eq + 1, in.name, s->m->input_units[index], &in.d, err)) ==
           TTB_EIO) /* the other messages name the file and line */
    rc = named(err, rc, "--input", assignment);
  if (rc == 0 && !(grown = realloc(s->inputs, sizeof *grown * (size_t)(s->ninputs + 1))))
    rc = ttb_fail(err, TTB_ENOMEM, "--input: out of memory");
  if (rc) {
    free(in.name);
    ttb_profile_data_free(&in.d);
    return rc;
  }
  h = ttb_hash_bytes(h, in.d.s.x, sizeof(double) * (size_t)in.d.s.n);
  h = ttb_hash_bytes(h, in.d.s.values, sizeof(double) * (size_t)in.d.s.n);
  ttb_hash_hex(h, in.hash);
  s->inputs = grown;
  s->inputs[s->ninputs++] = in;
  return 0;
}

int ttb_sweep_irregularity(ttb_sweep *s, const char *spec, ttb_error *err) {
  ttb_rails *r;
  int k, rc;
  if (s->rails)
    return ttb_fail(err, TTB_EINVAL, "--irregularity %.300s: random rails are given twice", spec);
  if (s->naxes)
    return ttb_fail(err, TTB_EINVAL, "--irregularity %.300s: give the rails before the axes",
                    spec);
  if (!(r = malloc(sizeof *r))) return ttb_fail(err, TTB_ENOMEM, "--irregularity: out of memory");
  rc = ttb_rails_parse(r, spec, err);
  for (k = 0; rc == 0 && k < r->nrails; k++) {
    int j, index = ttb_input_index(s->m, r->names[k], err);
    if (index < 0) rc = index;
    for (j = 0; rc == 0 && j < s->ninputs; j++)
      if (strcmp(s->inputs[j].name, r->names[k]) == 0)
        rc = ttb_fail(err, TTB_EINVAL, "input %s is also given by --input; drop one, or name "
                      "other inputs for the rails (names=)", r->names[k]);
  }
  if (rc) {
    free(r);
    return named(err, rc, "--irregularity", spec);
  }
  s->rails = r;
  s->prepared = 0;
  return 0;
}

uint64_t ttb_sweep_seed(const ttb_sweep *s, long i) {
  if (s->seed_axis >= 0)
    return (uint64_t)s->axes[s->seed_axis].factors[ttb_sweep_index(s, i, s->seed_axis)];
  return s->rails ? s->rails->g.seed : 0;
}

int ttb_sweep_prepare(ttb_sweep *s, ttb_error *err) {
  ttb_instance *in;
  double lo = INFINITY, hi = -INFINITY;
  long i;
  int rc = 0;
  s->prepared = 1;
  if (!s->rails) return 0;
  if (s->rails->has_from && s->rails->has_length) {
    s->rails_from = s->rails->g.x0, s->rails_length = s->rails->g.length;
    return 0;
  }
  if (!(in = ttb_instance_new(s->m, err))) return TTB_ENOMEM;
  for (i = 0; rc == 0 && i < s->npoints; i++) { /* each combination of the other axes */
    double from, length;
    if (s->seed_axis >= 0 && ttb_sweep_index(s, i, s->seed_axis) != 0) continue;
    double t_end;
    if ((rc = ttb_sweep_set_point(s, in, i, err)) == 0 &&
        (rc = ttb_instance_update(in, err)) == 0 &&
        (rc = ttb_end_time(s->m, in->p, s->t_end, NULL, &t_end, err)) == 0 &&
        (rc = ttb_rails_range(s->rails, in, 0.0, t_end, &from, &length, err)) == 0)
      lo = fmin(lo, from), hi = fmax(hi, from + length);
  }
  ttb_instance_free(in);
  if (rc) {
    char msg[TTB_ERROR_MAX], label[512];
    snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
    s->prepared = 0;
    return ttb_fail(err, rc, "--irregularity: point %ld (%s): %s", i, ttb_sweep_label(s, i - 1, 0,
                    label, sizeof label), msg);
  }
  s->rails_from = lo, s->rails_length = hi - lo;
  return 0;
}

int ttb_sweep_attach(const ttb_sweep *s, ttb_instance *in, long i, ttb_error *err) {
  int k, rc;
  for (k = 0; k < s->ninputs; k++)
    if ((rc = ttb_instance_attach_samples(in, s->inputs[k].name, &s->inputs[k].d.s, err)))
      return rc;
  if (!s->rails) return 0;
  if (!s->prepared)
    return ttb_fail(err, TTB_EINVAL, "the sweep's rails have no range yet (ttb_sweep_prepare)");
  return ttb_rails_attach(s->rails, in, ttb_sweep_seed(s, i), s->rails_from, s->rails_length,
                          err);
}
