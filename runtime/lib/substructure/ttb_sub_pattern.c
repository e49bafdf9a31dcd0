/*
 * ttb_sub_pattern.c: the one sparsity pattern of a substructure's K and C
 * (CSC, rows ascending in each column): entry (i, j) where DOFs i and j
 * share an element of a line or a link (a TRACK2's links join a sleeper's
 * roll too), and every diagonal entry.
 * The couplings are visited twice, once to count each column's entries and
 * once to list them; each column is then sorted and its repeats dropped.
 */
#include <stdlib.h>
#include <string.h>

#include "ttb_sub_data.h"

typedef struct collect {
  int *count; /* n + 1: entries of each column (pass 1), then the next free slot */
  int *row;   /* NULL in pass 1 */
} collect;

static void visit(collect *c, int i, int j) {
  if (i < 0 || j < 0) return;
  if (c->row) c->row[c->count[j]] = i;
  c->count[j]++;
}

/* Every coupled pair (i, j), both ways, and the diagonal. */
static void couplings(const ttb_sub *sub, collect *c) {
  int l, e, r, q, i;
  for (i = 0; i < sub->n; i++) visit(c, i, i);
  for (l = 0; l < sub->nlines; l++)
    for (e = 0; e + 1 < sub->line[l].nnode; e++) {
      int d[4];
      ttb_sub_element_dofs(&sub->line[l], e, d);
      for (r = 0; r < 4; r++)
        for (q = 0; q < 4; q++) visit(c, d[r], d[q]);
    }
  for (i = 0; i < sub->nlinks; i++) {
    const ttb_sub_link *k = &sub->link[i];
    const int d[4] = {k->i, k->j, k->ir, k->jr};
    for (r = 0; r < 4; r++)
      for (q = 0; q < 4; q++) visit(c, d[r], d[q]);
  }
}

static int ascending(const void *a, const void *b) {
  const int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

int ttb_sub_build_pattern(ttb_sub *sub, ttb_error *err) {
  const int n = sub->n;
  collect c = {NULL, NULL};
  int *start = NULL, j, p, begin, nnz = 0;
  c.count = calloc((size_t)n + 1, sizeof *c.count);
  start = malloc(sizeof *start * ((size_t)n + 1));
  if (!c.count || !start) goto nomem;
  couplings(sub, &c);
  for (start[0] = 0, j = 0; j < n; j++) start[j + 1] = start[j] + c.count[j];
  if (!(c.row = malloc(sizeof *c.row * ((size_t)start[n] + 1)))) goto nomem;
  memcpy(c.count, start, sizeof *start * (size_t)n);
  couplings(sub, &c);
  /* sort each column, drop repeats, close up in place (writing behind reading) */
  for (j = 0, begin = 0; j < n; j++) {
    const int end = start[j + 1];
    int *col = c.row + begin;
    qsort(col, (size_t)(end - begin), sizeof *col, ascending);
    start[j] = nnz;
    for (p = 0; p < end - begin; p++)
      if (p == 0 || col[p] != col[p - 1]) c.row[nnz++] = col[p];
    begin = end;
  }
  start[n] = nnz;
  sub->colind = start, sub->row = c.row;
  sub->pattern.nrow = sub->pattern.ncol = n;
  sub->pattern.colind = start, sub->pattern.row = c.row;
  free(c.count);
  return 0;
nomem:
  free(c.count);
  free(start);
  free(c.row);
  return ttb_fail(err, TTB_ENOMEM, "substructure: out of memory for the pattern of %d DOFs", n);
}

long ttb_sub_entry(const ttb_sub *sub, int i, int j) {
  int lo = sub->colind[j], hi = sub->colind[j + 1] - 1;
  while (lo <= hi) {
    const int mid = lo + (hi - lo) / 2, r = sub->row[mid];
    if (r == i) return mid;
    if (r < i) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}
