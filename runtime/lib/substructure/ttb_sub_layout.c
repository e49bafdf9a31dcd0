/*
 * ttb_sub_layout.c: a substructure's nodes, DOFs, links and point masses
 * from its spec (ttb_substructure.h), and what its DOFs are.
 *
 * A track's rail is cut at x_a, at every sleeper p_0 < ... < p_(ns-1) and at
 * x_b: each bay [p_j, p_(j+1)] into rail_per_bay equal elements, the end
 * pieces [x_a, p_0] and [p_(ns-1), x_b] into ceil(length / (l_s /
 * rail_per_bay)) (ttb_sub_piece). Sleeper j (point mass m_s) hangs under the
 * rail node at p_j by its pad; under it, by k_b, its ballast (point mass m_b,
 * on the subgrade k_f) off the decks, and on deck k (the sleepers in
 * [from, to]) as the deck's layout says: BED the ballast on the deck by k_d,
 * SPRING the sleeper on the deck, LUMPED the same with m_b on the deck's
 * node. Neighbouring ballast masses on the same ground (the subgrade, or
 * one deck) are joined by the shear spring k_w. A deck's nodes are its
 * sleepers' positions and its supports (one node where they coincide), w
 * held at the supports. A beam's nodes cut each span between its supports
 * (x_a, inner[], x_b) into `elements` equal elements, w held at the supports.
 *
 * DOFs are numbered in the order of ttb_substructure.h: the rail's nodes
 * (w, theta), the sleepers, the ballast masses, each deck's nodes (w,
 * theta); a beam's nodes (w, theta). Held DOFs get -1.
 *
 * A TRACK2 (build_track2) has the same nodes on two rails (lines 0 right,
 * 1 left, one a copy of the other's positions), a sleeper's (w_s, phi_s),
 * two ballast masses a sleeper (right, left), and two deck lines a deck
 * (2 + 2k right, 3 + 2k left, deck props 2k and 2k + 1); its pads and
 * ballast springs are links with a lever on the sleeper's roll (+-b_r,
 * +-b_b), both pads of a sleeper added before its ballast springs so that
 * the (w_s, phi_s) entries of the two sides cancel exactly.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_sub_data.h"

/* What ttb_sub_new builds with: the sleepers' positions, their rail node,
   deck (-1 none), deck node and DOFs. */
typedef struct sleepers {
  int n;
  double *p;
  int *rail_node, *deck, *deck_node, *dof, *ballast;
} sleepers;

static void sleepers_free(sleepers *sl) {
  free(sl->p);
  free(sl->rail_node);
  free(sl->deck);
  free(sl->deck_node);
  free(sl->dof);
  free(sl->ballast);
}

static int line_alloc(ttb_sub_line *ln, int nnode, int props) {
  ln->nnode = nnode, ln->props = props;
  ln->x = malloc(sizeof *ln->x * (size_t)nnode);
  ln->dof_w = malloc(sizeof *ln->dof_w * (size_t)nnode);
  ln->dof_th = malloc(sizeof *ln->dof_th * (size_t)nnode);
  return ln->x && ln->dof_w && ln->dof_th ? 0 : -1;
}

/* The next DOF (kind, line, index), or -1 when held. */
static int number(ttb_sub *sub, int held, int kind, int line, int index) {
  if (held) return -1;
  sub->dof_kind[sub->n] = (unsigned char)kind;
  sub->dof_line[sub->n] = (unsigned char)line;
  sub->dof_index[sub->n] = index;
  return sub->n++;
}

/* Line l's DOFs node by node; held_w[i], held_th[i] (NULL: none) hold them. */
static void number_line(ttb_sub *sub, int l, const char *held_w, const char *held_th) {
  ttb_sub_line *ln = &sub->line[l];
  int i;
  for (i = 0; i < ln->nnode; i++) {
    ln->dof_w[i] = number(sub, held_w && held_w[i], TTB_DOF_W, l, i);
    ln->dof_th[i] = number(sub, held_th && held_th[i], TTB_DOF_THETA, l, i);
  }
}

