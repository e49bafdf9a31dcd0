/*
 * ttb_subsys.c: a model with substructures composed from its generated core
 * and the sparse kernels (ttb_subsys.h for the mathematics).
 *
 * Index spaces: the core's state xc = [q_g (ng), q_g' (ng), z (nz)]; the
 * whole state x = [q (nq), q' (nq)] with q = [q_g, u_1, ..., u_S], u_s from
 * q index at[s]. The whole Jacobian's pattern is the union of
 *   the core's entries (its columns of z spread over the DOFs of the point's line),
 *   per substructure: 1 in (u_i, u_i'), -Minv K in (u_i'', u_j), -Minv C in (u_i'', u_j'),
 *   per point force: the rows of its line's DOFs against the core columns it
 *   depends on (those of z only where the substructure's pattern has them),
 * built once; the values are then found by binary search in a column.
 */
#include "ttb_subsys.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct ttb_subsys_built {
  ttb_sub **sub;   /* nsub */
  int *at;         /* nsub: first index in q */
  long *wat;       /* nsub: offset of its assembled values in w */
  int **line_dofs; /* per substructure and line: the DOFs of the line, -1 ended */
  int *nline;      /* lines per substructure */
  /* the whole Jacobian and stiffness patterns (arrays owned) */
  int *jcol, *jrow, *scol, *srow;
  /* per substructure, per entry e of its K pattern, the places in the whole
     Jacobian of -Minv K (row u_i'', column u_j) and -Minv C (column u_j'), and
     per DOF j the place of the 1 in (u_j, u_j'); in the stiffness, K's place */
  long **kmap, **cmap, **imap, **smap;
  char **names;    /* nq - ng owned names */
};

/* ---- index maps ---- */

static int full_col(const ttb_subsys *s, int c) { return c < s->ng ? c : s->nq + c - s->ng; }

/* Index of (row, col) in a CSC pattern, -1 when not there. */
static long find(const int *colind, const int *row, int col, int r) {
  int lo = colind[col], hi = colind[col + 1] - 1;
  while (lo <= hi) {
    int mid = lo + (hi - lo) / 2;
    if (row[mid] == r) return mid;
    if (row[mid] < r) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}

static const int *line_of(const ttb_subsys *s, const ttb_subsys_point *pt) {
  const ttb_subsys_built *b = s->built;
  int base = 0;
  for (int j = 0; j < pt->sub; ++j) base += b->nline[j];
  return b->line_dofs[base + pt->line];
}

/* The column of the whole state that point pt's DOF d reads. */
static int point_col(const ttb_subsys *s, const ttb_subsys_point *pt, int d) {
  return (pt->torder == 1 ? s->nq : 0) + s->built->at[pt->sub] + d;
}

/* ---- pattern building: (col, row) pairs, sorted, unique ---- */

typedef struct pairs {
  uint64_t *v;
  size_t n, cap;
  int failed;
} pairs;

static void put(pairs *p, int col, int row) {
  if (p->failed) return;
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 4096;
    uint64_t *v = realloc(p->v, cap * sizeof *v);
    if (!v) {
      p->failed = 1;
      return;
    }
    p->v = v;
    p->cap = cap;
  }
  p->v[p->n++] = ((uint64_t)(uint32_t)col << 32) | (uint32_t)row;
}

static int cmp_u64(const void *a, const void *b) {
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return x < y ? -1 : x > y;
}

/* p as a CSC of n columns into sp (arrays malloc'd into *col, *row). */
static int to_csc(pairs *p, int nrow, int ncol, ttb_sparsity *sp, int **col, int **row) {
  if (p->failed) return -1;
  qsort(p->v, p->n, sizeof *p->v, cmp_u64);
  size_t m = 0;
  for (size_t i = 0; i < p->n; ++i)
    if (m == 0 || p->v[i] != p->v[m - 1]) p->v[m++] = p->v[i];
  *col = calloc((size_t)ncol + 1, sizeof **col);
  *row = malloc((m ? m : 1) * sizeof **row);
  if (!*col || !*row) return -1;
  for (size_t i = 0; i < m; ++i) {
    (*col)[(p->v[i] >> 32) + 1]++;
    (*row)[i] = (int)(uint32_t)p->v[i];
  }
  for (int c = 0; c < ncol; ++c) (*col)[c + 1] += (*col)[c];
  sp->nrow = nrow;
  sp->ncol = ncol;
  sp->colind = *col;
  sp->row = *row;
  return 0;
}

