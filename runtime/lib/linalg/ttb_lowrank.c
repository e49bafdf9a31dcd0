/*
 * ttb_lowrank.c: A = A0 + E_R D E_C^T solved by Woodbury's identity on A0's
 * kept factorisation (ttb_lowrank.h for the mathematics).
 *
 * The W columns live in slots of n doubles, one per row, 3/2 max_rank of
 * them: a row leaving R keeps its slot until a new row needs one (the oldest
 * unused is taken), so a wheel that stays on an element costs no solve and
 * the vehicle's rows are solved once a reference. A column's entries below
 * DROP = 1e-18 of its largest are set to 0 (far below the rounding of the
 * product W t) and the rest kept as at most MAXSEG runs of indices: the
 * inverse of a track's Newton matrix decays along the track (the stiffness
 * of a few elements against the inertia 1 / (beta h^2) of their masses), so
 * a wheel's column is non-zero over a few metres of its DOFs, and W t costs
 * what those hold rather than r n.
 */
#include "ttb_lowrank.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_dense.h"
#include "ttb_status.h"
#include "ttb_stepper.h"

#define DROP 1e-18 /* a column's entries below this part of its largest are 0 */
#define MAXSEG 16  /* runs of non-zero entries kept per column (the last takes the rest) */
#define GAP 8      /* zeros between two runs that are not worth a new one */

struct ttb_lowrank {
  ttb_klu *klu;
  int n, max_rank, nslot, have_ref;
  int *rpos, *cpos;    /* n each: a row's place in R, a column's in C, or -1 */
  int *R, *C, r, c;    /* the change's rows and columns */
  double *D, *wc, *cap, *capscale, *g, *t; /* D (r x c), W[C, :] (c x r), Cap (c x c) */
  int *piv;
  double *W;           /* nslot columns of n: A0^-1 e_i */
  int *slot_row;       /* nslot: the row i of the slot's column, -1 */
  int *slot_of;        /* n: the slot holding row i's column, -1 */
  int *rslot;          /* max_rank: the slot of R_l */
  int *seg;            /* nslot x (1 + 2 MAXSEG): a column's runs, [lo, hi) pairs after their count */
  long *stamp, clock, unit_solves;
};

/* The slots of kept unit solves: 3/2 max_rank. */
static size_t slots(int max_rank) { return (size_t)max_rank + (size_t)max_rank / 2; }

double ttb_lowrank_kept_bytes(int n, int max_rank) {
  return (double)slots(max_rank) * (double)n * sizeof(double);
}

int ttb_lowrank_create(ttb_lowrank **out, ttb_klu *klu, int n, int max_rank) {
  ttb_lowrank *lr = calloc(1, sizeof *lr);
  const size_t k = (size_t)max_rank, nn = (size_t)n, ns = slots(max_rank);
  *out = NULL;
  if (!lr) return TTB_ENOMEM;
  lr->klu = klu, lr->n = n;
  lr->max_rank = max_rank, lr->nslot = (int)ns;
  lr->rpos = malloc(sizeof(int) * (3 * nn + 4 * k + ns + 1));
  lr->D = malloc(sizeof(double) * (3 * k * k + 3 * k + ns * nn));
  lr->stamp = calloc(ns, sizeof(long));
  lr->seg = malloc(sizeof(int) * ns * (1 + 2 * MAXSEG));
  if (!lr->rpos || !lr->D || !lr->stamp || !lr->seg) {
    ttb_lowrank_free(lr);
    return TTB_ENOMEM;
  }
  lr->cpos = lr->rpos + nn;
  lr->slot_of = lr->cpos + nn;
  lr->R = lr->slot_of + nn;
  lr->C = lr->R + k;
  lr->slot_row = lr->C + k;
  lr->rslot = lr->slot_row + ns;
  lr->piv = lr->rslot + k;
  lr->wc = lr->D + k * k;
  lr->cap = lr->wc + k * k;
  lr->capscale = lr->cap + k * k;
  lr->g = lr->capscale + k;
  lr->t = lr->g + k;
  lr->W = lr->t + k;
  for (size_t i = 0; i < nn; i++) lr->rpos[i] = lr->cpos[i] = lr->slot_of[i] = -1;
  for (size_t s = 0; s < ns; s++) lr->slot_row[s] = -1;
  *out = lr;
  return 0;
}

/* R and C emptied (their marks cleared). */
static void clear_change(ttb_lowrank *lr) {
  for (int l = 0; l < lr->r; l++) lr->rpos[lr->R[l]] = -1;
  for (int l = 0; l < lr->c; l++) lr->cpos[lr->C[l]] = -1;
  lr->r = lr->c = 0;
}

int ttb_lowrank_reference(ttb_lowrank *lr, const double *a, double rtol, int *singular_col) {
  int rc;
  clear_change(lr);
  for (int s = 0; s < lr->nslot; s++) /* every kept solve was A0's */
    if (lr->slot_row[s] >= 0) lr->slot_of[lr->slot_row[s]] = -1, lr->slot_row[s] = -1;
  rc = ttb_klu_factor(lr->klu, a, rtol, singular_col);
  lr->have_ref = rc == 0;
  return rc;
}

/* Index i into the list L (its place in pos), unless there; 1 when L is full. */
static int mark(int *pos, int *L, int *len, int max, int i) {
  if (pos[i] >= 0) return 0;
  if (*len == max) return 1;
  pos[i] = *len;
  L[(*len)++] = i;
  return 0;
}

