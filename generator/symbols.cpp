#include "symbols.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace ttb {
using namespace GiNaC;

void SymbolTable::add(const ex &symbol, SymKind kind, int index) {
  table_[symbol] = {kind, index};
}

std::vector<SymRef> SymbolTable::in(const ex &e) const {
  std::vector<SymRef> out;
  // GiNaC shares subtrees: each is walked once. The terms of sums and products
  // are made afresh by op(), so every walked node is kept alive while its
  // address marks it as seen.
  std::unordered_set<const basic *> seen;
  exvector kept, todo{e};
  while (!todo.empty()) {
    ex x = todo.back();
    todo.pop_back();
    if (x.nops() == 0) {
      if (is_a<GiNaC::symbol>(x)) {
        auto it = table_.find(x);
        if (it != table_.end()) out.push_back(it->second);
      }
      continue;
    }
    if (!seen.insert(&ex_to<basic>(x)).second) continue;
    kept.push_back(x);
    for (size_t i = 0; i < x.nops(); ++i) todo.push_back(x.op(i));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> SymbolTable::in(const ex &e, SymKind kind) const {
  std::vector<int> out;
  for (const SymRef &r : in(e))
    if (r.kind == kind) out.push_back(r.index);
  return out;
}

bool SymbolTable::holds(const ex &e, std::initializer_list<SymKind> kinds) const {
  for (const SymRef &r : in(e))
    if (std::find(kinds.begin(), kinds.end(), r.kind) != kinds.end()) return true;
  return false;
}

ExpressionSize expression_size(const ex &e) {
  // Post-order over the graph; as in SymbolTable::in, every node walked is
  // kept alive, as op() makes some afresh and their addresses mark them.
  struct Frame {
    ex x;
    size_t next;
    double tree;
  };
  std::unordered_map<const basic *, double> tree;
  exvector kept;
  std::vector<Frame> stack{{e, 0, 1}};
  double root = 0;
  while (!stack.empty()) {
    Frame &f = stack.back();
    if (f.next < f.x.nops()) {
      ex child = f.x.op(f.next++);
      auto it = tree.find(&ex_to<basic>(child));
      if (it != tree.end()) f.tree += it->second;
      else stack.push_back({child, 0, 1});  // f is not used after this
      continue;
    }
    ex x = f.x;
    double t = f.tree;
    stack.pop_back();
    tree[&ex_to<basic>(x)] = t;
    kept.push_back(x);
    if (stack.empty()) root = t;
    else stack.back().tree += t;
  }
  return {root, tree.size()};
}

exvector terms_of(const ex &e) {
  if (is_a<add>(e)) return exvector(e.begin(), e.end());
  if (e.is_zero()) return {};
  return {e};
}

ex sum_of(const exvector &terms) {
  if (terms.empty()) return 0;
  if (terms.size() == 1) return terms[0];
  return dynallocate<add>(terms);
}

}  // namespace ttb