/* x[*k + 1 .. *k + m] = the m equal elements' ends from a to b (b exact). */
static void cut(double *x, int *k, double a, double b, int m) {
  int i;
  for (i = 1; i <= m; i++) x[++*k] = i == m ? b : a + (b - a) * i / m;
}

/* The rail's nodes, each sleeper's node; its ends held as s->ends says. */
static int rail(ttb_sub *sub, const ttb_sub_spec *s, sleepers *sl, char *held_w, char *held_th) {
  const int m0 = ttb_sub_piece(s, sl->p[0] - s->x_a);
  const int m1 = ttb_sub_piece(s, s->x_b - sl->p[sl->n - 1]);
  ttb_sub_line *ln = &sub->line[0];
  int j, k = 0;
  if (line_alloc(ln, 1 + m0 + (sl->n - 1) * s->rail_per_bay + m1, -1)) return -1;
  ln->x[0] = s->x_a;
  cut(ln->x, &k, s->x_a, sl->p[0], m0);
  for (j = 0; j < sl->n; j++) {
    sl->rail_node[j] = k;
    if (j + 1 < sl->n) cut(ln->x, &k, sl->p[j], sl->p[j + 1], s->rail_per_bay);
  }
  cut(ln->x, &k, sl->p[sl->n - 1], s->x_b, m1);
  memset(held_w, 0, (size_t)ln->nnode), memset(held_th, 0, (size_t)ln->nnode);
  held_w[0] = held_w[k] = s->ends != TTB_END_FREE;
  held_th[0] = held_th[k] = s->ends == TTB_END_FIXED;
  return 0;
}

/* Deck k's nodes (line l: k + 1, a TRACK2's 2 + 2 k): its sleepers'
   positions and its supports merged; held_w marks the supports. */
static int deck(ttb_sub *sub, const ttb_sub_spec *s, sleepers *sl, int k, int l, char *held_w) {
  const ttb_sub_deck *d = &s->deck[k];
  const double tol = TTB_SUB_SNAP * s->l_s;
  double sup[TTB_SUB_MAX_INNER + 2];
  const int nsup = d->ninner + 2;
  int first = -1, nsl = 0, j, a = 0, b = 0, n = 0;
  ttb_sub_line *ln = &sub->line[l];
  sup[0] = d->from, sup[nsup - 1] = d->to;
  memcpy(sup + 1, d->inner, sizeof *sup * (size_t)d->ninner);
  for (j = 0; j < sl->n; j++)
    if (sl->deck[j] == k) first = first < 0 ? j : first, nsl++;
  if (line_alloc(ln, nsl + nsup, k)) return -1;
  /* merge the supports sup[a..] with the deck's sleepers first + b.. */
  while (a < nsup || b < nsl) {
    const double xs = a < nsup ? sup[a] : HUGE_VAL, xp = b < nsl ? sl->p[first + b] : HUGE_VAL;
    const int take_s = xs <= xp + tol, take_p = xp <= xs + tol;
    ln->x[n] = take_s ? xs : xp;
    held_w[n] = (char)take_s;
    if (take_p) sl->deck_node[first + b++] = n;
    a += take_s, n++;
  }
  ln->nnode = n;
  return 0;
}

/* Which deck each sleeper lies on (-1 none). */
static void sleeper_decks(const ttb_sub_spec *s, sleepers *sl) {
  int j, k;
  for (j = 0; j < sl->n; j++) {
    sl->deck[j] = -1, sl->deck_node[j] = -1;
    for (k = 0; k < s->ndeck; k++)
      if (ttb_sub_on_deck(s, k, sl->p[j])) sl->deck[j] = k;
  }
}

/* A link stretching by (u_i + ci u_ir) - (u_j + cj u_jr) (ir, jr -1: none). */
static void add_lever(ttb_sub *sub, int i, int ir, double ci, int j, int jr, double cj, int kind,
                      int dk) {
  ttb_sub_link *ln = &sub->link[sub->nlinks++];
  ln->i = i, ln->j = j, ln->kind = kind, ln->deck = dk;
  ln->ir = ir, ln->jr = jr, ln->ci = ci, ln->cj = cj;
}

static void add_link(ttb_sub *sub, int i, int j, int kind, int dk) {
  add_lever(sub, i, -1, 0, j, -1, 0, kind, dk);
}

