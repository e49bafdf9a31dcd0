/*
 * ttb_substructure.h: linear substructures held as sparse data: a track of
 * finite elements (rail on discrete pads, sleepers, ballast, subgrade, over
 * any number of bridges) or a beam of finite elements (a bridge), assembled
 * at run time from numbers and applied by sparse kernels. The generated code
 * of a model holds the vehicle, the couplings and the nonlinear parts only;
 * its size does not depend on the substructure's.
 *
 * A substructure with n degrees of freedom u obeys
 *     M u'' + C u' + K u = f_g + r(t),
 * M diagonal (lumped: HRZ for the Hermite elements, mu l / 2 on each w and
 * mu l^3 / 78 on each theta; point masses as they are), K and C sparse with
 * one pattern (C = a M + b K per component, Rayleigh, plus the discrete
 * dampers parallel to their springs; a component is the rail, a deck or a
 * beam, its M its elements' and, TTB_DECK_LUMPED, the ballast lumped on the
 * deck, which moves with it; sleepers and ballast masses are damped by
 * their dampers alone), f_g = -g M e_w its weight (e_w: 1 on
 * every vertical DOF), r the forces of the rest of the model on it: point
 * forces f at positions x on one of its lines, spread by the shape
 * functions, r += f N^(order)(x).
 *
 * Lines: positions x along which the model reads the substructure's
 * deflection w(x) (and its slope, curvature: order 1, 2) at a moving or
 * fixed point. A track's line 0 is its rail, lines 1 .. nbridge the bridge
 * decks; a beam's line 0 is the beam. Off a line's ends w = 0.
 *
 * Layout (all numbers, fixed when the model is generated: its DOF count and
 * patterns are then known): the rail runs over [x_a, x_b] in Hermite cubic
 * Euler-Bernoulli elements, rail_per_bay elements per sleeper bay, sleepers at
 * x_a + sleeper_offset + j l_s while inside [x_a, x_b] (one within 1e-9 l_s
 * of x_b is at x_b); each sleeper
 * is a point mass m_s on a rail pad (k_p, c_p) under the rail node there;
 * under each sleeper the ballast: a point mass m_b on the sleeper's ballast
 * spring (k_b, c_b), on the subgrade (k_f, c_f) to the ground, and tied to
 * its neighbours by the shear spring (k_w, c_w) (Zhai's ballast model; k_w =
 * 0 leaves them apart). Over a bridge deck [from, to] (supports at both ends
 * and at inner[]), the sleepers sit instead on the deck as its layout says:
 *   TTB_DECK_BED:    sleeper - (k_b, c_b) - ballast m_b - (k_d, c_d) - deck
 *   TTB_DECK_SPRING: sleeper - (k_b, c_b) - deck   (no ballast mass)
 *   TTB_DECK_LUMPED: sleeper - (k_b, c_b) - deck, the ballast mass m_b
 *                    lumped on the deck node under the sleeper
 * the deck itself Hermite elements (EI, mu per length, Rayleigh a, b) with a
 * node under every sleeper and at every support, pinned at its supports.
 * A sleeper is on a deck when its position lies in [from, to]; decks lie
 * in order along the line, apart, each carrying a sleeper at least. Shear
 * springs join neighbouring ballast masses on the same ground only (both
 * on the subgrade, or both on one deck's bed), never across a deck's end.
 * A spring or a mass on a held DOF (a sleeper over a support) rests on the
 * support. The rail's end pieces (before the first sleeper, after the
 * last) have ceil(length / (l_s / rail_per_bay)) equal elements: a piece
 * much shorter than l_s / rail_per_bay makes a short, stiff element (a
 * high natural frequency); choose sleeper_offset and x_b to avoid one.
 * Rail ends: free, pinned (w = 0) or fixed (w = theta = 0).
 * A beam: [x_a, x_b] over supports at x_a, inner[], x_b (pinned), elements
 * per span, EI, mu, Rayleigh a, b.
 *
 * TTB_SUB_TRACK2, a 3D track: two rails, right (s = +1) and left (s = -1)
 * at lateral offsets s b_r, each its own line with the nodes of the track
 * above (both alike), on sleepers rigid in roll: sleeper j has a vertical
 * displacement w_s (mass m_s, the whole sleeper's) and a roll phi_s
 * (inertia I_s; the sleeper's w at lateral offset y is w_s + y phi_s,
 * y > 0 to the right), rail s's pad (k_p, c_p, per rail seat) joining its node
 * to the sleeper's point w_s + s b_r phi_s. Under each sleeper end s the
 * track's ballast per side: the ballast spring (k_b, c_b) from the point
 * w_s + s b_b phi_s to that side's ballast mass m_b, on the subgrade
 * (k_f, c_f), shear springs (k_w, c_w) to the neighbours on the same side.
 * A bridge j (from 0, at most TTB_SUB_MAX_BRIDGES / 2) has two deck lines,
 * one under each rail, each with its own props: deck[2 j] the right line's,
 * deck[2 j + 1] the left's (EI, mu, a, b of the line; k_d, c_d per sleeper
 * end); each sleeper end sits on its side's deck line as the layout says
 * (BED, SPRING, LUMPED above, per side). Every property but I_s is per rail or
 * per sleeper end as in the 2D track: a 3D track loaded alike on both
 * rails is two 2D tracks, each with m_s / 2 (the roll stays 0).
 *
 * DOF order: the rail's (w, theta) node by node, then sleepers, ballast, then
 * each deck's (w, theta) node by node (a beam: its nodes only). Held DOFs
 * (pinned or fixed) are not unknowns. Nodes are numbered from 0 along their
 * line (held ones too), sleepers from 0 along the track, a ballast mass as
 * the sleeper above it, decks from 1: "rail_w_<node>", "rail_theta_<node>",
 * "sleeper_<j>", "ballast_<j>", "deck<k>_w_<node>", "deck<k>_theta_<node>",
 * "beam_w_<node>", "beam_theta_<node>".
 * TTB_SUB_TRACK2: the right rail's nodes, the left's, each sleeper's (w_s,
 * phi_s), the ballast masses sleeper by sleeper (right, left), each deck's
 * right line then left line; "rail_r_w_<node>", "rail_l_theta_<node>",
 * "sleeper_<j>", "sleeper_roll_<j>", "ballast_r_<j>", "ballast_l_<j>",
 * "deck<k>_r_w_<node>", "deck<k>_l_theta_<node>".
 *
 * Thread safety: a ttb_sub is read only after ttb_sub_new; every kernel may
 * run concurrently on one ttb_sub with different work arrays.
 */
