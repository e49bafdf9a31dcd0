/*
 * ttb_newmark.c: the newmark and hht methods, the implicit fixed-step
 * schemes of structural dynamics, for a system in second-order form
 * x = [q, v], F(t, x) = [v, a(t, q, v)] (ttb_system.second_order), v = q'.
 *
 * Newmark's family, in the acceleration form: with a_n the step's starting
 * (algorithmic) acceleration, the unknown a_{n+1} gives
 *
 *     q_{n+1} = q_n + h v_n + h^2 ((1/2 - beta) a_n + beta a_{n+1}),
 *     v_{n+1} = v_n + h ((1 - gamma) a_n + gamma a_{n+1}),
 *
 * and Hilber, Hughes and Taylor's alpha (-1/3 <= alpha <= 0) solves
 *
 *     R(a_{n+1}) = a_{n+1} - (1 + alpha) a(t_{n+1}, q_{n+1}, v_{n+1})
 *                          + alpha a(t_n, q_n, v_n) = 0,
 *
 * for a constant mass matrix M exactly HHT's M a_{n+1} + (1 + alpha)
 * (C v + K q - p)_{n+1} - alpha (C v + K q - p)_n = 0. newmark is average
 * acceleration, alpha = 0, beta = 1/4, gamma = 1/2 (the trapezoidal rule:
 * no numerical damping, the period of a mode of frequency omega lengthened
 * to 2 pi / omega_h with omega_h h = 2 atan(omega h / 2)); hht takes
 * beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha: second order,
 * unconditionally stable, and damping modes with h omega >> 1 towards the
 * spectral radius (1 + alpha) / (1 - alpha). a_0 = a(t_0, q_0, v_0).
 *
 * Newton's iteration on R uses J = I - (1 + alpha)(beta h^2 A_q +
 * gamma h A_v), A_q = da/dq and A_v = da/dv the lower blocks of the
 * system's sparse Jacobian, J factorised by KLU (ttb_klu.h) over the union
 * of the two blocks' patterns and the diagonal. It is solved in one of two
 * ways (o->linear_solver).
 *
 * Low-rank (auto, from LOWRANK_MIN_NQ = 200 coordinates): a model with a
 * finite-element substructure has a J that is constant but for a few rows
 * and columns, the vehicle's and the DOFs under the wheels (the linear
 * block's I + cq Minv K + cv Minv C does not change with a fixed step). J0,
 * the first step's, is factorised once; every step takes a fresh Jacobian
 * at its predictor, finds the entries in which it differs from J0's (blocks
 * of the system's Jacobian bitwise equal to the kept copy skipped at once,
 * jac_change) and solves J = J0 + E_R D E_C^T by Woodbury's identity
 * (ttb_lowrank.h): exact Newton with no refactorisation, the unit solves
 * J0^-1 e_i of the rows under a wheel kept until the wheel has passed.
 * While h is within STEP_RTOL of J0's step, J is built with J0's step, so
 * that the constant entries stay bitwise equal. A change in more than
 * LOWRANK_RANK = 128 (or nq / 4) rows or columns, a singular capacitance
 * matrix or a new step size renews J0 at the current J; LOWRANK_MISSES = 2
 * renewals in a row for the rank (a model whose Jacobian moves everywhere,
 * as a wheel over a modal bridge's every mode) turn the run over to the
 * second way, and so does a model beyond 174 762 coordinates, whose kept
 * unit solves (3/2 LOWRANK_RANK columns of nq) would take more than
 * LOWRANK_MAX_BYTES = 256 MiB. models/fe_coach.lua: 7 519 rhs calls, 2
 * factorisations.
 *
 * Refactorised (sparse, and below 200 coordinates): the factorisation is kept
 * from step to step (modified Newton) and redone, with a new Jacobian, when
 * the step size changes (the last step, shorter), when the iteration
 * contracts slowly (rate rho = |da_k| / |da_{k-1}| > 0.3: at once within the
 * step, or at the next step when the step still converged) or fails, and
 * at the start of a step when the factorisation is as old (in steps) as the
 * last one that contracted too slowly (age_limit; every AGE_PROBE = 4th
 * such renewal raises the limit by a step, to try an older one again): the
 * in-step renewal would waste the iterations done before it (for
 * models/fe_coach.lua 14 % of the rhs calls). An in-step renewal keeps the
 * iterate and its rhs.
 *
 * In this second way, the iteration on a kept factorisation (one of an earlier step) is
 * accelerated by Anderson's mixing (depth AA_DEPTH = 4, the history cleared
 * at each step and factorisation; anderson() below; on a fresh one it is
 * modified Newton's own, as is the failure test below): a moving contact (a wheel on the rail's
 * elements, its Hertz stiffness above the rail's own) changes the Jacobian
 * in a few directions from step to step, and plain modified Newton then
 * contracts by rho ~ 0.25 per iteration for 5 to 9 iterations, where the
 * accelerated one (GMRES on the linearised step, preconditioned by the old
 * factors) needs 3 to 5 (models/fe_coach.lua at the defaults: 33 300 rhs
 * calls and 1 820 factorisations before both changes, 20 100 and 1 280
 * after). The iterate a_k is accepted when |da_k| / (1 - rho) <= 0.1, |.|
 * the RMS norm of the increment's effect on the state, [beta h^2 da,
 * gamma h da], with the step's weights 1 / (atol + rtol |x_i|) (x_n's,
 * computed once a step), da_i counting only beyond a_i's own
 * rounding, 4 eps |a_i| (an increment below it cannot move a). The rhs's
 * rounding sets a floor too: a stiff spring's force k q rounds to
 * k eps |q|, and v_{n+1} to gamma h k eps |q|, which tolerances below it
 * cannot meet. On the low-rank way, whose Newton is exact and converges
 * quadratically (rho ~ 1e-5 on fe_coach), the iterate a_k + da_k is accepted
 * instead as soon as its own estimated error rho |da_k| / (1 - rho) is
 * below 0.1 (k >= 1, rho <= 0.3), with F(t_{n+1}, x_{n+1}) = [v_{n+1},
 * (a_{n+1} + alpha a_n') / (1 + alpha)], a_n' the acceleration of F(t_n,
 * x_n): the relation the step's equation holds, which a_{n+1} satisfies
 * within the same error. The solve that would only show da_{k+1} small,
 * and the rhs before it, are saved (a third of a step's solves and rhs).
 * The state and F(t_{n+1}, x_{n+1}) the driver gets are those
 * of the accepted a_{n+1}. Failing with a fresh Jacobian (rho > 0.9, or 10
 * iterations) is TTB_ENOCONV, whose message names these causes.
 *
 * The local error estimate of Zienkiewicz and Xie (1991), the difference to
 * the third-order Taylor expansion of q, e_q = h^2 (beta - 1/6) (a_{n+1} -
 * a_n), in the RMS norm of dopri5's error test over q, is the step's
 * estimate; the stats report its largest over the run (err_est_max). The
 * driver (ttb_integrate.c) does the steps, outputs (cubic Hermite in
 * between), events and blow-up checks as for rk4; everything here is
 * allocated once, before the first step.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_integrate.h"
#include "ttb_klu.h"
#include "ttb_lowrank.h"
#include "ttb_stepper.h"

#define NEWTON_TOL 0.1  /* the accepted iterate's estimated error, in the weighted norm */
#define RHO_SLOW 0.3    /* a contraction slower than this refactorises */
#define RHO_DIVERGE 0.9 /* ... and this one with a fresh Jacobian fails */
#define MAX_ITER 10     /* iterations on one factorisation */
#define ROUNDING (4.0 * DBL_EPSILON) /* a's own rounding, relative */
#define AGE_PROBE 4     /* early refactorisations before an older factorisation is tried */
#define AA_DEPTH 4      /* Anderson acceleration: differences kept (wdots and mix are
                           written for 4) */