/* The rows of the core's column c (of a pattern with ncore columns) and the
   whole rows they stand for. */
static int jac_pattern(ttb_subsys *s) {
  const ttb_subsys_built *b = s->built;
  int ng = s->ng, nq = s->nq;
  pairs p = {0};
  const ttb_sparsity *cj = s->core_jac, *lj = s->lam_jac;
  for (int c = 0; c < cj->ncol; ++c)
    for (int e = cj->colind[c]; e < cj->colind[c + 1]; ++e) {
      int r = full_col(s, cj->row[e]);
      if (c < 2 * ng) {
        put(&p, full_col(s, c), r);
      } else {
        const ttb_subsys_point *pt = &s->points[c - 2 * ng];
        for (const int *d = line_of(s, pt); *d >= 0; ++d) put(&p, point_col(s, pt, *d), r);
      }
    }
  for (int k = 0; k < s->nsub; ++k) {
    const ttb_sparsity *kp = ttb_sub_pattern(b->sub[k]);
    int at = b->at[k];
    for (int j = 0; j < kp->ncol; ++j) {
      put(&p, nq + at + j, at + j);
      for (int e = kp->colind[j]; e < kp->colind[j + 1]; ++e) {
        put(&p, at + j, nq + at + kp->row[e]);
        put(&p, nq + at + j, nq + at + kp->row[e]);
      }
    }
  }
  for (int c = 0; c < 2 * ng; ++c)
    for (int e = lj->colind[c]; e < lj->colind[c + 1]; ++e) {
      const ttb_subsys_point *pt = &s->points[lj->row[e]];
      for (const int *d = line_of(s, pt); *d >= 0; ++d)
        put(&p, full_col(s, c), nq + b->at[pt->sub] + *d);
    }
  int rc = to_csc(&p, 2 * nq, 2 * nq, s->jac, &s->built->jcol, &s->built->jrow);
  free(p.v);
  return rc;
}

static int stiff_pattern(ttb_subsys *s) {
  const ttb_subsys_built *b = s->built;
  int ng = s->ng;
  pairs p = {0};
  const ttb_sparsity *cs = s->core_stiff, *ls = s->lam_stiff;
  for (int c = 0; c < cs->ncol; ++c)
    for (int e = cs->colind[c]; e < cs->colind[c + 1]; ++e) {
      int r = cs->row[e];
      if (c < ng) {
        put(&p, c, r);
      } else {
        const ttb_subsys_point *pt = &s->points[c - ng];
        if (pt->torder != 0) continue;
        for (const int *d = line_of(s, pt); *d >= 0; ++d) put(&p, b->at[pt->sub] + *d, r);
      }
    }
  for (int k = 0; k < s->nsub; ++k) {
    const ttb_sparsity *kp = ttb_sub_pattern(b->sub[k]);
    for (int j = 0; j < kp->ncol; ++j)
      for (int e = kp->colind[j]; e < kp->colind[j + 1]; ++e)
        put(&p, b->at[k] + j, b->at[k] + kp->row[e]);
  }
  for (int c = 0; c < ng; ++c)
    for (int e = ls->colind[c]; e < ls->colind[c + 1]; ++e) {
      const ttb_subsys_point *pt = &s->points[ls->row[e]];
      for (const int *d = line_of(s, pt); *d >= 0; ++d) put(&p, c, b->at[pt->sub] + *d);
    }
  int rc = to_csc(&p, s->nq, s->nq, s->stiff, &s->built->scol, &s->built->srow);
  free(p.v);
  return rc;
}

/* ---- set-up ---- */

void ttb_subsys_free(ttb_subsys *s) {
  ttb_subsys_built *b = s->built;
  if (!b) return;
  s->built = NULL;
  int lines = 0;
  for (int k = 0; k < s->nsub; ++k) {
    if (b->sub && b->sub[k]) lines += b->nline[k];
    if (b->sub) ttb_sub_free(b->sub[k]);
  }
  if (b->line_dofs)
    for (int l = 0; l < lines; ++l) free(b->line_dofs[l]);
  if (b->names)
    for (int i = 0; i < s->nq - s->ng; ++i) free(b->names[i]);
  for (int k = 0; k < s->nsub; ++k) {
    if (b->kmap) free(b->kmap[k]);
    if (b->cmap) free(b->cmap[k]);
    if (b->imap) free(b->imap[k]);
    if (b->smap) free(b->smap[k]);
  }
  free(b->kmap);
  free(b->cmap);
  free(b->imap);
  free(b->smap);
  free(b->names);
  free(b->line_dofs);
  free(b->nline);
  free(b->sub);
  free(b->at);
  free(b->wat);
  free(b->jcol);
  free(b->jrow);
  free(b->scol);
  free(b->srow);
  free(b);
}

