/*
 * ttb_sub_spec.c: a substructure's layout checked before it is built
 * (ttb_sub_data.h), and where a track's sleepers lie.
 *
 * Sleeper j lies at p_j = x_a + sleeper_offset + j l_s for j = 0, 1, ...
 * while p_j <= x_b; a position within TTB_SUB_SNAP l_s of x_b is x_b (the
 * sum of many spacings rounds), so that no rail element comes out a
 * rounding error long. The DOFs are bounded before anything is allocated:
 * a track has at least 2 per rail node less its 4 held ends, its rail
 * elements being (sleepers - 1) rail_per_bay plus the end pieces', each
 * ceil(length / (l_s / rail_per_bay)); a beam has 2 per node less its
 * supports, nodes = spans x elements + 1. Elements shorter than 1e-8 of
 * the positions' magnitude are refused: their lengths, differences of
 * positions, would have lost their digits.
 */
#include <math.h>
#include <stdio.h>

#include "ttb_sub_data.h"

static double sleeper_at(const ttb_sub_spec *s, int j) {
  return s->x_a + s->sleeper_offset + j * s->l_s;
}

int ttb_sub_sleepers(const ttb_sub_spec *s, double *p) {
  const double tol = TTB_SUB_SNAP * s->l_s;
  int j;
  for (j = 0;; j++) {
    double x = sleeper_at(s, j);
    if (x > s->x_b + tol) return j;
    if (p) p[j] = fabs(x - s->x_b) <= tol ? s->x_b : x;
  }
}

int ttb_sub_on_deck(const ttb_sub_spec *s, int k, double x) {
  const double tol = TTB_SUB_SNAP * s->l_s;
  return x >= s->deck[k].from - tol && x <= s->deck[k].to + tol;
}

int ttb_sub_piece(const ttb_sub_spec *s, double len) {
  double m = ceil(len / (s->l_s / s->rail_per_bay) - TTB_SUB_SNAP);
  return m > 0 ? (int)m : 0;
}

static int finite2(double a, double b) { return isfinite(a) && isfinite(b); }

/* An element h long at positions up to max(|x_a|, |x_b|) keeps the digits
   of its length: h above RESOLUTION times that. */
#define RESOLUTION 1e-8
static int unresolved(const ttb_sub_spec *s, double h, ttb_error *err) {
  const double x = fmax(fabs(s->x_a), fabs(s->x_b));
  if (h > RESOLUTION * x) return 0;
  return ttb_fail(err, TTB_EINVAL, "substructure: elements of %g m at positions near %g m: "
                  "their lengths would lose their digits (give elements over %g m)", h, x,
                  RESOLUTION * x);
}

int ttb_sub_too_many(ttb_error *err, double n) {
  return ttb_fail(err, TTB_EINVAL, "substructure: %.0f DOFs or more, beyond %d: fewer elements "
                  "or a shorter line", n, TTB_SUB_MAX_DOF);
}

/* Supports of deck or beam `what` (its name in messages): inside (lo, hi),
   increasing. */
static int check_inner(ttb_error *err, const char *what, int ninner, const double *inner,
                       double lo, double hi) {
  int i;
  if (ninner < 0 || ninner > TTB_SUB_MAX_INNER)
    return ttb_fail(err, TTB_EINVAL, "substructure: %s: %d inner supports: give 0 to %d", what,
                    ninner, TTB_SUB_MAX_INNER);
  for (i = 0; i < ninner; i++) {
    double prev = i ? inner[i - 1] : lo;
    if (!(inner[i] > prev && inner[i] < hi && isfinite(inner[i])))
      return ttb_fail(err, TTB_EINVAL, "substructure: %s: inner support %d at %g m does not lie "
                      "between %g m (the support before) and %g m (the end)", what, i + 1,
                      inner[i], prev, hi);
  }
  return 0;
}

