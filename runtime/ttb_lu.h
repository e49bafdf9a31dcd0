/*
 * ttb_lu.h: dense LU factorisation with partial pivoting (column-major),
 * for the small systems of the static solver.
 */
#ifndef TTB_LU_H
#define TTB_LU_H
#include "ttb_model.h"

/* Factorises the n x n column-major a in place into P a = L U, row swaps in
   piv. Column k is singular when its best pivot is <= rtol * scale[k] (scale:
   e.g. the largest |entry| of column k before factorisation); returns the first
   such k, or -1 when a is regular. */
int ttb_lu_factor(int n, double *a, int *piv, const double *scale, double rtol);

/* Solves a x = b in place of b with the factors from ttb_lu_factor. */
void ttb_lu_solve(int n, const double *lu, const int *piv, double *b);

/* a (nrow x ncol, column-major) = the CSC matrix (sp, v); colmax[j] = max |a_ij|,
   the column scale ttb_lu_factor takes. */
void ttb_csc_to_dense(const ttb_sparsity *sp, const double *v, double *a, double *colmax);

#endif