typedef char aa_depth_is_4[AA_DEPTH == 4 ? 1 : -1];
#define PIVOT_RTOL 1e-12 /* J's pivot test (ttb_klu.h) */
#define LOWRANK_MIN_NQ 200 /* from this size J is solved as a low-rank change of a kept one */
#define LOWRANK_RANK 128   /* ... changing in at most this many rows and columns (and nq / 4) */
#define LOWRANK_MAX_BYTES (256.0 * 1024 * 1024) /* ... while its kept unit solves
                                                   (ttb_lowrank_kept_bytes) take at most this */
#define LOWRANK_MISSES 2   /* ... until this many Jacobians in a row changed in more */
#define STEP_RTOL 1e-3   /* a step that changed by more than this refactorises (not the
                            rounding of t_n + h, which moves h by ~1e-16 a step) */

typedef struct newmark {
  const char *method;
  int nq;
  double alpha, beta, gamma, rtol, atol;
  ttb_error *err;
  ttb_klu *klu;
  ttb_lowrank *lr;          /* J as a change of a kept factorisation; NULL: modified Newton */
  int lr_misses;            /* Jacobians in a row that changed in too many rows or columns */
  double *jv_ref;           /* with lr: the system's Jacobian at the kept factorisation, */
  int *jcol;                /* J's column of each of its entries, */
  int *chg_row, *chg_col;   /* the change of J from the kept one (ttb_lowrank_update) */
  double *chg_val;
  int *colptr, *row, *diag; /* J's pattern (nq x nq) and its diagonal's places */
  int *pos;                 /* per entry of the system's Jacobian: its place in J, or -1 */
  double *jv, *jval;        /* the system's Jacobian, J */
  double *a, *an, *da;      /* a_{n+1} iterated, a_n, the increment */
  double *w;                /* the step's weights of an increment (increment_norm) */
  int depth;                /* Anderson's history: at most AA_DEPTH differences */
  int nhist, head, prev;    /* differences held, the slot of the newest, fprev/gprev set */
  double *df, *dg;          /* AA_DEPTH x nq: differences of f and of a + f */
  double *fprev, *gprev;    /* the last iterate's f and a + f */
  double gram[AA_DEPTH][AA_DEPTH];
  double h_fact;            /* the step J was factorised for, 0 before the first */
  int refresh;              /* refactorise at the next step */
  int age, age_limit, early; /* steps on this factorisation; the age at which the last one
                               contracted too slowly (0: none), refactorisations since */
  long step;                /* steps begun */
} newmark;

