/*
 * ttb_sub_assemble.c: a substructure's M, K, C and weight from its
 * properties, into the work array (ttb_substructure.h).
 *
 * A Hermite element of length l on (w1, theta1, w2, theta2):
 *   K_e = EI/l^3 [12 6l -12 6l; 6l 4l^2 -6l 2l^2; -12 -6l 12 -6l; 6l 2l^2 -6l 4l^2],
 *   M_e = diag(mu l/2, mu l^3/78, mu l/2, mu l^3/78)   (lumped, HRZ);
 * a link k, c between DOFs i and j adds k [1 -1; -1 1] to K and c [1 -1; -1 1]
 * to C on (i, j) (k on i alone when j is the ground); point masses add to
 * M's diagonal; a TRACK2's links with a sleeper's roll at an end add
 * k e e^T, e = e_i + c_i e_roll - e_j (the lever c = +-b_r, +-b_b), and
 * I_s on the roll. Rayleigh damping per component: the rail's (a beam's)
 * elements add a M_e + b K_e to C with the rail's a, b, deck k's elements
 * (and the ballast lumped on it, TTB_DECK_LUMPED: it moves with the deck)
 * with deck k's a, b; sleepers and ballast masses are damped by their
 * dampers only. Held DOFs take nothing. Then f_g,i = -g M_ii on vertical
 * DOFs, Minv = M^-1 and the rows of K and C scaled by it: (Minv K)_ij =
 * Minv_i K_ij, in the pattern's order.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ttb_sub_data.h"

long ttb_sub_nwork(const ttb_sub *sub) {
  return 2L * sub->n + 4L * sub->colind[sub->n];
}

long ttb_sub_w_offset(const ttb_sub *sub, ttb_sub_block b) {
  const long n = sub->n, nnz = sub->colind[sub->n];
  switch (b) {
  case TTB_SUB_MINV: return 0;
  case TTB_SUB_K: return n;
  case TTB_SUB_C: return n + nnz;
  case TTB_SUB_FG: return n + 2 * nnz;
  case TTB_SUB_MINVK: return 2 * n + 2 * nnz;
  case TTB_SUB_MINVC: return 2 * n + 3 * nnz;
  }
  return -1;
}

/* What a property must be: finite; finite and >= 0 (a stiffness, a
   damping, the ballast mass lumped on decks when no ballast DOF exists);
   finite and > 0 (a mass; positive by ttb_sub_check only, ttb_sub_assemble
   reports the DOF whose mass is not positive instead). */
enum { FINITE, NONNEGATIVE, MASS };

typedef struct prop {
  const char *name, *unit;
  double v;
  int must;
  int deck; /* 1 + its deck, 0 the rail's or beam's */
  int side; /* a TRACK2's deck line: 0 right, 1 left; -1 */
} prop;

/* The properties sub uses, into p; their number. */
static int props_used(const ttb_sub *sub, const ttb_sub_props *pr, prop *p) {
  int n = 0, k, ballast = 0, i, side = -1;
  const int two = sub->kind == TTB_SUB_TRACK2; /* deck lines: props deck[2 j + side] */
#define PROP(nm, unit, val, must, deck) (p[n++] = (prop){nm, unit, val, must, deck, side})
  PROP("g", "m/s^2", pr->g, FINITE, 0);
  PROP("EI", "N m^2", pr->EI, NONNEGATIVE, 0);
  PROP("mu", "kg/m", pr->mu, MASS, 0);
  PROP("a", "1/s", pr->a, NONNEGATIVE, 0);
  PROP("b", "s", pr->b, NONNEGATIVE, 0);
  if (sub->kind == TTB_SUB_BEAM) return n;
  for (i = 0; i < sub->n; i++) ballast |= sub->dof_kind[i] == TTB_DOF_BALLAST;
  PROP("k_p", "N/m", pr->k_p, NONNEGATIVE, 0);
  PROP("c_p", "N s/m", pr->c_p, NONNEGATIVE, 0);
  PROP("m_s", "kg", pr->m_s, MASS, 0);
  if (sub->kind == TTB_SUB_TRACK2) PROP("I_s", "kg m^2", pr->I_s, MASS, 0);
  PROP("k_b", "N/m", pr->k_b, NONNEGATIVE, 0);
  PROP("c_b", "N s/m", pr->c_b, NONNEGATIVE, 0);
  PROP("m_b", "kg", pr->m_b, ballast ? MASS : NONNEGATIVE, 0);
  PROP("k_f", "N/m", pr->k_f, NONNEGATIVE, 0);
  PROP("c_f", "N s/m", pr->c_f, NONNEGATIVE, 0);
  PROP("k_w", "N/m", pr->k_w, NONNEGATIVE, 0);
  PROP("c_w", "N s/m", pr->c_w, NONNEGATIVE, 0);
  for (k = 0; k < sub->nlines - 1 - two; k++) {
    const ttb_sub_deck_props *d = &pr->deck[k];
    const int j = two ? k / 2 + 1 : k + 1;
    side = two ? k % 2 : -1;
    PROP("EI", "N m^2", d->EI, NONNEGATIVE, j);
    PROP("mu", "kg/m", d->mu, MASS, j);
    PROP("a", "1/s", d->a, NONNEGATIVE, j);
    PROP("b", "s", d->b, NONNEGATIVE, j);
    PROP("k_d", "N/m", d->k_d, NONNEGATIVE, j);
    PROP("c_d", "N s/m", d->c_d, NONNEGATIVE, j);
  }
#undef PROP
  return n;
}

