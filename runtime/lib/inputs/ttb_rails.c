/* ttb_rails.c: random rails as a user describes them: the irregularity
   options, their canonical text, the range a model reads, the profiles
   attached to its inputs. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_rails.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_names.h"
#include "ttb_number.h"

#define SPEC_MAX 4096   /* longest SPEC */
#define GRID_SLACK 1e-6 /* of a step: a reach found to 1e-9 m on a grid point is on it */

void ttb_rails_defaults(ttb_rails *r) {
  memset(r, 0, sizeof *r);
  ttb_irregularity_defaults(&r->g);
  strcpy(r->names[0], "zeta_R");
  strcpy(r->names[1], "zeta_L");
  r->nrails = 2;
}

static int is_identifier(const char *s) {
  size_t i;
  for (i = 0; s[i]; i++)
    if (!(s[i] == '_' || (s[i] >= 'a' && s[i] <= 'z') || (s[i] >= 'A' && s[i] <= 'Z') ||
          (i > 0 && s[i] >= '0' && s[i] <= '9')))
      return 0;
  return i > 0;
}

/* "R[,L]" into r's names; -1 when it is not one or two identifiers. */
static int names(ttb_rails *r, const char *s) {
  const char *comma = strchr(s, ',');
  size_t n0 = comma ? (size_t)(comma - s) : strlen(s);
  if (n0 >= TTB_RAILS_NAME || (comma && (strchr(comma + 1, ',') ||
                                          strlen(comma + 1) >= TTB_RAILS_NAME)))
    return -1;
  memcpy(r->names[0], s, n0);
  r->names[0][n0] = '\0';
  snprintf(r->names[1], TTB_RAILS_NAME, "%s", comma ? comma + 1 : "");
  r->nrails = comma ? 2 : 1;
  return is_identifier(r->names[0]) && (!comma || is_identifier(r->names[1])) ? 0 : -1;
}

static int band(const char *s, double *lo, double *hi) {
  char *end;
  errno = 0;
  *lo = ttb_strtod(s, &end);
  if (end == s || *end != ':' || errno) return -1;
  s = end + 1;
  *hi = ttb_strtod(s, &end);
  return end == s || *end != '\0' || errno ? -1 : 0;
}

static int seed(const char *s, uint64_t *v) {
  char *end;
  unsigned long long u;
  errno = 0;
  if (*s == '-' || *s == '+') return -1;
  u = strtoull(s, &end, 10);
  if (end == s || *end != '\0' || errno) return -1;
  *v = (uint64_t)u;
  return 0;
}

int ttb_rails_option(ttb_rails *r, const char *key, const char *value, const char *shown,
                     ttb_error *err) {
  double *num = NULL;
  if (strcmp(key, "spectrum") == 0) return ttb_spectrum_named(value, &r->g.spectrum, err);
  if (strcmp(key, "band") == 0) {
    if (band(value, &r->g.lambda_min, &r->g.lambda_max))
      return ttb_fail(err, TTB_EINVAL, "%s takes A:B, two wavelengths in m (e.g. 1:120), got "
                      "'%.100s'", shown, value);
    return 0;
  }
  if (strcmp(key, "seed") == 0) {
    if (seed(value, &r->g.seed))
      return ttb_fail(err, TTB_EINVAL, "%s takes a whole number 0 to 2^64 - 1, got '%.100s'",
                      shown, value);
    r->has_seed = 1;
    return 0;
  }
  if (strcmp(key, "names") == 0) {
    if (names(r, value))
      return ttb_fail(err, TTB_EINVAL, "%s takes one or two identifiers, R[,L], got '%.100s'",
                      shown, value);
    if (r->nrails == 2 && strcmp(r->names[0], r->names[1]) == 0)
      return ttb_fail(err, TTB_EINVAL, "%s %.100s: both rails are called %s: give two names, or "
                      "one for one rail", shown, value, r->names[0]);
    return 0;
  }
  if (strcmp(key, "amplitude") == 0) num = &r->g.spectrum.A;
  else if (strcmp(key, "from") == 0) num = &r->g.x0, r->has_from = 1;
  else if (strcmp(key, "length") == 0) num = &r->g.length, r->has_length = 1;
  else if (strcmp(key, "dx") == 0) num = &r->g.dx;
  else if (strcmp(key, "correlation") == 0) num = &r->g.correlation;
  else
    return ttb_fail(err, TTB_EINVAL, "unknown option %s (spectrum, amplitude, band, from, length, "
                    "dx, seed, correlation, names)", shown);
  if (ttb_number(value, num))
    return ttb_fail(err, TTB_EINVAL, "%s expects a number, got '%.100s'", shown, value);
  return 0;
}

int ttb_rails_check(const ttb_rails *r, ttb_error *err) {
  return ttb_irregularity_check(&r->g, err);
}