static void add_point(ttb_sub *sub, int dof, int kind, int dk) {
  ttb_sub_point *pt = &sub->point[sub->npoints++];
  pt->dof = dof, pt->kind = kind, pt->deck = dk;
}

/* Each sleeper's links and point masses. */
static void links(ttb_sub *sub, const ttb_sub_spec *s, const sleepers *sl) {
  int j;
  for (j = 0; j < sl->n; j++) {
    const int k = sl->deck[j];
    const int layout = k >= 0 ? (int)s->deck[k].layout : -1;
    const int deck_w = k >= 0 ? sub->line[k + 1].dof_w[sl->deck_node[j]] : -1;
    add_point(sub, sl->dof[j], TTB_POINT_SLEEPER, -1);
    add_link(sub, sub->line[0].dof_w[sl->rail_node[j]], sl->dof[j], TTB_LINK_PAD, -1);
    if (layout == TTB_DECK_SPRING || layout == TTB_DECK_LUMPED) {
      add_link(sub, sl->dof[j], deck_w, TTB_LINK_BALLAST, k);
      if (layout == TTB_DECK_LUMPED) add_point(sub, deck_w, TTB_POINT_LUMPED, k);
      continue;
    }
    add_point(sub, sl->ballast[j], TTB_POINT_BALLAST, -1);
    add_link(sub, sl->dof[j], sl->ballast[j], TTB_LINK_BALLAST, k);
    if (k < 0) add_link(sub, sl->ballast[j], -1, TTB_LINK_SUBGRADE, -1);
    else add_link(sub, sl->ballast[j], deck_w, TTB_LINK_BED, k);
    if (j + 1 < sl->n && sl->ballast[j + 1] >= 0 && sl->deck[j + 1] == k)
      add_link(sub, sl->ballast[j], sl->ballast[j + 1], TTB_LINK_SHEAR, -1);
  }
}

/* Allocates what sub holds for at most ndof DOFs, nlink links, npoint
   point masses. */
static int alloc_dofs(ttb_sub *sub, long ndof, int nlink, int npoint) {
  sub->dof_kind = malloc((size_t)ndof);
  sub->dof_line = malloc((size_t)ndof);
  sub->dof_index = malloc(sizeof *sub->dof_index * (size_t)ndof);
  sub->link = malloc(sizeof *sub->link * (size_t)(nlink > 0 ? nlink : 1));
  sub->point = malloc(sizeof *sub->point * (size_t)(npoint > 0 ? npoint : 1));
  return sub->dof_kind && sub->dof_line && sub->dof_index && sub->link && sub->point ? 0 : -1;
}

/* What both tracks (TRACK, TRACK2) lay out first: the sleepers (sl: their
   positions and decks, room for their DOFs; not sl->ballast) and the rail's
   nodes in line 0, with *held_w and *held_th, room for a line's held flags
   (rail() fills line 0's). sl and the two arrays are the caller's to free. */
static int sleepers_and_rail(ttb_sub *sub, const ttb_sub_spec *s, sleepers *sl, char **held_w,
                             char **held_th) {
  int maxnode;
  sl->n = ttb_sub_sleepers(s, NULL);
  sl->p = malloc(sizeof *sl->p * (size_t)sl->n);
  sl->rail_node = malloc(sizeof(int) * (size_t)sl->n), sl->deck = malloc(sizeof(int) * (size_t)sl->n);
  sl->deck_node = malloc(sizeof(int) * (size_t)sl->n), sl->dof = malloc(sizeof(int) * (size_t)sl->n);
  if (!sl->p || !sl->rail_node || !sl->deck || !sl->deck_node || !sl->dof) return -1;
  ttb_sub_sleepers(s, sl->p);
  sleeper_decks(s, sl);
  maxnode = 1 + ttb_sub_piece(s, sl->p[0] - s->x_a) + (sl->n - 1) * s->rail_per_bay +
            ttb_sub_piece(s, s->x_b - sl->p[sl->n - 1]);
  if (maxnode < sl->n + TTB_SUB_MAX_INNER + 2) maxnode = sl->n + TTB_SUB_MAX_INNER + 2;
  *held_w = malloc((size_t)maxnode), *held_th = malloc((size_t)maxnode);
  return !*held_w || !*held_th || rail(sub, s, sl, *held_w, *held_th) ? -1 : 0;
}