#ifndef TTB_SUBSTRUCTURE_H
#define TTB_SUBSTRUCTURE_H

#include <stddef.h>

#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TTB_SUB_MAX_BRIDGES 8
#define TTB_SUB_MAX_INNER 16 /* inner supports of one deck or beam */
#define TTB_SUB_MAX_POINTS 1024 /* points a model reads on its substructures (the generator's
                                   limit: the point forces' Jacobian is points x state) */

typedef enum ttb_sub_kind {
  TTB_SUB_TRACK = 1,  /* one rail (a 2D track: one rail's share) */
  TTB_SUB_BEAM = 2,
  TTB_SUB_TRACK2 = 3  /* two rails on sleepers rigid in roll (a 3D track) */
} ttb_sub_kind;
typedef enum ttb_rail_end { TTB_END_FREE = 0, TTB_END_PINNED = 1, TTB_END_FIXED = 2 } ttb_rail_end;
typedef enum ttb_deck_layout {
  TTB_DECK_BED = 0,
  TTB_DECK_SPRING = 1,
  TTB_DECK_LUMPED = 2
} ttb_deck_layout;

typedef struct ttb_sub_deck {
  double from, to;                  /* deck ends [m], supports there */
  int ninner;                       /* inner supports (a continuous deck) */
  double inner[TTB_SUB_MAX_INNER];  /* their positions, increasing, inside (from, to) */
  ttb_deck_layout layout;
} ttb_sub_deck;

