// symbols.h: which of a model's symbols an expression holds, in one pass.
//
// Asking e.has(s) for every coordinate s walks e once per coordinate, so a
// model of n coordinates pays n walks per expression and n^2 over the model.
// The table walks e once (each shared subtree once) and names every symbol of
// the model in it. Derivatives are then taken only by the symbols an
// expression holds: generation stays linear in the model.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <vector>

namespace ttb {

// Field: the value of a substructure's field at a point (model.h FieldPoint).
enum class SymKind { Param = 0, Time = 1, Q = 2, Qd = 3, Qdd = 4, Field = 5 };

struct SymRef {
  SymKind kind;
  int index;  // parameter or coordinate index (0 for time)
  bool operator<(const SymRef &o) const {
    return kind != o.kind ? kind < o.kind : index < o.index;
  }
  bool operator==(const SymRef &o) const { return kind == o.kind && index == o.index; }
};

class SymbolTable {
 public:
  void add(const GiNaC::ex &symbol, SymKind kind, int index);
  // Every symbol of the table that e holds, each once, ordered by kind and index.
  std::vector<SymRef> in(const GiNaC::ex &e) const;
  // The indices of the symbols of one kind that e holds, ascending.
  std::vector<int> in(const GiNaC::ex &e, SymKind kind) const;
  // Whether e holds a symbol of one of the kinds.
  bool holds(const GiNaC::ex &e, std::initializer_list<SymKind> kinds) const;

 private:
  std::map<GiNaC::ex, SymRef, GiNaC::ex_is_less> table_;
};

// The size of an expression: its nodes written out as a tree (a shared
// subexpression counted at every use, as GiNaC's differentiation, substitution
// and evaluation walk it) and its distinct nodes (the graph), in one walk of
// the graph. A subexpression reused within itself (e = f(e) + e, repeated)
// makes the tree exponentially larger than the graph.
struct ExpressionSize {
  double tree;   // may exceed any integer type
  size_t graph;
};
ExpressionSize expression_size(const GiNaC::ex &e);

// The terms of a sum (e itself when it is not one, none when it is zero).
GiNaC::exvector terms_of(const GiNaC::ex &e);

// The sum of terms, built once (adding them one by one to a growing sum
// copies it every time).
GiNaC::ex sum_of(const GiNaC::exvector &terms);

}  // namespace ttb
