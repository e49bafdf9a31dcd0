#define _POSIX_C_SOURCE 200809L /* fnmatch */
#include "ttb_modes.h"

#include <fnmatch.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* In-place Cholesky of the n x n column-major a (lower part); -1 on success,
   else the column whose pivot is not positive. */
static int cholesky(int n, double *a) {
  int i, j, k;
  for (j = 0; j < n; ++j) {
    double d = a[j + j * n];
    for (k = 0; k < j; ++k) d -= a[j + k * n] * a[j + k * n];
    if (!(d > 0)) return j;
    d = sqrt(d);
    a[j + j * n] = d;
    for (i = j + 1; i < n; ++i) {
      double s = a[i + j * n];
      for (k = 0; k < j; ++k) s -= a[i + k * n] * a[j + k * n];
      a[i + j * n] = s / d;
    }
  }
  return -1;
}

/* Cyclic Jacobi on the symmetric a (destroyed): eigenvalues in ev, vectors
   in the columns of v. */
static void jacobi(int n, double *a, double *ev, double *v) {
  int sweep, p, q, k;
  for (p = 0; p < n * n; ++p) v[p] = 0;
  for (p = 0; p < n; ++p) v[p + p * n] = 1;
  for (sweep = 0; sweep < 100; ++sweep) {
    double off = 0, scale = 0;
    for (p = 0; p < n; ++p)
      for (q = 0; q < n; ++q) {
        if (p == q) scale += a[p + q * n] * a[p + q * n];
        else off += a[p + q * n] * a[p + q * n];
      }
    if (off <= 1e-30 * scale) break;
    for (p = 0; p < n - 1; ++p)
      for (q = p + 1; q < n; ++q) {
        double apq = a[p + q * n], theta, tt, c, s;
        if (fabs(apq) < 1e-300) continue;
        theta = (a[q + q * n] - a[p + p * n]) / (2 * apq);
        tt = (theta >= 0 ? 1 : -1) / (fabs(theta) + sqrt(theta * theta + 1));
        c = 1 / sqrt(tt * tt + 1);
        s = tt * c;
        for (k = 0; k < n; ++k) { /* columns p, q */
          double akp = a[k + p * n], akq = a[k + q * n];
          a[k + p * n] = c * akp - s * akq;
          a[k + q * n] = s * akp + c * akq;
        }
        for (k = 0; k < n; ++k) { /* rows p, q */
          double apk = a[p + k * n], aqk = a[q + k * n];
          a[p + k * n] = c * apk - s * aqk;
          a[q + k * n] = s * apk + c * aqk;
        }
        for (k = 0; k < n; ++k) {
          double vkp = v[k + p * n], vkq = v[k + q * n];
          v[k + p * n] = c * vkp - s * vkq;
          v[k + q * n] = s * vkp + c * vkq;
        }
      }
  }
  for (p = 0; p < n; ++p) ev[p] = a[p + p * n];
}

int ttb_modes(const ttb_model *m, const double *p, const double *w, double t, const double *q0,
              const int *keep, int nkeep, double *omega2, double *shapes, ttb_error *err) {
  int nq = m->nq, n = keep ? nkeep : nq, i, j, k, bad, rc = TTB_OK;
  const ttb_sparsity *sp = m->stiff_sparsity;
  double *Mf = malloc(sizeof(double) * nq * nq), *Kv = malloc(sizeof(double) * (sp->colind[nq] + 1));
  double *M = calloc((size_t)n * n, sizeof(double)), *K = calloc((size_t)n * n, sizeof(double));
  double *ev = malloc(sizeof(double) * n), *V = malloc(sizeof(double) * n * n);
  int *pos = malloc(sizeof(int) * nq), *order = malloc(sizeof(int) * n);
  if (!Mf || !Kv || !M || !K || !ev || !V || !pos || !order) {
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
  bad = cholesky(n, M);
  if (bad >= 0) {
    for (i = 0; i < nq && pos[i] != bad; ++i) continue;
    rc = ttb_fail(err, TTB_ESINGULAR, "modes of %s: the mass matrix is not positive definite at "
                  "coordinate %s", m->name, m->coord_names[i]);
    goto done;
  }
  /* K <- L^-1 K L^-T, symmetrised (K is symmetric up to rounding for a potential) */
  for (j = 0; j < n; ++j) /* columns: solve L X = K */
    for (i = 0; i < n; ++i) {
      double s = K[i + j * n];
      for (k = 0; k < i; ++k) s -= M[i + k * n] * K[k + j * n];
      K[i + j * n] = s / M[i + i * n];
    }
  for (i = 0; i < n; ++i) /* rows: solve X L^T = K, i.e. L Y^T = X^T */
    for (j = 0; j < n; ++j) {
      double s = K[i + j * n];
      for (k = 0; k < j; ++k) s -= K[i + k * n] * M[j + k * n];
      K[i + j * n] = s / M[j + j * n];
    }
  for (i = 0; i < n; ++i)
    for (j = 0; j < i; ++j) K[i + j * n] = K[j + i * n] = 0.5 * (K[i + j * n] + K[j + i * n]);
  jacobi(n, K, ev, V);
  for (i = 0; i < n; ++i) order[i] = i;
  for (i = 1; i < n; ++i) /* insertion sort by eigenvalue */
    for (j = i; j > 0 && ev[order[j]] < ev[order[j - 1]]; --j) {
      int tmp = order[j];
      order[j] = order[j - 1];
      order[j - 1] = tmp;
    }
  for (i = 0; i < n; ++i) {
    omega2[i] = ev[order[i]];
    if (!shapes) continue;
    for (j = n - 1; j >= 0; --j) { /* phi = L^-T psi */
      double s = V[j + order[i] * n];
      for (k = j + 1; k < n; ++k) s -= M[k + j * n] * shapes[n * i + k];
      shapes[n * i + j] = s / M[j + j * n];
    }
  }
done:
  free(Mf);
  free(Kv);
  free(M);
  free(K);
  free(ev);
  free(V);
  free(pos);
  free(order);
  return rc;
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
