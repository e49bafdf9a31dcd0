#include "dag.h"

#include <algorithm>

#include "errors.h"
#include "functions.h"

namespace ttb {
using namespace GiNaC;

namespace {

bool has_symbol(const ex &e) {
  if (is_a<symbol>(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

double to_double(const ex &e) {
  ex v = e.evalf();
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
    throw Error("the constant " + to_text(e) + " is not a real number");
  return ex_to<numeric>(v).to_double();
}

Level leaf_level(Op op) {
  switch (op) {
    case Op::Const: return Level::Constant;
    case Op::Param: return Level::Param;
    case Op::Time: return Level::Time;
    default: return Level::State;
  }
}

}  // namespace

void Dag::bind(const ex &symbol, Op op, int index) { symbols_[symbol] = {op, index}; }

int Dag::intern(Node n) {
  for (int a : n.args) n.level = std::max(n.level, nodes_[a].level);
  Key key{int(n.op), n.args, n.value, n.index, n.fn};
  auto it = interned_.find(key);
  if (it != interned_.end()) return it->second;
  nodes_.push_back(n);
  interned_[key] = int(nodes_.size()) - 1;
  return int(nodes_.size()) - 1;
}

int Dag::leaf(Op op, int index, double value, Level level) {
  Node n;
  n.op = op;
  n.index = index;
  n.value = value;
  n.level = level;
  return intern(n);
}

int Dag::constant(double v) { return leaf(Op::Const, 0, v == 0 ? 0.0 : v, Level::Constant); }

int Dag::make(Op op, std::vector<int> args, const std::string &fn) {
  Node n;
  n.op = op;
  n.args = std::move(args);
  n.fn = fn;
  return intern(n);
}

int Dag::from(const ex &e) {
  auto it = memo_.find(e);
  if (it != memo_.end()) return it->second;
  int id;
  if (!has_symbol(e)) {
    id = constant(to_double(e));
  } else if (is_a<symbol>(e)) {
    auto s = symbols_.find(e);
    if (s == symbols_.end()) throw Error("internal: unbound symbol " + to_text(e));
    id = leaf(s->second.first, s->second.second, 0, leaf_level(s->second.first));
  } else if (is_a<add>(e)) {
    id = from_add(e);
  } else if (is_a<mul>(e)) {
    id = from_mul(e);
  } else if (is_a<power>(e)) {
    id = from_power(e.op(0), e.op(1));
  } else if (is_ex_the_function(e, span)) {
    id = make(Op::Span, {from(e.op(0)), from(e.op(1)), from(e.op(2))});
  } else if (is_a<function>(e)) {
    std::string name = ex_to<function>(e).get_name();
    static const char *const known[] = {"sin", "cos", "tan", "exp", "log",
                                        "sinh", "cosh", "atan", "abs"};
    if (std::find(std::begin(known), std::end(known), name) == std::end(known))
      throw Error("the function " + name + " has no C counterpart");
    std::vector<int> args;
    for (size_t i = 0; i < e.nops(); ++i) args.push_back(from(e.op(i)));
    id = make(Op::Call, args, name == "abs" ? "fabs" : name);
  } else {
    throw Error("cannot emit the expression " + to_text(e));
  }
  memo_[e] = id;
  return id;
}

// Items of one sum or product, nested so that each level's items form a node:
// op(op(op(constants and parameters), time items), state items).
int Dag::group_by_level(Op op, const std::vector<int> &items) {
  int acc = -1;
  for (Level lv : {Level::Param, Level::Time, Level::State}) {
    std::vector<int> group;
    if (acc >= 0) group.push_back(acc);
    for (int i : items) {
      Level li = std::max(nodes_[i].level, Level::Param);
      if (li == lv) group.push_back(i);
    }
    if (group.size() == 1) acc = group[0];
    if (group.size() > 1) acc = make(op, group);
  }
  return acc;
}

int Dag::from_add(const ex &e) {
  std::vector<int> terms;
  double sum = 0;
  for (size_t i = 0; i < e.nops(); ++i) {
    int t = from(e.op(i));
    if (nodes_[t].op == Op::Const) sum += nodes_[t].value;
    else terms.push_back(t);
  }
  if (sum != 0) terms.push_back(constant(sum));
  return terms.size() == 1 ? terms[0] : group_by_level(Op::Add, terms);
}

// A product as numerator / denominator per level, the sign pulled out.
int Dag::from_mul(const ex &e) {
  std::vector<int> num, den;
  bool negative = false;
  double coeff = 1;  // constant factors, folded
  for (size_t i = 0; i < e.nops(); ++i) {
    const ex &f = e.op(i);
    if (!has_symbol(f)) {
      coeff *= to_double(f);
    } else if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer() &&
               ex_to<numeric>(f.op(1)).is_negative()) {
      den.push_back(integer_power(from(f.op(0)), -ex_to<numeric>(f.op(1)).to_long()));
    } else {
      num.push_back(from(f));
    }
  }
  if (coeff < 0) {
    negative = true;
    coeff = -coeff;
  }
  if (coeff != 1) num.insert(num.begin(), constant(coeff));
  int acc = -1;
  for (Level lv : {Level::Param, Level::Time, Level::State}) {
    std::vector<int> n, d;
    for (int i : num)
      if (std::max(nodes_[i].level, Level::Param) == lv) n.push_back(i);
    for (int i : den)
      if (std::max(nodes_[i].level, Level::Param) == lv) d.push_back(i);
    if (n.empty() && d.empty()) continue;
    if (acc >= 0) n.insert(n.begin(), acc);
    int top = n.empty() ? constant(1) : n.size() == 1 ? n[0] : make(Op::Mul, n);
    acc = d.empty() ? top : make(Op::Div, {top, d.size() == 1 ? d[0] : make(Op::Mul, d)});
  }
  return negative ? make(Op::Neg, {acc}) : acc;
}

int Dag::integer_power(int base, long n) {
  if (n == 1) return base;
  int half = integer_power(base, n / 2);
  int sq = make(Op::Mul, {half, half});
  return n % 2 ? make(Op::Mul, {sq, base}) : sq;
}

int Dag::from_power(const ex &base, const ex &exponent) {
  int b = from(base);
  if (is_a<numeric>(exponent)) {
    const numeric &n = ex_to<numeric>(exponent);
    if (n.is_integer() && n.is_positive()) return integer_power(b, n.to_long());
    if (n.is_integer()) return make(Op::Div, {constant(1), integer_power(b, -n.to_long())});
    if (n == numeric(1, 2)) return make(Op::Sqrt, {b});
    if (n == numeric(-1, 2)) return make(Op::Div, {constant(1), make(Op::Sqrt, {b})});
  }
  return make(Op::Pow, {b, from(exponent)});
}

}  // namespace ttb