/* J's pattern: column j holds row j and the rows i - nq of the entries in
   the lower rows i >= nq of the system's columns j (A_q) and nq + j (A_v);
   pos the place in J of every such entry, -1 for the upper rows'. */
static int build_pattern(newmark *m, const ttb_sparsity *sp) {
  const int nq = m->nq;
  int j, at = 0;
  for (j = 0; j < nq; j++) {
    int p = sp->colind[j], q = sp->colind[nq + j], pe = sp->colind[j + 1],
        qe = sp->colind[nq + j + 1], diag_done = 0;
    while (p < pe && sp->row[p] < nq) m->pos[p++] = -1;
    while (q < qe && sp->row[q] < nq) m->pos[q++] = -1;
    m->colptr[j] = at;
    for (;;) {
      int rp = p < pe ? sp->row[p] - nq : INT_MAX, rq = q < qe ? sp->row[q] - nq : INT_MAX;
      int r = diag_done ? INT_MAX : j;
      if (rp < r) r = rp;
      if (rq < r) r = rq;
      if (r == INT_MAX) break;
      if (r == j) diag_done = 1, m->diag[j] = at;
      if (rp == r && ++p < pe && sp->row[p] - nq <= r) return -1; /* rows not ascending */
      if (rq == r && ++q < qe && sp->row[q] - nq <= r) return -1;
      if (rp == r) m->pos[p - 1] = at;
      if (rq == r) m->pos[q - 1] = at;
      m->row[at++] = r;
    }
  }
  m->colptr[nq] = at;
  return 0;
}

static void free_state(newmark *m) {
  if (!m) return;
  ttb_lowrank_free(m->lr);
  free(m->jv_ref);
  free(m->jcol);
  ttb_klu_free(m->klu);
  free(m->colptr);
  free(m->pos);
  free(m->jv);
  free(m->a);
  free(m);
}

/* The most rows and columns a low-rank change of an nq x nq J may have. */
static int lowrank_rank(int nq) { return nq / 4 < LOWRANK_RANK ? nq / 4 : LOWRANK_RANK; }

