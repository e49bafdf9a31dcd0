/* ttb_params.c: parameter defaults and overrides. */
#include "ttb_params.h"

#include <stdlib.h>
#include <string.h>

#include "ttb_names.h"
#include "ttb_number.h"

void ttb_params_defaults(const ttb_model *m, double *p) {
  if (m->np > 0) memcpy(p, m->param_defaults, sizeof(double) * (size_t)m->np);
}

int ttb_param_index(const ttb_model *m, const char *name) {
  return ttb_name_index(name, m->param_names, m->np);
}

int ttb_unknown_param(ttb_error *err, const ttb_model *m, const char *name) {
  const char *more = strlen(name) > 60 ? "..." : "";
  char tail[TTB_DID_YOU_MEAN_MAX];
  if (m->np == 0)
    return ttb_fail(err, TTB_EPARAM, "model %s has no parameters; '%.60s%s' is unknown", m->name,
                    name, more);
  return ttb_fail(err, TTB_EPARAM, "model %s has no parameter '%.60s%s'%s (ttb info %s lists them)",
                  m->name, name, more,
                  ttb_did_you_mean(name, m->param_names, m->np, NULL, tail, sizeof tail), m->name);
}

int ttb_params_set(const ttb_model *m, double *p, const char *assignment, ttb_error *err) {
  enum { NAME_MAX_LEN = 256 };
  char name[NAME_MAX_LEN];
  const char *eq = strchr(assignment, '=');
  const char *value;
  size_t len;
  double v;
  int i;

  if (!eq || eq == assignment)
    return ttb_fail(err, TTB_EPARAM, "expected name=value for a parameter, got '%s'",
                    assignment);
  len = (size_t)(eq - assignment);
  if (len >= NAME_MAX_LEN)
    return ttb_fail(err, TTB_EPARAM, "parameter name too long in '%.60s...'", assignment);
  memcpy(name, assignment, len);
  name[len] = '\0';
  i = ttb_param_index(m, name);
  if (i < 0) return ttb_unknown_param(err, m, name);
  value = eq + 1;
  if (ttb_number(value, &v))
    return ttb_fail(err, TTB_EPARAM, "parameter %s: value '%.60s' is not a finite number", name,
                    value);
  p[i] = v;
  return 0;
}