/* TTB_EINVAL naming the first property of pr that is not what it must be
   (masses: positive when `masses`, otherwise finite). */
static int check(const ttb_sub *sub, const ttb_sub_props *pr, int masses, ttb_error *err) {
  prop p[17 + 6 * TTB_SUB_MAX_BRIDGES];
  const int n = props_used(sub, pr, p);
  int i;
  for (i = 0; i < n; i++) {
    const int must = p[i].must == MASS && !masses ? FINITE : p[i].must;
    const char *what = must == FINITE ? "finite" : must == MASS ? "positive and finite"
                                                                : "finite and not negative";
    char deck[32] = "";
    if (isfinite(p[i].v) && (must == FINITE || (must == MASS ? p[i].v > 0 : p[i].v >= 0)))
      continue;
    if (p[i].deck)
      snprintf(deck, sizeof deck, "deck %d%s's ", p[i].deck,
               p[i].side < 0 ? "" : p[i].side ? " left" : " right");
    return ttb_fail(err, TTB_EINVAL, "substructure: %s%s = %g %s must be %s", deck, p[i].name,
                    p[i].v, p[i].unit, what);
  }
  return 0;
}

int ttb_sub_check(const ttb_sub *sub, const ttb_sub_props *pr, ttb_error *err) {
  return check(sub, pr, 1, err);
}

/* v[entry (i, j)] += s, nothing for a held i or j. */
static void add(const ttb_sub *sub, double *v, int i, int j, double s) {
  if (i >= 0 && j >= 0) v[ttb_sub_entry(sub, i, j)] += s;
}

/* Line l's elements into M (the diagonal), K and C. */
static void elements(const ttb_sub *sub, const ttb_sub_props *pr, int l, double *M, double *K,
                     double *C) {
  const ttb_sub_line *ln = &sub->line[l];
  const ttb_sub_deck_props *d = ln->props >= 0 ? &pr->deck[ln->props] : NULL;
  const double EI = d ? d->EI : pr->EI, mu = d ? d->mu : pr->mu;
  const double a = d ? d->a : pr->a, b = d ? d->b : pr->b;
  int e, r, q;
  for (e = 0; e + 1 < ln->nnode; e++) {
    const double L = ln->x[e + 1] - ln->x[e], c = EI / (L * L * L);
    const double k[4][4] = {{12, 6 * L, -12, 6 * L},
                            {6 * L, 4 * L * L, -6 * L, 2 * L * L},
                            {-12, -6 * L, 12, -6 * L},
                            {6 * L, 2 * L * L, -6 * L, 4 * L * L}};
    const double m[4] = {mu * L / 2, mu * L * L * L / 78, mu * L / 2, mu * L * L * L / 78};
    int dof[4];
    ttb_sub_element_dofs(ln, e, dof);
    for (r = 0; r < 4; r++) {
      if (dof[r] < 0) continue;
      M[dof[r]] += m[r];
      add(sub, C, dof[r], dof[r], a * m[r]);
      for (q = 0; q < 4; q++) {
        add(sub, K, dof[r], dof[q], c * k[r][q]);
        add(sub, C, dof[r], dof[q], b * c * k[r][q]);
      }
    }
  }
}