static int build_track(ttb_sub *sub, const ttb_sub_spec *s) {
  sleepers sl = {0};
  char *held_w = NULL, *held_th = NULL;
  long cap;
  int j, k, rc = -1;
  if (sleepers_and_rail(sub, s, &sl, &held_w, &held_th) ||
      !(sl.ballast = malloc(sizeof(int) * (size_t)sl.n)))
    goto done;
  sub->nlines = 1 + s->ndeck;
  cap = 2L * sub->line[0].nnode + 2L * sl.n;
  for (k = 0; k < s->ndeck; k++) cap += 2L * (sl.n + s->deck[k].ninner + 2);
  if (alloc_dofs(sub, cap, 4 * sl.n, 2 * sl.n)) goto done;
  number_line(sub, 0, held_w, held_th);
  for (j = 0; j < sl.n; j++) sl.dof[j] = number(sub, 0, TTB_DOF_SLEEPER, 0, j);
  for (j = 0; j < sl.n; j++) {
    const int k = sl.deck[j];
    const int own = k < 0 || s->deck[k].layout == TTB_DECK_BED;
    sl.ballast[j] = own ? number(sub, 0, TTB_DOF_BALLAST, 0, j) : -1;
  }
  for (k = 0; k < s->ndeck; k++) {
    if (deck(sub, s, &sl, k, k + 1, held_w)) goto done;
    number_line(sub, k + 1, held_w, NULL);
  }
  links(sub, s, &sl);
  rc = 0;
done:
  sleepers_free(&sl);
  free(held_w);
  free(held_th);
  return rc;
}

/* A TRACK2's links and point masses: per sleeper j and side (0 right, sign
   +1; 1 left, -1) the pad from rail side's node to the sleeper's point at
   sign b_r, the ballast spring from its point at sign b_b, and below it
   that side's ballast or deck line as the layout says. */
static void links2(ttb_sub *sub, const ttb_sub_spec *s, const sleepers *sl, const int *roll,
                   const int *ballast) {
  int j, side;
  for (j = 0; j < sl->n; j++) {
    const int k = sl->deck[j];
    const int layout = k >= 0 ? (int)s->deck[k].layout : -1;
    add_point(sub, sl->dof[j], TTB_POINT_SLEEPER, -1);
    add_point(sub, roll[j], TTB_POINT_ROLL, -1);
    /* both pads, then both ballast springs: their (w_s, phi_s) entries
       cancel exactly (+k b - k b, added in turn) */
    for (side = 0; side < 2; side++)
      add_lever(sub, sub->line[side].dof_w[sl->rail_node[j]], -1, 0, sl->dof[j], roll[j],
                (side ? -1.0 : 1.0) * s->b_r, TTB_LINK_PAD, -1);
    for (side = 0; side < 2; side++) {
      const double sign = side ? -1.0 : 1.0;
      const int deck_w = k >= 0 ? sub->line[2 + 2 * k + side].dof_w[sl->deck_node[j]] : -1;
      const int b = ballast[2 * j + side], dp = k >= 0 ? 2 * k + side : -1; /* its props */
      if (layout == TTB_DECK_SPRING || layout == TTB_DECK_LUMPED) {
        add_lever(sub, sl->dof[j], roll[j], sign * s->b_b, deck_w, -1, 0, TTB_LINK_BALLAST, dp);
        if (layout == TTB_DECK_LUMPED) add_point(sub, deck_w, TTB_POINT_LUMPED, dp);
        continue;
      }
      add_point(sub, b, TTB_POINT_BALLAST, -1);
      add_lever(sub, sl->dof[j], roll[j], sign * s->b_b, b, -1, 0, TTB_LINK_BALLAST, dp);
      if (k < 0) add_link(sub, b, -1, TTB_LINK_SUBGRADE, -1);
      else add_link(sub, b, deck_w, TTB_LINK_BED, dp);
      if (j + 1 < sl->n && ballast[2 * (j + 1) + side] >= 0 && sl->deck[j + 1] == k)
        add_link(sub, b, ballast[2 * (j + 1) + side], TTB_LINK_SHEAR, -1);
    }
  }
}

