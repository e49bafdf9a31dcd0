/*
 * ttb_sub_data.h: what a ttb_sub holds (internal to the runtime; the
 * contract is ttb_substructure.h).
 *
 * A substructure is lines of Hermite elements (the rail and the decks, or
 * the beam), links (a spring k and a damper c between two DOFs, or one DOF
 * and the ground) and point masses on DOFs. Line l's element e joins its
 * nodes e and e + 1, x[e] < x[e + 1]; a DOF index -1 is held (0). The links
 * and point masses name the property they take (ttb_sub_link_kind,
 * ttb_sub_point_kind) and the deck whose properties apply (-1 none).
 * Everything is fixed by ttb_sub_new: the kernels only read it.
 */
#ifndef TTB_SUB_DATA_H
#define TTB_SUB_DATA_H

#include "ttb_substructure.h"

#define TTB_SUB_MAX_LINES (2 + 2 * TTB_SUB_MAX_BRIDGES) /* a TRACK2: two rails, two lines a deck */
#define TTB_SUB_MAX_DOF 2000000
#define TTB_SUB_SNAP 1e-9 /* positions nearer than TTB_SUB_SNAP l_s (a track) are one */

typedef struct ttb_sub_line {
  int nnode;
  double *x;     /* nnode positions, increasing */
  int *dof_w;    /* nnode: the DOF of w at each node, -1 held */
  int *dof_th;   /* nnode: the DOF of theta, -1 held */
  int props;     /* -1: the rail's (a beam's) EI, mu, a, b; k >= 0: deck k's */
} ttb_sub_line;

typedef enum ttb_sub_link_kind {
  TTB_LINK_PAD,      /* k_p, c_p: rail w - sleeper */
  TTB_LINK_BALLAST,  /* k_b, c_b: sleeper - ballast or deck w */
  TTB_LINK_SUBGRADE, /* k_f, c_f: ballast - ground */
  TTB_LINK_BED,      /* deck's k_d, c_d: ballast - deck w */
  TTB_LINK_SHEAR     /* k_w, c_w: ballast - ballast */
} ttb_sub_link_kind;

/* A link stretches by (u_i + ci u_ir) - (u_j + cj u_jr): ir, jr a sleeper's
   roll and ci, cj the lever arms of the ends (TTB_SUB_TRACK2), -1 and 0
   otherwise; it adds k v v^T to K (c v v^T to C), v = e_i + ci e_ir - e_j
   - cj e_jr. */
typedef struct ttb_sub_link {
  int i, j; /* the DOFs joined, -1 held or the ground */
  int kind; /* ttb_sub_link_kind */
  int deck; /* TTB_LINK_BED: its deck */
  int ir, jr;     /* the rolls at the ends, -1 none */
  double ci, cj;  /* their lever arms [m] */
} ttb_sub_link;

typedef enum ttb_sub_point_kind {
  TTB_POINT_SLEEPER, /* m_s */
  TTB_POINT_BALLAST, /* m_b on its own DOF */
  TTB_POINT_LUMPED,  /* m_b on deck w, in the deck's Rayleigh mass */
  TTB_POINT_ROLL     /* I_s on a sleeper's roll (TTB_SUB_TRACK2) */
} ttb_sub_point_kind;

typedef struct ttb_sub_point {
  int dof;  /* -1: on a held DOF (a support) */
  int kind; /* ttb_sub_point_kind */
  int deck; /* TTB_POINT_LUMPED: its deck */
} ttb_sub_point;

/* What DOF i is, for its name: */
typedef enum ttb_sub_dof_kind {
  TTB_DOF_W,       /* w at node index of line */
  TTB_DOF_THETA,   /* theta at node index of line */
  TTB_DOF_SLEEPER, /* sleeper index */
  TTB_DOF_BALLAST, /* the ballast under sleeper index (TRACK2: line 0 right, 1 left) */
  TTB_DOF_ROLL     /* a sleeper's roll (TTB_SUB_TRACK2) */
} ttb_sub_dof_kind;

struct ttb_sub {
  ttb_sub_kind kind;
  int n, nlines, nlinks, npoints;
  ttb_sub_line line[TTB_SUB_MAX_LINES];
  ttb_sub_link *link;
  ttb_sub_point *point;
  unsigned char *dof_kind; /* n: ttb_sub_dof_kind */
  unsigned char *dof_line; /* n: the line of a w or theta, a TRACK2 ballast's side */
  int *dof_index;          /* n: its node or sleeper */
  ttb_sparsity pattern;    /* of K and C */
  int *colind, *row;       /* the pattern's arrays */
};

/* The DOFs (w1, theta1, w2, theta2) of line ln's element e. */
static inline void ttb_sub_element_dofs(const ttb_sub_line *ln, int e, int d[4]) {
  d[0] = ln->dof_w[e], d[1] = ln->dof_th[e], d[2] = ln->dof_w[e + 1], d[3] = ln->dof_th[e + 1];
}

/* The pattern of K and C of sub from its lines and links (ttb_sub_pattern.c):
   sub->colind, sub->row and sub->pattern; TTB_ENOMEM. */
int ttb_sub_build_pattern(ttb_sub *sub, ttb_error *err);

/* The position of entry (i, j) in the pattern, -1 when not in it. */
long ttb_sub_entry(const ttb_sub *sub, int i, int j);

/* The spec checked (ttb_sub_spec.c): TTB_EINVAL naming the item. */
int ttb_sub_check_spec(const ttb_sub_spec *s, ttb_error *err);

/* TTB_EINVAL: n DOFs (or more) are beyond TTB_SUB_MAX_DOF. */
int ttb_sub_too_many(ttb_error *err, double n);

/* The sleepers of a track spec s: their number; their positions into p
   (NULL: count only), the last snapped to x_b when within rounding. */
int ttb_sub_sleepers(const ttb_sub_spec *s, double *p);
/* Whether position x lies on deck k of s (its ends within TTB_SUB_SNAP l_s). */
int ttb_sub_on_deck(const ttb_sub_spec *s, int k, double x);
/* The rail elements of an end piece of length len (<= 0: none). */
int ttb_sub_piece(const ttb_sub_spec *s, double len);

#endif
