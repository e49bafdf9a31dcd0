/*
 * ttb_modes.h: undamped natural frequencies and mode shapes of a model
 * linearised about a static state:
 *   K phi = omega^2 M phi,  K = dg/dq (static_residual), M = mass(t, q0),
 * the symmetric-definite generalised eigenproblem solved by LAPACK (dsygvd,
 * ttb_dense.h). Coordinates left out of `keep` are
 * held fixed (their rows and columns dropped): a subsystem's frequencies.
 */
#ifndef TTB_MODES_H
#define TTB_MODES_H
#include "ttb_model.h"
#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * keep[0..nkeep) are coordinate indices (NULL: all nq). On success omega2[0..n)
 * holds the eigenvalues in ascending order and, when shapes is not NULL,
 * shapes[n * i .. n * i + n) the i-th mode over the kept coordinates,
 * normalised to phi^T M phi = 1. A mass matrix that is not positive definite
 * names the coordinate.
 */
int ttb_modes(const ttb_model *m, const double *p, const double *w, double t, const double *q0,
              const int *keep, int nkeep, double *omega2, double *shapes, ttb_error *err);

/* omega^2 below -TTB_MODES_NEGATIVE_RTOL times the largest |omega^2| is a
   mode the stiffness does not restore (K indefinite: the state is unstable,
   the motion grows like exp(sqrt(-omega^2) t)); above it, rounding of a zero
   (a free rigid-body motion). */
#define TTB_MODES_NEGATIVE_RTOL 1e-9

/* The omega^2 of omega2[0..n) below which a mode is unstable (above), and
   how many are. */
double ttb_modes_unstable_below(int n, const double *omega2);
int ttb_modes_unstable(int n, const double *omega2);

/* Indices of the coordinates whose names match any of the comma-separated
   shell patterns (fnmatch); returns how many, or a negative status with err
   naming a pattern that matched nothing. idx has room for nq entries. */
int ttb_coords_matching(const ttb_model *m, const char *patterns, int *idx, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