/* The layout: numbers only (generation time). */
typedef struct ttb_sub_spec {
  ttb_sub_kind kind;
  double x_a, x_b;        /* the line [m] */
  /* track */
  double l_s;             /* sleeper spacing [m] */
  double sleeper_offset;  /* first sleeper at x_a + sleeper_offset, 0 <= offset < l_s */
  int rail_per_bay;       /* rail elements per sleeper bay, >= 1 */
  ttb_rail_end ends;      /* both rail ends */
  int ndeck;              /* bridges under the track, 0 .. TTB_SUB_MAX_BRIDGES */
  ttb_sub_deck deck[TTB_SUB_MAX_BRIDGES];
  /* beam */
  int elements;           /* per span */
  int ninner;
  double inner[TTB_SUB_MAX_INNER];
  /* TTB_SUB_TRACK2 (the track's fields above apply too) */
  double b_r;             /* the rails at lateral offsets +b_r (right), -b_r (left) [m], > 0 */
  double b_b;             /* the ballast springs at +-b_b [m], > 0 (the model language's
                             default: b_r) */
} ttb_sub_spec;

/* The properties: parameter values, per parameter set (run time). */
typedef struct ttb_sub_deck_props {
  double EI, mu;          /* [N m^2], [kg/m] */
  double a, b;            /* Rayleigh: C = a M + b K of the deck [1/s], [s] */
  double k_d, c_d;        /* ballast to deck (TTB_DECK_BED), per sleeper [N/m], [N s/m] */
} ttb_sub_deck_props;

typedef struct ttb_sub_props {
  double g;               /* gravity [m/s^2] (0: no weight) */
  /* track: rail per length, the rest per sleeper (per rail seat) */
  double EI, mu;          /* rail; a beam: the beam */
  double a, b;            /* Rayleigh of the rail (a beam: of the beam) */
  double k_p, c_p;        /* rail pad */
  double m_s;             /* sleeper */
  double k_b, c_b;        /* sleeper to ballast (to the deck: SPRING, LUMPED) */
  double m_b;             /* ballast */
  double k_f, c_f;        /* ballast to subgrade */
  double k_w, c_w;        /* ballast shear between neighbours */
  ttb_sub_deck_props deck[TTB_SUB_MAX_BRIDGES]; /* TRACK2: [2 j] right, [2 j + 1] left line */
  double I_s;             /* TTB_SUB_TRACK2: the sleeper's roll inertia [kg m^2] */
} ttb_sub_props;

typedef struct ttb_sub ttb_sub;

/* The layout of s: nodes, DOFs, the pattern of K and C. TTB_EINVAL naming
   the item for a layout that is not one (ends not increasing, a deck outside
   the line or overlapping another, no sleeper, a number not finite, elements
   shorter than 1e-8 of the positions' magnitude, over 2 000 000 DOFs, ...);
   TTB_ENOMEM. */
ttb_sub *ttb_sub_new(const ttb_sub_spec *s, ttb_error *err);
void ttb_sub_free(ttb_sub *sub);

int ttb_sub_ndof(const ttb_sub *sub);
int ttb_sub_nlines(const ttb_sub *sub);
/* The pattern of K and C, n x n, rows ascending in each column, the diagonal
   always present; symmetric, as K and C are (entries (i, j) and (j, i)
   equal to the bit). */
const ttb_sparsity *ttb_sub_pattern(const ttb_sub *sub);
/* Name of DOF i ("rail_w_12", "rail_theta_12", "sleeper_3", "ballast_3",
   "deck1_w_4", ...) into buf. */
