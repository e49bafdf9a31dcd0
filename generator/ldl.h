// ldl.h: straight-line C for a sparse LDL^T factorisation of a symmetric
// positive definite matrix whose pattern is known at generation time.
//
//   A = L D L^T, L unit lower triangular with the fill of the pattern,
//   d_j = a_jj - sum_{k<j} l_jk^2 d_k,  l_ij = (a_ij - sum_{k<j} l_ik l_jk d_k) / d_j.
// A pivot d_j <= 1e-12 |a_jj| (or NaN) means "not positive definite at j".
// A diagonal matrix costs n divisions to factor and n products to solve.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace ttb {

class SparseLDL {
 public:
  // lower[i][j] (i >= j): whether a_ij may be non-zero. Diagonal always is.
  explicit SparseLDL(const std::vector<std::vector<bool>> &lower);
  int n() const { return n_; }
  // Storage: nl() values of L, then n() of d, then n() of 1/d.
  int size() const { return int(entries_.size()) + 2 * n_; }
  // Factor code: a(i, j) is the C text of a_ij (i >= j, in the pattern),
  // store(k) the C lvalue of storage slot k, fail(j) the statement on failure.
  std::string factor(const std::function<std::string(int, int)> &a,
                     const std::function<std::string(int)> &store,
                     const std::function<std::string(int)> &fail) const;
  // Solve A y = b in place; b(i) is the C lvalue of b_i.
  std::string solve(const std::function<std::string(int)> &stored,
                    const std::function<std::string(int)> &b) const;
  long factor_operations() const;
  long solve_operations() const;
  bool diagonal() const { return entries_.empty(); }
  int dinv_index(int i) const { return int(entries_.size()) + n_ + i; }  // storage slot of 1/d_i

 private:
  int n_;
  std::vector<std::pair<int, int>> entries_;  // (i, j), i > j, column by column
  std::vector<std::vector<int>> index_;       // (i, j) -> entry, or -1
};

}  // namespace ttb
