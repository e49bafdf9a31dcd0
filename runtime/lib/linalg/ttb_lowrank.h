/*
 * ttb_lowrank.h: a sparse matrix A that moves away from a factorised
 * reference A0 in a few rows and columns only, solved exactly without
 * refactorising (internal to the runtime).
 *
 * With R the rows and C the columns in which A - A0 has non-zero entries
 * (r and c of them), A = A0 + E_R D E_C^T, D = (A - A0)[R, C] (r x c), and
 * by Woodbury's identity
 *
 *     A^-1 b = y - W D Cap^-1 y[C],   y = A0^-1 b,  W = A0^-1 E_R (n x r),
 *     Cap = I_c + W[C, :] D (c x c, LU with partial pivoting).
 *
 * The columns of W are A0's solves of unit vectors, kept from update to
 * update by their row (a moving contact's rows change a few at a time,
 * a vehicle's stay), and computed again only for the rows new to R. A solve
 * is then one sparse solve with A0's factors, a dense c x c solve and an
 * n x r product. Newmark's Newton matrix on a finite-element track is
 * such a matrix: constant but for the vehicle's rows and columns and the
 * DOFs under the wheels (ttb_newmark.c).
 */
#ifndef TTB_LOWRANK_H
#define TTB_LOWRANK_H

#include "ttb_klu.h"

typedef struct ttb_lowrank ttb_lowrank;

/* For n x n matrices factorised by klu (analysed on their pattern), changes
   of at most max_rank rows and columns: 0 or TTB_ENOMEM. */
int ttb_lowrank_create(ttb_lowrank **lr, ttb_klu *klu, int n, int max_rank);

/* The bytes ttb_lowrank_create reserves for its kept unit solves (its
   3/2 max_rank columns of n), the bulk of its memory. */
double ttb_lowrank_kept_bytes(int n, int max_rank);

/* A0 = A = a (entries in klu's pattern's order), factorised: ttb_klu_factor's
   returns. */
int ttb_lowrank_reference(ttb_lowrank *lr, const double *a, double rtol, int *singular_col);

/* A = A0 + the nchange entries (row[k], col[k], delta[k]) (a place that
   repeats adds up) for the solves that follow: 0; 1 when they span more
   than max_rank rows or columns, when the capacitance matrix is singular
   (pivot test rtol) or before the first reference (A0 is then to be
   renewed, by ttb_lowrank_reference). The caller finds the change (the
   entries that differ from A0's, in ttb_newmark.c those of the system's
   Jacobian that differ from the reference's). */
int ttb_lowrank_update(ttb_lowrank *lr, int nchange, const int *row, const int *col,
                       const double *delta, double rtol);

/* b := A^-1 b with the last update's A. */
void ttb_lowrank_solve(ttb_lowrank *lr, double *b);

/* The rank of the last update's change (its rows, columns) and the unit
   solves done for W so far. */
void ttb_lowrank_stats(const ttb_lowrank *lr, int *rows, int *cols, long *unit_solves);

void ttb_lowrank_free(ttb_lowrank *lr);

#endif