/* Column w's entries below DROP of its largest set to 0, the rest's runs into seg. */
static void trim(int n, double *w, int *seg) {
  double big = 0.0;
  int j, ns = 0, last = -1;
  for (j = 0; j < n; j++) big = fabs(w[j]) > big ? fabs(w[j]) : big;
  for (j = 0; j < n; j++) {
    if (!(fabs(w[j]) > DROP * big)) {
      w[j] = 0.0;
      continue;
    }
    if (ns > 0 && (j - last <= GAP || ns == MAXSEG)) seg[2 * ns] = j + 1; /* the run goes on */
    else seg[1 + 2 * ns] = j, seg[2 + 2 * ns] = j + 1, ns++;
    last = j;
  }
  seg[0] = ns;
}

/* The slot of row i's column A0^-1 e_i, solved when it is not kept: the
   oldest slot of a row outside R is taken (there is one: nslot > max_rank). */
static int slot_for(ttb_lowrank *lr, int i) {
  int s = lr->slot_of[i], best = -1;
  if (s < 0) {
    for (int k = 0; k < lr->nslot; k++) {
      int ri = lr->slot_row[k];
      if (ri >= 0 && lr->rpos[ri] >= 0) continue;
      if (best < 0 || lr->stamp[k] < lr->stamp[best]) best = k;
      if (ri < 0) break;
    }
    s = best;
    if (lr->slot_row[s] >= 0) lr->slot_of[lr->slot_row[s]] = -1;
    double *w = lr->W + (size_t)s * lr->n;
    memset(w, 0, sizeof(double) * (size_t)lr->n);
    w[i] = 1.0;
    ttb_klu_solve(lr->klu, w);
    trim(lr->n, w, lr->seg + (size_t)s * (1 + 2 * MAXSEG));
    lr->unit_solves++;
    lr->slot_row[s] = i, lr->slot_of[i] = s;
  }
  lr->stamp[s] = ++lr->clock;
  return s;
}

int ttb_lowrank_update(ttb_lowrank *lr, int nchange, const int *row, const int *col,
                       const double *delta, double rtol) {
  int e, l, k, r, c;
  clear_change(lr);
  if (!lr->have_ref) return 1;
  for (e = 0; e < nchange; e++)
    if (mark(lr->rpos, lr->R, &lr->r, lr->max_rank, row[e]) ||
        mark(lr->cpos, lr->C, &lr->c, lr->max_rank, col[e])) {
      clear_change(lr);
      return 1;
    }
  r = lr->r, c = lr->c;
  if (!r) return 0;
  for (l = 0; l < r; l++) lr->rslot[l] = slot_for(lr, lr->R[l]);
  memset(lr->D, 0, sizeof(double) * (size_t)r * c);
  for (e = 0; e < nchange; e++) lr->D[lr->rpos[row[e]] + (size_t)lr->cpos[col[e]] * r] += delta[e];
  for (l = 0; l < r; l++) { /* W[C, :], column-major c x r */
    const double *w = lr->W + (size_t)lr->rslot[l] * lr->n;
    for (k = 0; k < c; k++) lr->wc[k + (size_t)l * c] = w[lr->C[k]];
  }
  for (k = 0; k < c; k++) { /* Cap = I + W[C, :] D, column k */
    double *cl = lr->cap + (size_t)k * c, big = 0.0;
    for (int i = 0; i < c; i++) cl[i] = i == k;
    for (l = 0; l < r; l++) {
      const double d = lr->D[l + (size_t)k * r], *w = lr->wc + (size_t)l * c;
      if (d != 0.0)
        for (int i = 0; i < c; i++) cl[i] += w[i] * d;
    }
    for (int i = 0; i < c; i++) big = cl[i] > big ? cl[i] : -cl[i] > big ? -cl[i] : big;
    lr->capscale[k] = big;
  }
  if (ttb_lu_factor(c, lr->cap, lr->piv, lr->capscale, rtol) < 0) return 0;
  clear_change(lr);
  return 1;
}

/* b -= sum_l t_l W_l over the slots of R, each over its runs. */
TTB_STATE_LOOPS
static void subtract_columns(const ttb_lowrank *lr, const double *t, double *b) {
  for (int l = 0; l < lr->r; l++) {
    const int *seg = lr->seg + (size_t)lr->rslot[l] * (1 + 2 * MAXSEG);
    const double *w = lr->W + (size_t)lr->rslot[l] * lr->n, tl = t[l];
    for (int k = 0; k < seg[0]; k++)
      for (int i = seg[1 + 2 * k]; i < seg[2 + 2 * k]; i++) b[i] -= tl * w[i];
  }
}

void ttb_lowrank_solve(ttb_lowrank *lr, double *b) {
  const int r = lr->r, c = lr->c;
  ttb_klu_solve(lr->klu, b);
  if (!r) return;
  for (int k = 0; k < c; k++) lr->g[k] = b[lr->C[k]];
  ttb_lu_solve(c, lr->cap, lr->piv, lr->g);
  for (int l = 0; l < r; l++) {
    double s = 0.0;
    for (int k = 0; k < c; k++) s += lr->D[l + (size_t)k * r] * lr->g[k];
    lr->t[l] = s;
  }
  subtract_columns(lr, lr->t, b);
}

void ttb_lowrank_stats(const ttb_lowrank *lr, int *rows, int *cols, long *unit_solves) {
  *rows = lr->r, *cols = lr->c, *unit_solves = lr->unit_solves;
}

void ttb_lowrank_free(ttb_lowrank *lr) {
  if (!lr) return;
  free(lr->rpos), free(lr->D), free(lr->stamp), free(lr->seg);
  free(lr);
}