/* The low-rank solve's state, for a system of njv Jacobian entries. */
static int lowrank_begin(newmark *m, int njv) {
  const int nq = m->nq, nj = m->colptr[nq];
  int j, k;
  if (ttb_lowrank_create(&m->lr, m->klu, nq, lowrank_rank(nq)))
    return TTB_ENOMEM;
  m->jv_ref = malloc(sizeof(double) * 2 * ((size_t)njv + 1));
  m->jcol = malloc(sizeof(int) * ((size_t)nj + 2 * (size_t)njv + 1));
  if (!m->jv_ref || !m->jcol) return TTB_ENOMEM;
  m->chg_val = m->jv_ref + njv + 1;
  m->chg_row = m->jcol + nj;
  m->chg_col = m->chg_row + njv;
  for (j = 0; j < nq; j++)
    for (k = m->colptr[j]; k < m->colptr[j + 1]; k++) m->jcol[k] = j;
  return 0;
}

/* The entries from..to of the system's Jacobian that differ from the kept
   one's, as changes of J (their coefficient c in J, cq or cv), appended
   after the n found; bitwise-equal blocks of CHUNK are passed at once. */
#define CHUNK 32
static int jac_change(newmark *m, int from, int to, double c, int n) {
  const double *jv = m->jv, *ref = m->jv_ref;
  for (int k0 = from; k0 < to; k0 += CHUNK) {
    const int k1 = k0 + CHUNK < to ? k0 + CHUNK : to;
    if (!memcmp(jv + k0, ref + k0, sizeof(double) * (size_t)(k1 - k0))) continue;
    for (int k = k0; k < k1; k++)
      if (jv[k] != ref[k] && m->pos[k] >= 0) {
        m->chg_row[n] = m->row[m->pos[k]];
        m->chg_col[n] = m->jcol[m->pos[k]];
        m->chg_val[n++] = -c * (jv[k] - ref[k]);
      }
  }
  return n;
}

static int nm_begin(ttb_eval *e, const ttb_integrate_opts *o, ttb_error *err) {
  const ttb_system *s = e->sys;
  const ttb_sparsity *sp = s->jac_sparsity;
  const char *label = ttb_system_label(s);
  newmark *m;
  int nq = s->nx / 2, njv, rc;
  if (!s->second_order || s->nx % 2)
    return ttb_fail(err, TTB_EINVAL,
                    "%s: method %s integrates a system in second-order form x = [q, q'], F = "
                    "[q', a(t, q, q')] (a model's own), and this one is not (a fit's "
                    "forward-sensitivity system, say); use method bdf or dopri5",
                    label, o->method->name);
  if (!s->jac || !sp)
    return ttb_fail(err, TTB_EINVAL,
                    "%s has no Jacobian: method %s needs one for its Newton iterations; use "
                    "--method bdf (its Jacobian by differences) or dopri5",
                    label, o->method->name);
  if (sp->nrow != s->nx || sp->ncol != s->nx)
    return ttb_fail(err, TTB_EINVAL, "%s: Jacobian sparsity is %d x %d for %d states", label,
                    sp->nrow, sp->ncol, s->nx);
  njv = sp->colind[s->nx];
  m = calloc(1, sizeof *m);
  if (m) {
    m->colptr = malloc(sizeof(int) * ((size_t)nq + 1 + (size_t)njv + (size_t)nq + (size_t)nq));
    m->pos = malloc(sizeof(int) * ((size_t)njv + 1));
    m->jv = malloc(sizeof(double) * ((size_t)njv + (size_t)njv + (size_t)nq + 1));
    m->a = malloc(sizeof(double) * (2 * AA_DEPTH + 6) * ((size_t)nq + 1));
  }
  if (!m || !m->colptr || !m->pos || !m->jv || !m->a) {
    free_state(m);
    return ttb_fail(err, TTB_ENOMEM, "%s: out of memory for method %s", label, o->method->name);
  }
  m->row = m->colptr + nq + 1;
  m->diag = m->row + njv + nq;
  m->jval = m->jv + njv;
  m->an = m->a + nq;
  m->da = m->an + nq;
  m->w = m->da + nq;
  m->fprev = m->w + nq;
  m->gprev = m->fprev + nq;
  m->df = m->gprev + nq;
  m->dg = m->df + (size_t)AA_DEPTH * nq;
  m->depth = AA_DEPTH;
  m->method = o->method->name;
  m->nq = nq;
  m->alpha = o->method == ttb_hht ? o->hht_alpha : 0.0;
  m->beta = 0.25 * (1.0 - m->alpha) * (1.0 - m->alpha);
  m->gamma = 0.5 - m->alpha;
  m->rtol = o->rtol;
  m->atol = o->atol;
  m->err = err;
  if (build_pattern(m, sp)) {
    free_state(m);
    return ttb_fail(err, TTB_EINVAL,
                    "%s: Jacobian sparsity: the rows of a column are not ascending", label);
  }
  if ((rc = ttb_klu_analyze(&m->klu, nq, m->colptr, m->row))) {
    int nnz = m->colptr[nq];
    free_state(m);
    return ttb_fail(err, rc, "%s: method %s: the sparse LU (KLU) refuses the Newton matrix's "
                    "pattern (%d x %d, %d entries)%s", label, o->method->name, nq, nq, nnz,
                    rc == TTB_ENOMEM ? ": out of memory" : "");
  }
  if (nq >= LOWRANK_MIN_NQ && o->linear_solver == TTB_LINEAR_AUTO &&
      ttb_lowrank_kept_bytes(nq, lowrank_rank(nq)) <= LOWRANK_MAX_BYTES &&
      (rc = lowrank_begin(m, njv))) {
    free_state(m);
    return ttb_fail(err, rc, "%s: out of memory for method %s", label, o->method->name);
  }
  e->state = m;
  return 0;
}