static int check_deck(const ttb_sub_spec *s, int k, ttb_error *err) {
  const ttb_sub_deck *d = &s->deck[k];
  char what[32];
  int j, n = ttb_sub_sleepers(s, NULL), on = 0;
  if (!finite2(d->from, d->to))
    return ttb_fail(err, TTB_EINVAL, "substructure: deck %d [%g, %g] m: its ends must be finite",
                    k + 1, d->from, d->to);
  if (!(d->from < d->to))
    return ttb_fail(err, TTB_EINVAL, "substructure: deck %d [%g, %g] m: its ends do not increase",
                    k + 1, d->from, d->to);
  if (d->from < s->x_a || d->to > s->x_b)
    return ttb_fail(err, TTB_EINVAL, "substructure: deck %d [%g, %g] m lies outside the line "
                    "[%g, %g] m", k + 1, d->from, d->to, s->x_a, s->x_b);
  if (k > 0 && !(d->from > s->deck[k - 1].to))
    return ttb_fail(err, TTB_EINVAL, "substructure: deck %d [%g, %g] m does not begin after deck "
                    "%d [%g, %g] m ends (decks in order along the line, apart)", k + 1, d->from,
                    d->to, k, s->deck[k - 1].from, s->deck[k - 1].to);
  if (d->layout != TTB_DECK_BED && d->layout != TTB_DECK_SPRING && d->layout != TTB_DECK_LUMPED)
    return ttb_fail(err, TTB_EINVAL, "substructure: deck %d: layout %d: give TTB_DECK_BED (%d), "
                    "TTB_DECK_SPRING (%d) or TTB_DECK_LUMPED (%d)", k + 1, (int)d->layout,
                    TTB_DECK_BED, TTB_DECK_SPRING, TTB_DECK_LUMPED);
  for (j = 0; j < n; j++) on += ttb_sub_on_deck(s, k, sleeper_at(s, j));
  if (!on)
    return ttb_fail(err, TTB_EINVAL, "substructure: deck %d [%g, %g] m: no sleeper lies on it "
                    "(it would carry nothing)", k + 1, d->from, d->to);
  snprintf(what, sizeof what, "deck %d", k + 1);
  return check_inner(err, what, d->ninner, d->inner, d->from, d->to);
}