const char *ttb_sub_dof_name(const ttb_sub *sub, int i, char *buf, size_t size);
/* Its unit: "m" or "rad". */
const char *ttb_sub_dof_unit(const ttb_sub *sub, int i);
/* 1 for a vertical displacement (weight acts on it), 0 for a rotation. */
int ttb_sub_dof_vertical(const ttb_sub *sub, int i);
/* Line l's ends [m], 0 <= l < ttb_sub_nlines. */
void ttb_sub_line_range(const ttb_sub *sub, int l, double *from, double *to);
/* The DOFs of line l (its w and theta unknowns, ascending) into dofs (NULL:
   only counted); returns how many. */
int ttb_sub_line_dofs(const ttb_sub *sub, int l, int *dofs);

/* Doubles of assembled values (ttb_sub_assemble) in the work array:
   [ Minv (n) | K (nnz) | C (nnz) | f_g (n) | Minv K (nnz) | Minv C (nnz) ]. */
long ttb_sub_nwork(const ttb_sub *sub);
typedef enum ttb_sub_block {
  TTB_SUB_MINV, TTB_SUB_K, TTB_SUB_C, TTB_SUB_FG, TTB_SUB_MINVK, TTB_SUB_MINVC
} ttb_sub_block;
long ttb_sub_w_offset(const ttb_sub *sub, ttb_sub_block b);

/* Fills w (ttb_sub_nwork doubles) from pr; allocates nothing. Returns 1 + i
   for the first DOF i whose mass is not positive (a negative or zero mass
   or inertia), 0 otherwise; -1 for a property that is not finite or a
   stiffness, damping or added mass (m_b lumped on decks, no ballast DOF
   being there) that is negative (ttb_sub_check names it). Only the
   properties the layout uses are read: a beam's g, EI, mu, a, b; a track's
   rail and sleeper fields and its ndeck decks'. */
int ttb_sub_assemble(const ttb_sub *sub, const ttb_sub_props *pr, double *w);
/* TTB_EINVAL naming the property of pr that ttb_sub_assemble refuses, or
   a mass (mu, m_s, m_b where ballast DOFs exist, a deck's mu) that is not
   positive; TTB_OK when it assembles. */
int ttb_sub_check(const ttb_sub *sub, const ttb_sub_props *pr, ttb_error *err);

/* The element of line l under x: up to 4 DOF indices (-1 for a held DOF)
   and the values of the order-th derivative of their shape functions at x;
   returns the number of DOFs (4), 0 off the line (or for a line or order
   outside 0 .. 2 it does not have). Binary search over the line's nodes;
   x at a node takes the element to its right (the last node: the last
   element), where the curvature of neighbouring elements may differ. */
int ttb_sub_shape(const ttb_sub *sub, int l, int order, double x, int dof[4], double N[4]);
/* sum_i N_i^(order)(x) u[dof_i]: the line's deflection (order 0), slope
   (1) or curvature (2) at x for the DOF values u (displacements, their
   velocities or accelerations); 0 off the line. */
double ttb_sub_field(const ttb_sub *sub, int l, int order, double x, const double *u);
/* r[dof_i] += f N_i^(order)(x): a point force (order 0) or moment (1). */
void ttb_sub_spread(const ttb_sub *sub, int l, int order, double x, double f, double *r);

/* udd = Minv (r + f_g - K u - C ud) (r may be NULL: no forces), in one pass
   over the pattern; udd must not overlap u, ud or r. */
void ttb_sub_accel(const ttb_sub *sub, const double *w, const double *u, const double *ud,
                   const double *r, double *udd);
/* g = K u - f_g - r: the static residual (r may be NULL); g must not
   overlap u or r. */
void ttb_sub_static(const ttb_sub *sub, const double *w, const double *u, const double *r,
                    double *g);

#ifdef __cplusplus
}
#endif
#endif