static void nm_end(ttb_eval *e) {
  free_state(e->state);
  e->state = NULL;
}

/* The weights of increment_norm for the step from x: w_i = (beta h^2 /
   (atol + rtol |q_i|))^2 + (gamma h / (atol + rtol |v_i|))^2. */
TTB_STATE_LOOPS
static void weights(newmark *m, double h, const double *x) {
  const int nq = m->nq;
  const double cq = m->beta * h * h, cv = m->gamma * h;
  int i;
  for (i = 0; i < nq; i++) {
    double rq = cq / (m->atol + m->rtol * fabs(x[i]));
    double rv = cv / (m->atol + m->rtol * fabs(x[nq + i]));
    m->w[i] = rq * rq + rv * rv;
  }
}

/* RMS over q and v of the increment's effect [beta h^2 d, gamma h d], d_i
   the part of |da_i| beyond a_i's rounding, weighted by the step's w. */
TTB_STATE_LOOPS
static double increment_norm(const newmark *m) {
  const int nq = m->nq;
  double s = 0.0;
  int i;
  for (i = 0; i < nq; i++) {
    double d = fabs(m->da[i]) - ROUNDING * fabs(m->a[i]);
    d = d > 0.0 ? d : 0.0;
    s += d * d * m->w[i];
  }
  return sqrt(s / (2.0 * nq));
}

/* out_k = <x, y_k> in the step's weights, k < AA_DEPTH, in one pass (y_k
   beyond those wanted may repeat one: their sums are not used). */
TTB_STATE_LOOPS
static void wdots(const newmark *m, const double *x, const double *const *y, double *out) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  const double *y0 = y[0], *y1 = y[1], *y2 = y[2], *y3 = y[3];
  int i;
  for (i = 0; i < m->nq; i++) {
    double wx = m->w[i] * x[i];
    s0 += wx * y0[i], s1 += wx * y1[i], s2 += wx * y2[i], s3 += wx * y3[i];
  }
  out[0] = s0, out[1] = s1, out[2] = s2, out[3] = s3;
}

/* The new differences df = f - fprev, dg = a + f - gprev, and fprev = f,
   gprev = a + f. */
TTB_STATE_LOOPS
static void new_difference(newmark *m, double *df, double *dg) {
  int i;
  for (i = 0; i < m->nq; i++) {
    double f = m->da[i], g = m->a[i] + f;
    df[i] = f - m->fprev[i];
    dg[i] = g - m->gprev[i];
    m->fprev[i] = f;
    m->gprev[i] = g;
  }
}

/* a := a + f - sum_k c_k dG_k (c_k = 0 beyond those wanted). */
TTB_STATE_LOOPS
static void mix(newmark *m, const double *const *dg, const double *c) {
  const double *g0 = dg[0], *g1 = dg[1], *g2 = dg[2], *g3 = dg[3], *f = m->da;
  const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
  int i;
  for (i = 0; i < m->nq; i++)
    m->a[i] += f[i] - (c0 * g0[i] + c1 * g1[i] + c2 * g2[i] + c3 * g3[i]);
}