/* v += s [1 -1; -1 1] on (i, j); with levers (a TRACK2's rolls) v += s
   e e^T, e = e_i + ci e_ir - e_j - cj e_jr. */
static void add_link(const ttb_sub *sub, double *v, const ttb_sub_link *ln, double s) {
  const int i = ln->i, j = ln->j;
  if (ln->ir < 0 && ln->jr < 0) {
    add(sub, v, i, i, s), add(sub, v, j, j, s);
    add(sub, v, i, j, -s), add(sub, v, j, i, -s);
    return;
  }
  {
    const int d[4] = {i, ln->ir, j, ln->jr};
    const double e[4] = {1, ln->ci, -1, -ln->cj};
    int r, q;
    for (r = 0; r < 4; r++)
      for (q = 0; q < 4; q++)
        if (d[r] >= 0 && d[q] >= 0) add(sub, v, d[r], d[q], s * (e[r] * e[q]));
  }
}

static void links(const ttb_sub *sub, const ttb_sub_props *pr, double *K, double *C) {
  int i;
  for (i = 0; i < sub->nlinks; i++) {
    const ttb_sub_link *ln = &sub->link[i];
    double k = 0, c = 0;
    switch (ln->kind) {
    case TTB_LINK_PAD: k = pr->k_p, c = pr->c_p; break;
    case TTB_LINK_BALLAST: k = pr->k_b, c = pr->c_b; break;
    case TTB_LINK_SUBGRADE: k = pr->k_f, c = pr->c_f; break;
    case TTB_LINK_BED: k = pr->deck[ln->deck].k_d, c = pr->deck[ln->deck].c_d; break;
    case TTB_LINK_SHEAR: k = pr->k_w, c = pr->c_w; break;
    }
    add_link(sub, K, ln, k);
    add_link(sub, C, ln, c);
  }
}

static void points(const ttb_sub *sub, const ttb_sub_props *pr, double *M, double *C) {
  int i;
  for (i = 0; i < sub->npoints; i++) {
    const ttb_sub_point *pt = &sub->point[i];
    const double m = pt->kind == TTB_POINT_SLEEPER ? pr->m_s
                     : pt->kind == TTB_POINT_ROLL  ? pr->I_s
                                                   : pr->m_b;
    if (pt->dof < 0) continue;
    M[pt->dof] += m;
    if (pt->kind == TTB_POINT_LUMPED) add(sub, C, pt->dof, pt->dof, pr->deck[pt->deck].a * m);
  }
}

int ttb_sub_assemble(const ttb_sub *sub, const ttb_sub_props *pr, double *w) {
  const int n = sub->n, nnz = sub->colind[n];
  double *Minv = w + ttb_sub_w_offset(sub, TTB_SUB_MINV), *K = w + ttb_sub_w_offset(sub, TTB_SUB_K);
  double *C = w + ttb_sub_w_offset(sub, TTB_SUB_C), *fg = w + ttb_sub_w_offset(sub, TTB_SUB_FG);
  double *MK = w + ttb_sub_w_offset(sub, TTB_SUB_MINVK);
  double *MC = w + ttb_sub_w_offset(sub, TTB_SUB_MINVC);
  int i, l, p;
  if (check(sub, pr, 0, NULL)) return -1;
  memset(Minv, 0, sizeof *Minv * (size_t)n); /* M until inverted below */
  memset(K, 0, sizeof *K * (size_t)nnz), memset(C, 0, sizeof *C * (size_t)nnz);
  for (l = 0; l < sub->nlines; l++) elements(sub, pr, l, Minv, K, C);
  links(sub, pr, K, C);
  points(sub, pr, Minv, C);
  for (i = 0; i < n; i++) {
    if (!(Minv[i] > 0)) return 1 + i;
    fg[i] = ttb_sub_dof_vertical(sub, i) ? -pr->g * Minv[i] : 0.0;
    Minv[i] = 1 / Minv[i];
  }
  for (p = 0; p < nnz; p++) {
    MK[p] = Minv[sub->row[p]] * K[p];
    MC[p] = Minv[sub->row[p]] * C[p];
  }
  return 0;
}
