/* ttb_names.c: names of state components, closest-name suggestions, model failures. */
#include "ttb_names.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *ttb_state_name(const ttb_model *m, int i, char *buf, size_t size) {
  if (i < m->nq)
    snprintf(buf, size, "%s", m->coord_names[i]);
  else
    snprintf(buf, size, "%s d/dt", m->coord_names[i - m->nq]);
  return buf;
}

/* Levenshtein distance with one row of len(b) + 1 ints; names are short, so a
   fixed row suffices and longer names are compared on their first 127 bytes. */
static int edit_distance(const char *a, const char *b) {
  enum { MAXLEN = 127 };
  int row[MAXLEN + 1];
  size_t la = strlen(a), lb = strlen(b), i, j;
  if (la > MAXLEN) la = MAXLEN;
  if (lb > MAXLEN) lb = MAXLEN;
  for (j = 0; j <= lb; j++) row[j] = (int)j;
  for (i = 1; i <= la; i++) {
    int diag = row[0];
    row[0] = (int)i;
    for (j = 1; j <= lb; j++) {
      int up = row[j];
      int best = diag + (a[i - 1] != b[j - 1]);
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[lb];
}

int ttb_closest_name(const char *name, const char *const *names, int n) {
  int best = -1, bestd = 0, i;
  for (i = 0; i < n; i++) {
    int d = edit_distance(name, names[i]);
    if (best < 0 || d < bestd) {
      best = i;
      bestd = d;
    }
  }
  return best;
}

const char *ttb_did_you_mean(const char *name, const char *const *names, int n,
                             const char *none, char *buf, size_t size) {
  int c = ttb_closest_name(name, names, n);
  if (c < 0) return none ? none : "";
  snprintf(buf, size, "; did you mean '%s'?", names[c]);
  return buf;
}

int ttb_model_fail(ttb_error *err, const ttb_model *m, const char *fn, int rc,
                   const char *context) {
  if (rc > 0 && rc <= m->nq)
    return ttb_fail(err, TTB_EMODEL,
                    "model %s: %s %s: mass matrix not positive definite at coordinate %s",
                    m->name, fn, context, m->coord_names[rc - 1]);
  if (rc == TTB_PRECOMPUTE_PROPERTY)
    return ttb_fail(err, TTB_EMODEL,
                    "model %s: %s %s: a property of its substructure is not a finite number, "
                    "or a stiffness or damping is negative", m->name, fn, context);
  return ttb_fail(err, TTB_EMODEL, "model %s: %s %s: failed with code %d", m->name, fn,
                  context, rc);
}

int ttb_name_index(const char *name, const char *const *names, int n) {
  int i;
  for (i = 0; i < n; i++)
    if (strcmp(names[i], name) == 0) return i;
  return -1;
}

int ttb_output_index(const ttb_model *m, const char *name) {
  return ttb_name_index(name, m->output_names, m->ny);
}

int ttb_input_index(const ttb_model *m, const char *name, ttb_error *err) {
  int k = ttb_name_index(name, m->input_names, m->ninput);
  char tail[TTB_DID_YOU_MEAN_MAX];
  if (k >= 0) return k;
  return ttb_fail(err, TTB_EINVAL, "model %s has no input '%s'%s", m->name, name,
                  ttb_did_you_mean(name, m->input_names, m->ninput, " (it has none)", tail,
                                   sizeof tail));
}

int ttb_report_index(const ttb_model *m, const char *name) {
  return ttb_name_index(name, m->report_names, m->nreport);
}

const char *ttb_mass_kind_name(ttb_mass_kind k) {
  switch (k) {
  case TTB_MASS_CONSTANT: return "constant";
  case TTB_MASS_TIME: return "time-dependent";
  case TTB_MASS_STATE: return "state-dependent";
  }
  return "unknown";
}
