#define _POSIX_C_SOURCE 200809L /* fnmatch */
/* ttb_modes.c: natural frequencies about a static state (dense LAPACK), the
   count of unstable ones, coordinates by pattern. */
#include "ttb_modes.h"

#include "ttb_dense.h"

#include <fnmatch.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int ttb_modes(const ttb_model *m, const double *p, const double *w, double t, const double *q0,
              const int *keep, int nkeep, double *omega2, double *shapes, ttb_error *err) {
  int nq = m->nq, n = keep ? nkeep : nq, i, j, k, bad, rc = TTB_OK;
  const ttb_sparsity *sp = m->stiff_sparsity;
  double *Mf = malloc(sizeof(double) * nq * nq), *Kv = malloc(sizeof(double) * (sp->colind[nq] + 1));
  double *M = calloc((size_t)n * n, sizeof(double)), *K = calloc((size_t)n * n, sizeof(double));
  int *pos = malloc(sizeof(int) * nq);
  if (!Mf || !Kv || !M || !K || !pos) {
    rc = ttb_fail(err, TTB_ENOMEM, "modes of %s: out of memory", m->name);
    goto done;
  }
  for (i = 0; i < nq; ++i) pos[i] = keep ? -1 : i;
  for (i = 0; keep && i < nkeep; ++i) pos[keep[i]] = i;
  if (!m->mass || m->mass(t, q0, p, w, Mf) || m->static_residual(t, q0, p, w, NULL, Kv)) {
    rc = ttb_fail(err, TTB_EMODEL, "modes of %s: the model gives no mass or stiffness here", m->name);
    goto done;
  }
  for (j = 0; j < nq; ++j) {
    if (pos[j] < 0) continue;
    for (i = 0; i < nq; ++i)
      if (pos[i] >= 0) M[pos[i] + pos[j] * n] = Mf[i + j * nq];
    for (k = sp->colind[j]; k < sp->colind[j + 1]; ++k)
      if (pos[sp->row[k]] >= 0) K[pos[sp->row[k]] + pos[j] * n] = Kv[k];
  }
  /* K phi = omega^2 M phi; K symmetrised (it is symmetric up to rounding for a potential) */
  for (i = 0; i < n; ++i)
    for (j = 0; j < i; ++j) K[i + j * n] = K[j + i * n] = 0.5 * (K[i + j * n] + K[j + i * n]);
  bad = ttb_sym_eigen(n, K, M, omega2);
  if (bad >= 0) {
    for (i = 0; i < nq && pos[i] != bad; ++i) continue;
    rc = ttb_fail(err, TTB_ESINGULAR, "modes of %s: the mass matrix is not positive definite at "
                  "coordinate %s", m->name, m->coord_names[i]);
    goto done;
  }
  if (bad == -2) {
    rc = ttb_fail(err, TTB_ENOCONV, "modes of %s: the eigenvalue iteration did not converge",
                  m->name);
    goto done;
  }
  if (shapes) memcpy(shapes, K, sizeof(double) * (size_t)n * (size_t)n);
done:
  free(Mf);
  free(Kv);
  free(M);
  free(K);
  free(pos);
  return rc;
}

double ttb_modes_unstable_below(int n, const double *omega2) {
  double big = 0.0;
  int i;
  for (i = 0; i < n; ++i) big = fmax(big, fabs(omega2[i]));
  return -TTB_MODES_NEGATIVE_RTOL * big;
}

int ttb_modes_unstable(int n, const double *omega2) {
  double below = ttb_modes_unstable_below(n, omega2);
  int i, count = 0;
  for (i = 0; i < n; ++i) count += omega2[i] < below;
  return count;
}

int ttb_coords_matching(const ttb_model *m, const char *patterns, int *idx, ttb_error *err) {
  char buf[256];
  const char *s = patterns;
  int n = 0, i;
  while (*s) {
    size_t len = strcspn(s, ",");
    int found = 0;
    if (len >= sizeof buf) return ttb_fail(err, TTB_EINVAL, "coordinate pattern too long");
    memcpy(buf, s, len);
    buf[len] = 0;
    for (i = 0; i < m->nq; ++i) {
      int j, dup = 0;
      if (fnmatch(buf, m->coord_names[i], 0) != 0) continue;
      found = 1;
      for (j = 0; j < n; ++j) dup |= idx[j] == i;
      if (!dup) idx[n++] = i;
    }
    if (!found)
      return ttb_fail(err, TTB_EINVAL, "model %s has no coordinate matching '%s'", m->name, buf);
    s += len + (s[len] == ',');
  }
  return n;
}