int ttb_rails_parse(ttb_rails *r, const char *spec, ttb_error *err) {
  char buf[SPEC_MAX], *tok, *next;
  int rc;
  ttb_rails_defaults(r);
  if (strlen(spec) >= sizeof buf)
    return ttb_fail(err, TTB_EINVAL, "longer than %d characters", SPEC_MAX - 1);
  memcpy(buf, spec, strlen(spec) + 1);
  next = strchr(buf, ',');
  if (next) *next++ = '\0';
  if (!buf[0] || strchr(buf, '='))
    return ttb_fail(err, TTB_EINVAL, "expected SPECTRUM[,KEY=VALUE]... with a spectrum first "
                    "(%s)", ttb_spectrum_names());
  if ((rc = ttb_spectrum_named(buf, &r->g.spectrum, err))) return rc;
  for (tok = next; tok; tok = next) {
    char *eq = strchr(tok, '=');
    next = strchr(tok, ',');
    if (eq && strncmp(tok, "names=", 6) == 0) next = NULL; /* the names take the rest */
    else if (next) *next++ = '\0';
    if (!eq || eq == tok)
      return ttb_fail(err, TTB_EINVAL, "'%.100s' is not KEY=VALUE (amplitude, band, from, "
                      "length, dx, seed, correlation, names)", tok);
    *eq = '\0';
    if (strcmp(tok, "spectrum") == 0)
      return ttb_fail(err, TTB_EINVAL, "the spectrum comes first, alone: %s,KEY=VALUE...",
                      eq + 1);
    if ((rc = ttb_rails_option(r, tok, eq + 1, tok, err))) return rc;
  }
  return ttb_rails_check(r, err);
}

const char *ttb_rails_text(const ttb_rails *r, char *buf, size_t size) {
  const ttb_irregularity_opts *g = &r->g;
  size_t n = (size_t)snprintf(buf, size, "%s,amplitude=%.10g,band=%.10g:%.10g,dx=%.10g,"
                              "correlation=%.10g", g->spectrum.name, g->spectrum.A,
                              g->lambda_min, g->lambda_max, g->dx, g->correlation);
  if (r->has_from && n < size) n += (size_t)snprintf(buf + n, size - n, ",from=%.10g", g->x0);
  if (r->has_length && n < size)
    n += (size_t)snprintf(buf + n, size - n, ",length=%.10g", g->length);
  if (r->has_seed && n < size)
    n += (size_t)snprintf(buf + n, size - n, ",seed=%llu", (unsigned long long)g->seed);
  if (n < size)
    snprintf(buf + n, size - n, ",names=%s%s%s", r->names[0], r->nrails == 2 ? "," : "",
             r->nrails == 2 ? r->names[1] : "");
  return buf;
}

int ttb_rails_range(const ttb_rails *r, const ttb_instance *in, double t0, double t1,
                    double *from, double *length, ttb_error *err) {
  const double dx = r->g.dx;
  double lo = INFINITY, hi = -INFINITY;
  int k, rc, input[2];
  for (k = 0; k < r->nrails; k++)
    if ((input[k] = ttb_input_index(in->model, r->names[k], err)) < 0) return input[k];
  *from = r->g.x0, *length = r->g.length;
  if (r->has_from && r->has_length) return 0;
  for (k = 0; k < r->nrails; k++) {
    double a, b;
    int read;
    if ((rc = ttb_instance_input_span(in, input[k], t0, t1, &read, &a, &b, err))) return rc;
    if (read) lo = fmin(lo, a), hi = fmax(hi, b);
  }
  if (!(lo <= hi))
    return ttb_fail(err, TTB_EINVAL, "model %s reads none of the rails' inputs (%s%s%s) from t = "
                    "%g to %g s", in->model->name, r->names[0], r->nrails == 2 ? ", " : "",
                    r->nrails == 2 ? r->names[1] : "", t0, t1);
  lo = (floor(lo / dx + GRID_SLACK) - 1) * dx, hi = (ceil(hi / dx - GRID_SLACK) + 1) * dx;
  if (!r->has_from) *from = lo;
  if (!r->has_length) *length = hi - *from;
  return 0;
}

int ttb_rails_attach(const ttb_rails *r, ttb_instance *in, uint64_t seed, double from,
                     double length, ttb_error *err) {
  ttb_irregularity_opts g = r->g;
  ttb_irregularity p;
  int k, rc;
  g.seed = seed, g.x0 = from, g.length = length;
  if ((rc = ttb_irregularity_generate(&g, &p, err))) return rc;
  for (k = 0; rc == 0 && k < r->nrails; k++) {
    ttb_profile pr;
    pr.x0 = p.x0, pr.h = p.dx, pr.n = p.n, pr.values = p.rail[k];
    rc = ttb_instance_attach(in, r->names[k], &pr, err);
  }
  ttb_irregularity_free(&p);
  return rc;
}