static int build(ttb_subsys *s) {
  ttb_subsys_built *b = s->built;
  b->sub = calloc((size_t)s->nsub, sizeof *b->sub);
  b->at = calloc((size_t)s->nsub, sizeof *b->at);
  b->wat = calloc((size_t)s->nsub, sizeof *b->wat);
  b->nline = calloc((size_t)s->nsub, sizeof *b->nline);
  if (!b->sub || !b->at || !b->wat || !b->nline) return -1;
  int at = s->ng, lines = 0;
  long wat = s->core_nwork;
  for (int k = 0; k < s->nsub; ++k) {
    ttb_error err = {0};
    if (!(b->sub[k] = ttb_sub_new(&s->specs[k], &err))) return -1;
    b->at[k] = at;
    b->wat[k] = wat;
    b->nline[k] = ttb_sub_nlines(b->sub[k]);
    at += ttb_sub_ndof(b->sub[k]);
    wat += ttb_sub_nwork(b->sub[k]);
    lines += b->nline[k];
  }
  if (at != s->nq) return -1; /* the layout code changed since generation */
  b->line_dofs = calloc((size_t)lines, sizeof *b->line_dofs);
  if (!b->line_dofs) return -1;
  for (int k = 0, l0 = 0; k < s->nsub; l0 += b->nline[k], ++k)
    for (int l = 0; l < b->nline[k]; ++l) {
      int n = ttb_sub_line_dofs(b->sub[k], l, NULL);
      int *d = malloc(sizeof *d * ((size_t)n + 1));
      if (!d) return -1;
      ttb_sub_line_dofs(b->sub[k], l, d);
      d[n] = -1;
      b->line_dofs[l0 + l] = d;
    }
  b->names = calloc((size_t)(s->nq - s->ng) + 1, sizeof *b->names);
  if (!b->names) return -1;
  for (int i = 0; i < s->ng; ++i) {
    s->coord_names[i] = s->core_names[i];
    s->coord_units[i] = s->core_units[i];
    s->coord_descr[i] = s->core_descr[i];
  }
  for (int k = 0; k < s->nsub; ++k)
    for (int i = 0; i < ttb_sub_ndof(b->sub[k]); ++i) {
      char buf[64];
      int q = b->at[k] + i;
      ttb_sub_dof_name(b->sub[k], i, buf, sizeof buf);
      if (!(b->names[q - s->ng] = malloc(strlen(buf) + 1))) return -1;
      strcpy(b->names[q - s->ng], buf);
      s->coord_names[q] = b->names[q - s->ng];
      s->coord_units[q] = ttb_sub_dof_unit(b->sub[k], i);
      s->coord_descr[q] = "";
    }
  if (jac_pattern(s) || stiff_pattern(s)) return -1;
  b->kmap = calloc((size_t)s->nsub, sizeof *b->kmap);
  b->cmap = calloc((size_t)s->nsub, sizeof *b->cmap);
  b->imap = calloc((size_t)s->nsub, sizeof *b->imap);
  b->smap = calloc((size_t)s->nsub, sizeof *b->smap);
  if (!b->kmap || !b->cmap || !b->imap || !b->smap) return -1;
  for (int k = 0; k < s->nsub; ++k) {
    const ttb_sparsity *kp = ttb_sub_pattern(b->sub[k]);
    size_t nnz = (size_t)kp->colind[kp->ncol] + 1;
    int a = b->at[k], nq = s->nq;
    if (!(b->kmap[k] = malloc(nnz * sizeof(long))) || !(b->cmap[k] = malloc(nnz * sizeof(long))) ||
        !(b->smap[k] = malloc(nnz * sizeof(long))) ||
        !(b->imap[k] = malloc(((size_t)kp->ncol + 1) * sizeof(long))))
      return -1;
    for (int j = 0; j < kp->ncol; ++j) {
      b->imap[k][j] = find(s->jac->colind, s->jac->row, nq + a + j, a + j);
      for (int e = kp->colind[j]; e < kp->colind[j + 1]; ++e) {
        b->kmap[k][e] = find(s->jac->colind, s->jac->row, a + j, nq + a + kp->row[e]);
        b->cmap[k][e] = find(s->jac->colind, s->jac->row, nq + a + j, nq + a + kp->row[e]);
        b->smap[k][e] = find(s->stiff->colind, s->stiff->row, a + j, a + kp->row[e]);
      }
    }
  }
  return 0;
}

