/*
 * ttb_fe_beam.h: the natural modes of a continuous Euler-Bernoulli beam over
 * several spans, by finite elements, for a bridge given by its modes
 * (ttb_bridge_modes.h, `ttb bridge-modes`).
 *
 * The beam runs from x = 0 over spans L_1 .. L_n (supports at 0, L_1,
 * L_1 + L_2, ...), bending stiffness EI and mass per length mu throughout.
 * Each span is cut into e elements of length l with Hermite cubic shapes
 * in (w, theta = w') at the nodes:
 *   K_e = EI/l^3 [12 6l -12 6l; 6l 4l^2 -6l 2l^2; -12 -6l 12 -6l; 6l 2l^2 -6l 4l^2],
 *   M_e = mu l/420 [156 22l 54 -13l; 22l 4l^2 13l -3l^2; 54 13l 156 -22l; -13l -3l^2 -22l 4l^2]
 * (the consistent mass). A support holds w (pinned), w and theta (fixed),
 * neither (free), or is elastic: k_v [N/m] on w and k_r [N m/rad] on theta
 * added to K. K phi = omega^2 M phi, banded (3 super-diagonals in the
 * unknowns' order), is solved by LAPACK's dsbgvx and inverse iteration
 * (ttb_band.h), in memory that grows with the unknowns.
 * The frequencies converge as l^4: omega_h / omega = 1 + (beta l)^4 / 1440
 * + ..., beta^4 = omega^2 mu / EI; with N elements to a half-wave of the
 * mode (beta l = pi / N) that is 6.8e-5 / N^4: 4e-7 at N = 20.
 */
#ifndef TTB_FE_BEAM_H
#define TTB_FE_BEAM_H

#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ttb_support_kind { TTB_PINNED, TTB_FIXED, TTB_FREE, TTB_ELASTIC } ttb_support_kind;

typedef struct ttb_support {
  ttb_support_kind kind;
  double k_v, k_r; /* TTB_ELASTIC: vertical [N/m] and rotational [N m/rad] stiffness */
} ttb_support;

typedef struct ttb_fe_beam {
  int nspan;
  const double *span;          /* nspan lengths [m] */
  const ttb_support *support;  /* nspan + 1 supports, from x = 0 */
  double EI, mu;               /* [N m^2], [kg/m] */
  int elements;                /* per span */
} ttb_fe_beam;

typedef struct ttb_fe_modes {
  int n;          /* modes kept */
  double *f;      /* n natural frequencies [Hz], ascending */
  double *m;      /* n modal masses [kg] of the shapes below */
  int ndof;       /* 2 per node: w at 2 i, theta at 2 i + 1, nodes from x = 0 */
  double *phi;    /* n x ndof: mode j's (w, theta) at every node, scaled so that
                     its largest |w| (at the nodes and 7 points within each
                     element) is 1 with that w positive */
  const ttb_fe_beam *beam; /* the beam (not copied: keep it while the modes are used) */
} ttb_fe_modes;

/* The n lowest modes of b. TTB_EINVAL naming the item for a span, EI or mu
   that is not positive and finite or beyond the bridges the method is for
   (spans 0.5 to 1000 m, EI 1e4 to 1e15 N m^2, mu 1 to 1e6 kg/m), elements
   outside 1 .. 1000, more than 50 000 unknowns (2 per node; the
   eigensolver's time grows with their square), n beyond the unknowns or
   shapes beyond 1 GB (n times the unknowns), an elastic support with a stiffness outside [0, 1e20], or
   supports that leave the beam free to move as a rigid body; TTB_ENOMEM. */
int ttb_fe_beam_modes(const ttb_fe_beam *b, int n, ttb_fe_modes *out, ttb_error *err);
void ttb_fe_modes_free(ttb_fe_modes *md);

/* Mode j's deflection at x (0 <= x <= the beam's length; 0 beyond), the
   Hermite interpolation of its nodal values. */
double ttb_fe_shape(const ttb_fe_modes *md, int j, double x);

/* The total length of b [m]. */
double ttb_fe_beam_length(const ttb_fe_beam *b);

#ifdef __cplusplus
}
#endif
#endif