/* Line `to` a copy of line `from`'s nodes (its DOFs numbered apart). */
static int copy_line(ttb_sub *sub, int from, int to) {
  const ttb_sub_line *a = &sub->line[from];
  if (line_alloc(&sub->line[to], a->nnode, a->props)) return -1;
  memcpy(sub->line[to].x, a->x, sizeof *a->x * (size_t)a->nnode);
  return 0;
}

/* A TRACK2: the track's nodes on two rails, two deck lines a deck. */
static int build_track2(ttb_sub *sub, const ttb_sub_spec *s) {
  sleepers sl = {0};
  char *held_w = NULL, *held_th = NULL;
  int *roll = NULL, *ballast = NULL;
  long cap;
  int j, k, side, rc = -1;
  if (sleepers_and_rail(sub, s, &sl, &held_w, &held_th) || copy_line(sub, 0, 1)) goto done;
  roll = malloc(sizeof(int) * (size_t)sl.n), ballast = malloc(sizeof(int) * 2 * (size_t)sl.n);
  if (!roll || !ballast) goto done;
  sub->nlines = 2 + 2 * s->ndeck;
  cap = 4L * sub->line[0].nnode + 4L * sl.n;
  for (k = 0; k < s->ndeck; k++) cap += 4L * (sl.n + s->deck[k].ninner + 2);
  if (alloc_dofs(sub, cap, 8 * sl.n, 4 * sl.n)) goto done;
  number_line(sub, 0, held_w, held_th);
  number_line(sub, 1, held_w, held_th);
  for (j = 0; j < sl.n; j++) {
    sl.dof[j] = number(sub, 0, TTB_DOF_SLEEPER, 0, j);
    roll[j] = number(sub, 0, TTB_DOF_ROLL, 0, j);
  }
  for (j = 0; j < sl.n; j++) {
    const int k = sl.deck[j];
    const int own = k < 0 || s->deck[k].layout == TTB_DECK_BED;
    for (side = 0; side < 2; side++)
      ballast[2 * j + side] = own ? number(sub, 0, TTB_DOF_BALLAST, side, j) : -1;
  }
  for (k = 0; k < s->ndeck; k++) {
    if (deck(sub, s, &sl, k, 2 + 2 * k, held_w) || copy_line(sub, 2 + 2 * k, 3 + 2 * k))
      goto done;
    sub->line[2 + 2 * k].props = 2 * k, sub->line[3 + 2 * k].props = 2 * k + 1;
    number_line(sub, 2 + 2 * k, held_w, NULL);
    number_line(sub, 3 + 2 * k, held_w, NULL);
  }
  links2(sub, s, &sl, roll, ballast);
  rc = 0;
done:
  sleepers_free(&sl);
  free(roll);
  free(ballast);
  free(held_w);
  free(held_th);
  return rc;
}

static int build_beam(ttb_sub *sub, const ttb_sub_spec *s) {
  const int e = s->elements, nspan = s->ninner + 1;
  ttb_sub_line *ln = &sub->line[0];
  char *held;
  int sp, k = 0;
  if (line_alloc(ln, nspan * e + 1, -1) || alloc_dofs(sub, 2L * ln->nnode, 0, 0)) return -1;
  if (!(held = calloc((size_t)ln->nnode, 1))) return -1;
  sub->nlines = 1;
  ln->x[0] = s->x_a;
  held[0] = 1;
  for (sp = 0; sp < nspan; sp++) {
    const double a = sp ? s->inner[sp - 1] : s->x_a, b = sp < s->ninner ? s->inner[sp] : s->x_b;
    cut(ln->x, &k, a, b, e);
    held[k] = 1;
  }
  number_line(sub, 0, held, NULL);
  free(held);
  return 0;
}