void ttb_subsys_init(ttb_subsys *s) {
  s->built = calloc(1, sizeof *s->built);
  if (!s->built) return;
  if (build(s)) {
    ttb_subsys_free(s);
    fprintf(stderr, "ttb: cannot lay out the substructures of a model (out of memory?)\n");
  }
}

/* ---- evaluation ---- */

static const double *sub_w(const ttb_subsys *s, const double *w, int k, ttb_sub_block blk) {
  return w + s->built->wat[k] + ttb_sub_w_offset(s->built->sub[k], blk);
}

/* xc = [q_g, q_g', z] from the whole x (xdot for the accelerations, may be
   NULL: those points are then 0), pos the points' positions. */
static int core_state(const ttb_subsys *s, double t, const double *x, const double *xdot,
                      const double *p, const double *w, double *xc, double *pos) {
  int ng = s->ng, nq = s->nq;
  memcpy(xc, x, sizeof(double) * (size_t)ng);
  memcpy(xc + ng, x + nq, sizeof(double) * (size_t)ng);
  if (s->nz == 0) return 0;
  int rc = s->core_positions(t, p, w, pos);
  if (rc) return rc;
  for (int k = 0; k < s->nz; ++k) {
    const ttb_subsys_point *pt = &s->points[k];
    const double *base = pt->torder == 0 ? x : pt->torder == 1 ? x + nq : xdot ? xdot + nq : NULL;
    xc[2 * ng + k] =
        base ? ttb_sub_field(s->built->sub[pt->sub], pt->line, pt->order, pos[k],
                             base + s->built->at[pt->sub])
             : 0.0;
  }
  return 0;
}

/* The substructures' part of xdot from x, the point forces lam at pos. */
static void sub_rates(const ttb_subsys *s, const double *x, const double *w, const double *lam,
                      const double *pos, double *xdot) {
  int nq = s->nq;
  for (int k = 0; k < s->nsub; ++k) {
    const ttb_sub *sub = s->built->sub[k];
    int at = s->built->at[k], n = ttb_sub_ndof(sub);
    memcpy(xdot + at, x + nq + at, sizeof(double) * (size_t)n);
    ttb_sub_accel(sub, w + s->built->wat[k], x + at, x + nq + at, NULL, xdot + nq + at);
  }
  for (int k = 0; k < s->nz; ++k) {
    if (lam[k] == 0) continue;
    const ttb_subsys_point *pt = &s->points[k];
    const ttb_sub *sub = s->built->sub[pt->sub];
    const double *minv = sub_w(s, w, pt->sub, TTB_SUB_MINV);
    int dof[4];
    double N[4];
    int nd = ttb_sub_shape(sub, pt->line, pt->order, pos[k], dof, N);
    double *a = xdot + nq + s->built->at[pt->sub];
    for (int i = 0; i < nd; ++i)
      if (dof[i] >= 0) a[dof[i]] += minv[dof[i]] * N[i] * lam[k];
  }
}

int ttb_subsys_precompute(const ttb_subsys *s, const double *p, double *w) {
  if (!s->built) return -1;
  int rc = s->core_precompute(p, w);
  if (rc) return rc;
  int np = (int)(sizeof(ttb_sub_props) / sizeof(double));
  double *props = calloc((size_t)np * (size_t)(s->nsub > 0 ? s->nsub : 1), sizeof *props);
  if (!props) return -1;
  if ((rc = s->core_props(p, w, props))) goto done;
  for (int k = 0; k < s->nsub; ++k) {
    ttb_sub_props pr;
    memcpy(&pr, props + (size_t)np * (size_t)k, sizeof pr);
    rc = ttb_sub_assemble(s->built->sub[k], &pr, w + s->built->wat[k]);
    if (rc > 0) rc = s->built->at[k] + rc; /* 1 + the coordinate */
    else if (rc < 0) rc = TTB_PRECOMPUTE_PROPERTY;
    if (rc) break;
  }
done:
  free(props);
  return rc;
}