static int check_track(const ttb_sub_spec *s, ttb_error *err) {
  double span = s->x_b - s->x_a, bays, elements;
  int k, rc;
  if (s->kind == TTB_SUB_TRACK2 && !(s->b_r > 0 && isfinite(s->b_r)))
    return ttb_fail(err, TTB_EINVAL, "substructure: half the rail spacing b_r = %g m must be "
                    "positive and finite", s->b_r);
  if (s->kind == TTB_SUB_TRACK2 && !(s->b_b > 0 && isfinite(s->b_b)))
    return ttb_fail(err, TTB_EINVAL, "substructure: the ballast springs' offset b_b = %g m must "
                    "be positive and finite", s->b_b);
  if (!(s->l_s > 0 && isfinite(s->l_s)))
    return ttb_fail(err, TTB_EINVAL, "substructure: sleeper spacing l_s = %g m must be positive "
                    "and finite", s->l_s);
  if (!(s->sleeper_offset >= 0 && s->sleeper_offset < s->l_s))
    return ttb_fail(err, TTB_EINVAL, "substructure: sleeper_offset = %g m must lie in [0, l_s = "
                    "%g m)", s->sleeper_offset, s->l_s);
  if (s->rail_per_bay < 1)
    return ttb_fail(err, TTB_EINVAL, "substructure: rail_per_bay = %d: give 1 or more rail "
                    "elements per sleeper bay", s->rail_per_bay);
  if (s->ends != TTB_END_FREE && s->ends != TTB_END_PINNED && s->ends != TTB_END_FIXED)
    return ttb_fail(err, TTB_EINVAL, "substructure: rail ends %d: give TTB_END_FREE (%d), "
                    "TTB_END_PINNED (%d) or TTB_END_FIXED (%d)", (int)s->ends, TTB_END_FREE,
                    TTB_END_PINNED, TTB_END_FIXED);
  if (sleeper_at(s, 0) > s->x_b + TTB_SUB_SNAP * s->l_s)
    return ttb_fail(err, TTB_EINVAL, "substructure: no sleeper on the line [%g, %g] m: the first "
                    "would lie at %g m", s->x_a, s->x_b, s->x_a + s->sleeper_offset);
  if ((rc = unresolved(s, s->l_s / s->rail_per_bay, err))) return rc;
  /* the rail elements, in doubles: the sleepers may be more than an int */
  bays = floor((span - s->sleeper_offset) / s->l_s + TTB_SUB_SNAP);
  elements = bays * s->rail_per_bay + ttb_sub_piece(s, s->sleeper_offset) +
             ttb_sub_piece(s, span - s->sleeper_offset - bays * s->l_s);
  {
    /* a TRACK2 has two rails and two DOFs a sleeper */
    const double rails = s->kind == TTB_SUB_TRACK2 ? 2 : 1;
    const double n = rails * (2 * (elements + 1) - 4 + (bays + 1));
    if (n > TTB_SUB_MAX_DOF) return ttb_sub_too_many(err, n);
  }
  if (s->ndeck < 0 || s->ndeck > TTB_SUB_MAX_BRIDGES)
    return ttb_fail(err, TTB_EINVAL, "substructure: %d decks: give 0 to %d", s->ndeck,
                    TTB_SUB_MAX_BRIDGES);
  if (s->kind == TTB_SUB_TRACK2 && s->ndeck > TTB_SUB_MAX_BRIDGES / 2)
    return ttb_fail(err, TTB_EINVAL, "substructure: %d decks: give 0 to %d on a 3D track (each "
                    "takes two deck properties, right and left)", s->ndeck,
                    TTB_SUB_MAX_BRIDGES / 2);
  for (k = 0; k < s->ndeck; k++)
    if ((rc = check_deck(s, k, err))) return rc;
  return 0;
}

static int check_beam(const ttb_sub_spec *s, ttb_error *err) {
  int rc, i;
  double n;
  if (s->elements < 1)
    return ttb_fail(err, TTB_EINVAL, "substructure: beam: %d elements per span: give 1 or more",
                    s->elements);
  if ((rc = check_inner(err, "beam", s->ninner, s->inner, s->x_a, s->x_b))) return rc;
  for (i = 0; i <= s->ninner; i++) {
    const double a = i ? s->inner[i - 1] : s->x_a, b = i < s->ninner ? s->inner[i] : s->x_b;
    if ((rc = unresolved(s, (b - a) / s->elements, err))) return rc;
  }
  n = 2 * ((s->ninner + 1.0) * s->elements + 1) - (s->ninner + 2);
  return n > TTB_SUB_MAX_DOF ? ttb_sub_too_many(err, n) : 0;
}

int ttb_sub_check_spec(const ttb_sub_spec *s, ttb_error *err) {
  if (s->kind != TTB_SUB_TRACK && s->kind != TTB_SUB_BEAM && s->kind != TTB_SUB_TRACK2)
    return ttb_fail(err, TTB_EINVAL, "substructure: kind %d: give TTB_SUB_TRACK (%d), "
                    "TTB_SUB_BEAM (%d) or TTB_SUB_TRACK2 (%d)", (int)s->kind, TTB_SUB_TRACK,
                    TTB_SUB_BEAM, TTB_SUB_TRACK2);
  if (!finite2(s->x_a, s->x_b))
    return ttb_fail(err, TTB_EINVAL, "substructure: line [%g, %g] m: its ends must be finite",
                    s->x_a, s->x_b);
  if (!(s->x_a < s->x_b))
    return ttb_fail(err, TTB_EINVAL, "substructure: line [%g, %g] m: its ends do not increase",
                    s->x_a, s->x_b);
  return s->kind == TTB_SUB_BEAM ? check_beam(s, err) : check_track(s, err);
}