ttb_sub *ttb_sub_new(const ttb_sub_spec *s, ttb_error *err) {
  ttb_sub *sub;
  int rc;
  if (ttb_sub_check_spec(s, err)) return NULL;
  if (!(sub = calloc(1, sizeof *sub))) goto nomem;
  sub->kind = s->kind;
  rc = s->kind == TTB_SUB_TRACK    ? build_track(sub, s)
       : s->kind == TTB_SUB_TRACK2 ? build_track2(sub, s)
                                   : build_beam(sub, s);
  if (rc) goto nomem;
  if (sub->n > TTB_SUB_MAX_DOF) {
    ttb_sub_too_many(err, sub->n);
    ttb_sub_free(sub);
    return NULL;
  }
  if (ttb_sub_build_pattern(sub, err)) {
    ttb_sub_free(sub);
    return NULL;
  }
  return sub;
nomem:
  ttb_fail(err, TTB_ENOMEM, "substructure: out of memory for its layout");
  ttb_sub_free(sub);
  return NULL;
}

void ttb_sub_free(ttb_sub *sub) {
  int l;
  if (!sub) return;
  for (l = 0; l < TTB_SUB_MAX_LINES; l++) {
    free(sub->line[l].x);
    free(sub->line[l].dof_w);
    free(sub->line[l].dof_th);
  }
  free(sub->link);
  free(sub->point);
  free(sub->dof_kind);
  free(sub->dof_line);
  free(sub->dof_index);
  free(sub->colind);
  free(sub->row);
  free(sub);
}

int ttb_sub_ndof(const ttb_sub *sub) { return sub->n; }
int ttb_sub_nlines(const ttb_sub *sub) { return sub->nlines; }
const ttb_sparsity *ttb_sub_pattern(const ttb_sub *sub) { return &sub->pattern; }

const char *ttb_sub_dof_name(const ttb_sub *sub, int i, char *buf, size_t size) {
  const int kind = sub->dof_kind[i], l = sub->dof_line[i], idx = sub->dof_index[i];
  const char *what = kind == TTB_DOF_W ? "w" : "theta", *side = l % 2 ? "l" : "r";
  if (kind == TTB_DOF_SLEEPER) snprintf(buf, size, "sleeper_%d", idx);
  else if (kind == TTB_DOF_ROLL) snprintf(buf, size, "sleeper_roll_%d", idx);
  else if (kind == TTB_DOF_BALLAST && sub->kind == TTB_SUB_TRACK2)
    snprintf(buf, size, "ballast_%s_%d", side, idx);
  else if (sub->kind == TTB_SUB_TRACK2 && l < 2) snprintf(buf, size, "rail_%s_%s_%d", side, what, idx);
  else if (sub->kind == TTB_SUB_TRACK2)
    snprintf(buf, size, "deck%d_%s_%s_%d", (l - 2) / 2 + 1, side, what, idx);
  else if (kind == TTB_DOF_BALLAST) snprintf(buf, size, "ballast_%d", idx);
  else if (sub->kind == TTB_SUB_BEAM) snprintf(buf, size, "beam_%s_%d", what, idx);
  else if (l == 0) snprintf(buf, size, "rail_%s_%d", what, idx);
  else snprintf(buf, size, "deck%d_%s_%d", l, what, idx);
  return buf;
}

const char *ttb_sub_dof_unit(const ttb_sub *sub, int i) {
  const int k = sub->dof_kind[i];
  return k == TTB_DOF_THETA || k == TTB_DOF_ROLL ? "rad" : "m";
}

int ttb_sub_dof_vertical(const ttb_sub *sub, int i) {
  return sub->dof_kind[i] != TTB_DOF_THETA && sub->dof_kind[i] != TTB_DOF_ROLL;
}

void ttb_sub_line_range(const ttb_sub *sub, int l, double *from, double *to) {
  const ttb_sub_line *ln = &sub->line[l];
  *from = ln->x[0], *to = ln->x[ln->nnode - 1];
}

int ttb_sub_line_dofs(const ttb_sub *sub, int l, int *dofs) {
  const ttb_sub_line *ln = &sub->line[l];
  int n = 0;
  for (int i = 0; i < ln->nnode; ++i)
    for (int k = 0; k < 2; ++k) {
      int d = k ? ln->dof_th[i] : ln->dof_w[i];
      if (d < 0) continue;
      if (dofs) dofs[n] = d;
      ++n;
    }
  return n;
}