int ttb_subsys_rhs(const ttb_subsys *s, double t, const double *x, const double *p,
                   const double *w, double *xdot) {
  if (!s->built) return -1;
  int ng = s->ng, nz = s->nz;
  double xc[2 * ng + nz + 1], xcd[2 * ng + 1], lam[nz + 1], pos[nz + 1];
  int rc = core_state(s, t, x, NULL, p, w, xc, pos);
  if (rc || (rc = s->core_rhs(t, xc, p, w, xcd, lam))) return rc;
  memcpy(xdot, xcd, sizeof(double) * (size_t)ng);
  memcpy(xdot + s->nq, xcd + ng, sizeof(double) * (size_t)ng);
  sub_rates(s, x, w, lam, pos, xdot);
  return 0;
}

/* Where the core's derivatives go in a whole Jacobian: jac_x's (the core's
   2 ng state columns first) or the stiffness's (its ng; only points of
   torder 0 have columns there, the model being at rest). */
typedef struct whole {
  const ttb_subsys *s;
  const ttb_sparsity *pattern; /* the whole one */
  int nstate;                  /* the core's columns before its field points */
  int statics;                 /* the stiffness */
  const double *pos;           /* the points' positions */
} whole;

/* Point k's shape at its position (0 DOFs when the whole has no column of
   it: a rate or an acceleration in the stiffness). */
static int point_shape(const whole *h, int k, int dof[4], double N[4]) {
  const ttb_subsys_point *pt = &h->s->points[k];
  if (h->statics && pt->torder != 0) return 0;
  return ttb_sub_shape(h->s->built->sub[pt->sub], pt->line, pt->order, h->pos[k], dof, N);
}

/* J += the core's derivatives vals (pattern cp, rows and state columns the
   core's): a state column as it is, a field point's spread over the DOFs of
   the element under the point. */
static void add_core(const whole *h, const ttb_sparsity *cp, const double *vals, double *J) {
  const int *col = h->pattern->colind, *row = h->pattern->row;
  int dof[4];
  double N[4];
  for (int c = 0; c < cp->ncol; ++c)
    for (int e = cp->colind[c]; e < cp->colind[c + 1]; ++e) {
      int r = full_col(h->s, cp->row[e]);
      if (c < h->nstate) {
        J[find(col, row, full_col(h->s, c), r)] += vals[e];
        continue;
      }
      const ttb_subsys_point *pt = &h->s->points[c - h->nstate];
      int nd = point_shape(h, c - h->nstate, dof, N);
      for (int i = 0; i < nd; ++i)
        if (dof[i] >= 0) J[find(col, row, point_col(h->s, pt, dof[i]), r)] += vals[e] * N[i];
    }
}

/* J += the point forces' derivatives: dl, dense nz x the core's columns
   (its structural non-zeros in lp), spread over the rows row_at + the DOFs
   under each point, each times Minv there (jac_x: accelerations; minv set)
   or -1 (the stiffness, whose residual is K u - f_g - N lam). A force that
   depends on a field point lands only where the substructure's own pattern
   couples the two (the same element). */
static void add_forces(const whole *h, const ttb_sparsity *lp, const double *dl, int row_at,
                       const double *w, int minv_rows, double *J) {
  const ttb_subsys *s = h->s;
  const int *col = h->pattern->colind, *row = h->pattern->row, nz = s->nz;
  int dof[4], dof2[4];
  double N[4], N2[4];
  for (int c = 0; c < lp->ncol; ++c)
    for (int e = lp->colind[c]; e < lp->colind[c + 1]; ++e) {
      int k = lp->row[e];
      double d = dl[k + (size_t)c * (size_t)nz];
      if (d == 0) continue;
      const ttb_subsys_point *pt = &s->points[k];
      const double *minv = minv_rows ? sub_w(s, w, pt->sub, TTB_SUB_MINV) : NULL;
      int at = s->built->at[pt->sub];
      int nd = ttb_sub_shape(s->built->sub[pt->sub], pt->line, pt->order, h->pos[k], dof, N);
      const ttb_subsys_point *p2 = c >= h->nstate ? &s->points[c - h->nstate] : NULL;
      int nd2 = p2 && p2->sub == pt->sub ? point_shape(h, c - h->nstate, dof2, N2) : 0;
      for (int i = 0; i < nd; ++i) {
        if (dof[i] < 0) continue;
        int r = row_at + at + dof[i];
        double coef = minv ? minv[dof[i]] * N[i] * d : -(N[i] * d);
        if (!p2) {
          J[find(col, row, full_col(s, c), r)] += coef;
          continue;
        }
        for (int j = 0; j < nd2; ++j) {
          if (dof2[j] < 0) continue;
          long at2 = find(col, row, point_col(s, p2, dof2[j]), r);
          if (at2 >= 0) J[at2] += coef * N2[j];
        }
      }
    }
}