/* Anderson's acceleration of the modified Newton iteration a := a + da
   (Walker and Ni 2011): with f_k = da_k and g_k = a_k + f_k, the differences
   dF_j, dG_j of the last ones, a_{k+1} = g_k - dG c, c minimising
   |f_k - dF c| in the step's weights (normal equations, the oldest
   differences dropped while they are nearly dependent). On a linear
   problem GMRES preconditioned by the kept factorisation: the few
   directions in which the Jacobian moved since (a moving contact) are
   found in as many iterations instead of contracting by rho each. */
static void anderson(newmark *m) {
  const int nq = m->nq, depth = m->depth;
  const double *df[AA_DEPTH], *dg[AA_DEPTH];
  double dots[AA_DEPTH], c[AA_DEPTH];
  int i, j, k, n, slot[AA_DEPTH];
  if (depth <= 0 || !m->prev) { /* the step's (or factorisation's) first iterate */
    for (i = 0; i < nq; i++) {
      m->fprev[i] = m->da[i];
      m->a[i] = m->gprev[i] = m->a[i] + m->da[i];
    }
    m->prev = 1;
    return;
  }
  m->head = (m->head + 1) % depth;
  if (m->nhist < depth) m->nhist++;
  n = m->nhist;
  for (k = 0; k < AA_DEPTH; k++) { /* newest first; the unused repeat the newest */
    slot[k] = (m->head - (k < n ? k : 0) + depth) % depth;
    df[k] = m->df + (size_t)slot[k] * nq;
    dg[k] = m->dg + (size_t)slot[k] * nq;
  }
  new_difference(m, (double *)df[0], (double *)dg[0]);
  wdots(m, df[0], df, dots);
  for (k = 0; k < n; k++) m->gram[slot[0]][slot[k]] = m->gram[slot[k]][slot[0]] = dots[k];
  wdots(m, m->da, df, dots);
  while (n > 0) { /* least squares by Cholesky of the Gram matrix, dropping the oldest */
    double g[AA_DEPTH][AA_DEPTH];
    int ok = 1;
    for (k = 0; k < n; k++)
      for (j = 0; j < n; j++) g[k][j] = m->gram[slot[k]][slot[j]];
    for (k = 0; k < n && ok; k++) {
      double d = g[k][k];
      for (j = 0; j < k; j++) d -= g[k][j] * g[k][j];
      if (!(d > 1e-10 * g[k][k])) {
        ok = 0;
        break;
      }
      g[k][k] = sqrt(d);
      for (i = k + 1; i < n; i++) {
        double e = g[i][k];
        for (j = 0; j < k; j++) e -= g[i][j] * g[k][j];
        g[i][k] = e / g[k][k];
      }
    }
    if (!ok) {
      m->nhist = --n;
      continue;
    }
    for (k = 0; k < n; k++) {
      c[k] = dots[k];
      for (j = 0; j < k; j++) c[k] -= g[k][j] * c[j];
      c[k] /= g[k][k];
    }
    for (k = n - 1; k >= 0; k--) {
      for (j = k + 1; j < n; j++) c[k] -= g[j][k] * c[j];
      c[k] /= g[k][k];
    }
    break;
  }
  for (k = n; k < AA_DEPTH; k++) c[k] = 0.0;
  mix(m, dg, c);
}

/* a := a + da, modified Newton's own step. */
TTB_STATE_LOOPS
static void plain(newmark *m) {
  int i;
  for (i = 0; i < m->nq; i++) m->a[i] += m->da[i];
}

/* xnew = [q_{n+1}, v_{n+1}] of the iterate a. */
TTB_STATE_LOOPS
static void predict(const newmark *m, double h, const double *x, double *xnew) {
  const int nq = m->nq;
  const double *q = x, *v = x + nq;
  const double c0 = h * h * (0.5 - m->beta), c1 = h * h * m->beta;
  const double d0 = h * (1.0 - m->gamma), d1 = h * m->gamma;
  int i;
  for (i = 0; i < nq; i++) {
    xnew[i] = q[i] + h * v[i] + c0 * m->an[i] + c1 * m->a[i];
    xnew[nq + i] = v[i] + d0 * m->an[i] + d1 * m->a[i];
  }
}

