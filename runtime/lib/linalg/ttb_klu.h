/*
 * ttb_klu.h: a square sparse matrix A (CSC, n x n) factorised by KLU
 * (SuiteSparse), P R^-1 A Q = L U with R the row scaling, P the row pivoting
 * and Q the fill-reducing column order (internal to the runtime). The
 * symbolic analysis (Q) is done once for the pattern; each factorisation
 * reuses the last one's pivot sequence (klu_refactor, no allocation) and
 * pivots afresh (klu_factor) only when a pivot of that sequence fails the
 * test below. A pivot U_kk fails when |U_kk| <= rtol max_i |A_ij| / R_i,
 * j = Q_k: column j of A then depends on the columns eliminated before it,
 * and A is singular there (KLU's own test is for exact zeros only). The
 * solve skips the factors' exact zeros (ttb_klu.c). Used by
 * the Newmark steppers (ttb_newmark.c) and the static solver (ttb_static.c).
 */
#ifndef TTB_KLU_H
#define TTB_KLU_H

typedef struct ttb_klu ttb_klu;

/* The analysis of the pattern colptr[n + 1], row[colptr[n]] (rows ascending
   in each column; kept by the caller while k lives) into *k: 0, TTB_ENOMEM
   or TTB_EINVAL (a pattern KLU refuses). */
int ttb_klu_analyze(ttb_klu **k, int n, const int *colptr, const int *row);

/* Factorises A with entries a[] in the pattern's order: 0, TTB_ENOMEM,
   TTB_EINVAL (KLU refuses it), or TTB_ESINGULAR with *singular_col the column
   of A without a usable pivot. */
int ttb_klu_factor(ttb_klu *k, const double *a, double rtol, int *singular_col);

/* b := A^-1 b with the last factorisation. */
void ttb_klu_solve(ttb_klu *k, double *b);

void ttb_klu_free(ttb_klu *k);

#endif