int ttb_subsys_jac_x(const ttb_subsys *s, double t, const double *x, const double *p,
                     const double *w, double *xdot, double *jac) {
  if (!s->built) return -1;
  int ng = s->ng, nz = s->nz, nq = s->nq, nc = 2 * ng + nz;
  const ttb_sparsity *cj = s->core_jac, *lj = s->lam_jac;
  const int *col = s->jac->colind;
  double xc[nc + 1], xcd[2 * ng + 1], lam[nz + 1], pos[nz + 1];
  /* the core's Jacobian and the point forces' (nz x nc: on the heap) */
  const size_t njc = (size_t)cj->colind[cj->ncol] + 1;
  double *jc = malloc(sizeof(double) * (njc + (size_t)nz * (size_t)nc + 1)), *dl = jc + njc;
  if (!jc) return -1;
  int rc = core_state(s, t, x, NULL, p, w, xc, pos);
  if (rc || (rc = s->core_jac_x(t, xc, p, w, xcd, jc, lam, dl))) {
    free(jc);
    return rc;
  }
  if (xdot) {
    memcpy(xdot, xcd, sizeof(double) * (size_t)ng);
    memcpy(xdot + nq, xcd + ng, sizeof(double) * (size_t)ng);
    sub_rates(s, x, w, lam, pos, xdot);
  }
  memset(jac, 0, sizeof(double) * (size_t)col[2 * nq]);
  whole h = {s, s->jac, 2 * ng, 0, pos};
  add_core(&h, cj, jc, jac);
  for (int k = 0; k < s->nsub; ++k) {
    const ttb_sub *sub = s->built->sub[k];
    const ttb_sparsity *kp = ttb_sub_pattern(sub);
    const double *mk = sub_w(s, w, k, TTB_SUB_MINVK), *mc = sub_w(s, w, k, TTB_SUB_MINVC);
    const long *km = s->built->kmap[k], *cm = s->built->cmap[k], *im = s->built->imap[k];
    for (int j = 0; j < kp->ncol; ++j) {
      jac[im[j]] = 1.0;
      for (int e = kp->colind[j]; e < kp->colind[j + 1]; ++e) {
        jac[km[e]] -= mk[e];
        jac[cm[e]] -= mc[e];
      }
    }
  }
  add_forces(&h, lj, dl, nq, w, 1, jac);
  free(jc);
  return 0;
}

int ttb_subsys_outputs(const ttb_subsys *s, double t, const double *x, const double *xdot,
                       const double *p, const double *w, double *y) {
  if (!s->built) return -1;
  int ng = s->ng, nz = s->nz;
  double xc[2 * ng + nz + 1], xcd[2 * ng + 1], pos[nz + 1];
  int rc = core_state(s, t, x, xdot, p, w, xc, pos);
  if (rc) return rc;
  memcpy(xcd, xdot, sizeof(double) * (size_t)ng);
  memcpy(xcd + ng, xdot + s->nq, sizeof(double) * (size_t)ng);
  return s->core_outputs(t, xc, xcd, p, w, y);
}