/* J from the system's Jacobian at (t, x), factorised, or (m->lr) as a change
   of the kept factorisation's; J's step is the kept one's while h is within
   its rounding (STEP_RTOL), so that J's constant entries stay bitwise. */
static int setup(newmark *m, ttb_eval *e, double t, double h, const double *x) {
  const ttb_system *s = e->sys;
  const ttb_sparsity *sp = s->jac_sparsity;
  const double hj = m->lr && fabs(h - m->h_fact) <= STEP_RTOL * h ? m->h_fact : h;
  const double cq = (1.0 + m->alpha) * m->beta * hj * hj, cv = (1.0 + m->alpha) * m->gamma * hj;
  int j, k, rc, col;
  char name[160];
  if ((rc = ttb_eval_check(e, t, x))) return rc;
  e->njac++;
  if ((rc = s->jac(t, x, NULL, m->jv, s->params))) {
    e->rc = rc;
    e->t = t;
    return TTB_EMODEL;
  }
  m->nhist = m->prev = 0; /* Anderson's differences are of the old factorisation's map */
  m->refresh = 0;
  m->age = 0;
  if (m->lr && hj == m->h_fact) {
    const int nq = m->nq, mid = sp->colind[nq];
    int n = jac_change(m, 0, mid, cq, 0); /* the columns of q, then of q' */
    n = jac_change(m, mid, sp->colind[s->nx], cv, n);
    if (!ttb_lowrank_update(m->lr, n, m->chg_row, m->chg_col, m->chg_val, PIVOT_RTOL)) {
      m->lr_misses = 0;
      return 0;
    }
    if (++m->lr_misses >= LOWRANK_MISSES) { /* not low-rank: modified Newton from here */
      ttb_lowrank_free(m->lr);
      m->lr = NULL;
    }
  }
  memset(m->jval, 0, sizeof(double) * (size_t)m->colptr[m->nq]);
  for (j = 0; j < m->nq; j++) m->jval[m->diag[j]] = 1.0;
  for (j = 0; j < s->nx; j++) {
    double c = j < m->nq ? cq : cv;
    for (k = sp->colind[j]; k < sp->colind[j + 1]; k++)
      if (m->pos[k] >= 0) m->jval[m->pos[k]] -= c * m->jv[k];
  }
  if (m->lr) memcpy(m->jv_ref, m->jv, sizeof(double) * (size_t)sp->colind[s->nx]);
  e->nsetup++;
  m->h_fact = hj;
  rc = m->lr ? ttb_lowrank_reference(m->lr, m->jval, PIVOT_RTOL, &col)
             : ttb_klu_factor(m->klu, m->jval, PIVOT_RTOL, &col);
  if (rc == TTB_ESINGULAR)
    return ttb_fail(m->err, rc,
                    "%s: %s: the Newton matrix I - (1 + alpha)(beta h^2 da/dq + gamma h da/dq') "
                    "is singular at step %ld, t = %.10g s (no usable pivot in the column of %s)",
                    ttb_system_label(s), m->method, m->step, t,
                    col >= 0 && col < m->nq ? ttb_system_state_name(s, col, name, sizeof name)
                                            : "unknown");
  if (rc)
    return ttb_fail(m->err, rc, "%s: %s: the sparse LU (KLU) of the Newton matrix failed at "
                    "step %ld, t = %.10g s%s", ttb_system_label(s), m->method, m->step, t,
                    rc == TTB_ENOMEM ? ": out of memory" : "");
  return 0;
}

/* The Zienkiewicz-Xie estimate of the step just solved (a_{n+1} in m->a). */
static double error_estimate(const newmark *m, double h, const double *x, const double *xnew) {
  const double c = h * h * (m->beta - 1.0 / 6.0);
  double s = 0.0;
  int i;
  for (i = 0; i < m->nq; i++) {
    double r = c * (m->a[i] - m->an[i]) /
               (m->atol + m->rtol * fmax(fabs(x[i]), fabs(xnew[i])));
    s += r * r;
  }
  return sqrt(s / m->nq);
}