int ttb_subsys_mass(const ttb_subsys *s, double t, const double *q, const double *p,
                    const double *w, double *M) {
  if (!s->built) return -1;
  int ng = s->ng;
  size_t nq = (size_t)s->nq;
  double *Mg = malloc(sizeof(double) * ((size_t)ng * (size_t)ng + 1));
  if (!Mg) return -1;
  int rc = s->core_mass(t, q, p, w, Mg);
  if (rc) {
    free(Mg);
    return rc;
  }
  memset(M, 0, sizeof(double) * nq * nq);
  for (int j = 0; j < ng; ++j)
    for (int i = 0; i < ng; ++i) M[(size_t)i + (size_t)j * nq] = Mg[i + j * ng];
  free(Mg);
  for (int k = 0; k < s->nsub; ++k) {
    const double *minv = sub_w(s, w, k, TTB_SUB_MINV);
    size_t at = (size_t)s->built->at[k];
    for (int i = 0; i < ttb_sub_ndof(s->built->sub[k]); ++i)
      M[(at + (size_t)i) * (nq + 1)] = 1.0 / minv[i];
  }
  return 0;
}

int ttb_subsys_static_residual(const ttb_subsys *s, double t, const double *q, const double *p,
                               const double *w, double *g, double *K) {
  if (!s->built) return -1;
  int ng = s->ng, nz = s->nz, nc = ng + nz, nq = s->nq;
  const ttb_sparsity *cs = s->core_stiff, *ls = s->lam_stiff;
  double qc[2 * ng + nz + 1], pos[nz + 1], lam[nz + 1], gc[ng + 1];
  /* the core's stiffness and the point forces' (nz x nc: on the heap) */
  const size_t nkc = (size_t)cs->colind[cs->ncol] + 1;
  double *kc = malloc(sizeof(double) * (nkc + (size_t)nz * (size_t)nc + 1)), *dl = kc + nkc;
  int rc = kc ? 0 : -1;
  if (rc) return rc;
  {
    /* the core reads q at rest: velocities and the points' rates zero */
    memcpy(qc, q, sizeof(double) * (size_t)ng);
    memset(qc + ng, 0, sizeof(double) * (size_t)ng);
    if (nz) rc = s->core_positions(t, p, w, pos);
    for (int k = 0; k < nz && !rc; ++k) {
      const ttb_subsys_point *pt = &s->points[k];
      qc[2 * ng + k] = pt->torder ? 0.0
                                  : ttb_sub_field(s->built->sub[pt->sub], pt->line, pt->order,
                                                  pos[k], q + s->built->at[pt->sub]);
    }
  }
  /* core_static reads z from q[2 ng ..]: qc is laid out so */
  if (!rc) rc = s->core_static(t, qc, p, w, gc, kc, lam, dl);
  if (rc) {
    free(kc);
    return rc;
  }
  if (g) {
    memcpy(g, gc, sizeof(double) * (size_t)ng);
    for (int k = 0; k < s->nsub; ++k) {
      int at = s->built->at[k];
      ttb_sub_static(s->built->sub[k], w + s->built->wat[k], q + at, NULL, g + at);
    }
    for (int k = 0; k < nz; ++k) { /* g -= N lam_S */
      const ttb_subsys_point *pt = &s->points[k];
      if (lam[k] != 0)
        ttb_sub_spread(s->built->sub[pt->sub], pt->line, pt->order, pos[k], -lam[k],
                       g + s->built->at[pt->sub]);
    }
  }
  if (K) {
    whole h = {s, s->stiff, ng, 1, pos};
    memset(K, 0, sizeof(double) * (size_t)s->stiff->colind[nq]);
    add_core(&h, cs, kc, K);
    for (int k = 0; k < s->nsub; ++k) {
      const ttb_sparsity *kp = ttb_sub_pattern(s->built->sub[k]);
      const double *kv = sub_w(s, w, k, TTB_SUB_K);
      const long *sm = s->built->smap[k];
      for (int e = 0; e < kp->colind[kp->ncol]; ++e) K[sm[e]] += kv[e];
    }
    add_forces(&h, ls, dl, 0, w, 0, K);
  }
  free(kc);
  return 0;
}

/* ---- accessors (ttb_subsys_sens.c) ---- */

int ttb_subsys_core_state(const ttb_subsys *s, double t, const double *x, const double *xdot,
                          const double *p, const double *w, double *xc, double *pos) {
  return s->built ? core_state(s, t, x, xdot, p, w, xc, pos) : -1;
}

const ttb_sub *ttb_subsys_sub(const ttb_subsys *s, int k) { return s->built->sub[k]; }

int ttb_subsys_first(const ttb_subsys *s, int k) { return s->built->at[k]; }

const double *ttb_subsys_minv(const ttb_subsys *s, const double *w, int k) {
  return sub_w(s, w, k, TTB_SUB_MINV);
}