static int nm_fail_newton(const newmark *m, const ttb_eval *e, double t, double h, int iter,
                          double rho) {
  return ttb_fail(m->err, TTB_ENOCONV,
                  "%s: %s: the Newton iteration failed to converge at step %ld, t = %.10g s, "
                  "with step size %g (a fresh Jacobian, %d iterations, contraction rate %.3g): "
                  "the Jacobian may not be the rhs's, the solution is singular here, or "
                  "--rtol %g --atol %g ask for more than the rounding of the rhs allows (a "
                  "stiff spring); try looser tolerances or a smaller step, e.g. --dt %g",
                  ttb_system_label(e->sys), m->method, m->step, t, h, iter, rho, m->rtol, m->atol,
                  h / 4.0);
}

static int nm_step(ttb_eval *e, double t, double h, const double *x, const double *k1,
                   double *xnew, double *knew, double *xerr, double *work) {
  newmark *m = e->state;
  const int nq = m->nq;
  const double *fn = k1 + nq;
  double norm = 0.0, old = 0.0, rho = 0.0;
  int i, rc, iter = 0, fresh = 0, have_rhs = 0;
  int need_setup = m->lr || m->refresh || !(fabs(h - m->h_fact) <= STEP_RTOL * h);
  if (!need_setup && m->age_limit > 0 && m->age >= m->age_limit) {
    need_setup = 1; /* this old a factorisation was too slow the last time */
    if (++m->early >= AGE_PROBE) m->age_limit++, m->early = 0; /* try an older one now and then */
  }
  (void)xerr, (void)work;
  if (m->step++ == 0) memcpy(m->an, fn, sizeof(double) * (size_t)nq);
  memcpy(m->a, m->an, sizeof(double) * (size_t)nq); /* the predictor a_{n+1} = a_n */
  weights(m, h, x);
  m->nhist = m->prev = 0;
  for (;;) {
    if (!have_rhs) {
      predict(m, h, x, xnew);
      if ((rc = ttb_eval_rhs(e, t + h, xnew, knew))) return rc;
    }
    have_rhs = 0;
    if (need_setup) {
      if ((rc = setup(m, e, t + h, h, xnew))) return rc;
      need_setup = 0, fresh = 1, iter = 0, rho = 0.0;
    }
    for (i = 0; i < nq; i++)
      m->da[i] = -(m->a[i] - (1.0 + m->alpha) * knew[nq + i] + m->alpha * fn[i]);
    if (m->lr) ttb_lowrank_solve(m->lr, m->da);
    else ttb_klu_solve(m->klu, m->da);
    norm = increment_norm(m);
    if (iter > 0) rho = norm / old;
    if (norm <= NEWTON_TOL * (1.0 - fmin(rho, RHO_DIVERGE))) break;
    if (m->lr && iter > 0 && rho <= RHO_SLOW && rho * norm <= NEWTON_TOL * (1.0 - rho)) {
      plain(m); /* exact Newton: a + da, its error estimated as rho |da| / (1 - rho) */
      predict(m, h, x, xnew);
      for (i = 0; i < nq; i++) { /* F(t_{n+1}, x_{n+1}) that a satisfies within that error */
        knew[i] = xnew[nq + i];
        knew[nq + i] = (m->a[i] + m->alpha * fn[i]) / (1.0 + m->alpha);
      }
      break;
    }
    if (++iter >= MAX_ITER || !(rho <= RHO_DIVERGE) || (rho > RHO_SLOW && !fresh)) {
      if (fresh) return nm_fail_newton(m, e, t, h, iter, rho);
      if (m->age > 0) m->age_limit = m->age, m->early = 0;
      need_setup = have_rhs = 1;
      continue; /* the same iterate (its rhs kept), a new Jacobian */
    }
    if (fresh) plain(m);
    else anderson(m);
    old = norm;
  }
  if (rho > RHO_SLOW) m->refresh = 1;
  m->age++;
  norm = error_estimate(m, h, x, xnew);
  if (norm > e->err_est_max) e->err_est_max = norm;
  memcpy(m->an, m->a, sizeof(double) * (size_t)nq);
  return 0;
}

static const ttb_stepper_type newmark_type = {
    "newmark", 2, 0, 0, nm_step, ttb_hermite_dense, NULL, 0.0, nm_begin, nm_end};
static const ttb_stepper_type hht_type = {
    "hht", 2, 0, 0, nm_step, ttb_hermite_dense, NULL, 0.0, nm_begin, nm_end};
const ttb_stepper_type *const ttb_newmark = &newmark_type;
const ttb_stepper_type *const ttb_hht = &hht_type;
