#include "dag.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "errors.h"
#include "functions.h"
#include "ttb_hash.h"

namespace ttb {
using namespace GiNaC;

namespace {

// Whether e holds a symbol, or an input: a table bound at run time, not a
// constant even at a constant position (evalf would read no table: 0).
bool has_symbol(const ex &e) {
  if (is_a<symbol>(e) || is_ex_the_function(e, input)) return true;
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

// A bound on the rounding a constant carries: its numbers are what a model
// file wrote as doubles (each known to eps of itself), and the functions and
// operations pass that on, |f'(x)| dx at first order:
//   r(number) = eps |v|,  r(a + b) = r(a) + r(b),  r(a b) = |b| r(a) + |a| r(b),
//   r(a^k) = |k a^(k-1)| r(a) (k a number),  r(sin x) = r(cos x) = r(x),
//   r(f(x)) = |f(x)| (1 + r(x)) for the other functions (no cancellation there).
// A constant within a few times its rounding of zero is zero: an integral that
// vanishes analytically (a mode's integral over the whole line, sin(k pi))
// but was computed from lengths that are not exactly each other's sums
// becomes a 1e-17 coefficient otherwise, and code.
double rounding_of(const ex &e) {
  const double eps = 2.220446049250313e-16;
  if (is_a<numeric>(e)) return eps * std::fabs(to_double(e));
  if (is_a<constant>(e)) return eps * std::fabs(to_double(e));  // pi
  if (is_a<add>(e)) {
    double r = 0;
    for (size_t i = 0; i < e.nops(); ++i) r += rounding_of(e.op(i));
    return r;
  }
  if (is_a<mul>(e)) {
    double r = 0;
    for (size_t i = 0; i < e.nops(); ++i) {
      double others = 1;
      for (size_t j = 0; j < e.nops(); ++j)
        if (j != i) others *= std::fabs(to_double(e.op(j)));
      r += others * rounding_of(e.op(i));
    }
    return r;
  }
  if (is_a<power>(e) && is_a<numeric>(e.op(1))) {
    double a = to_double(e.op(0)), k = to_double(e.op(1));
    return std::fabs(k * std::pow(a, k - 1)) * rounding_of(e.op(0)) + eps * std::fabs(to_double(e));
  }
  if ((is_ex_the_function(e, sin) || is_ex_the_function(e, cos)) && e.nops() == 1)
    return rounding_of(e.op(0)) + eps;
  return std::fabs(to_double(e)) * (1 + eps) + eps;  // no claim of cancellation
}

// The value of a constant, zero when it is within its rounding of zero.
double constant_value(const ex &e) {
  double v = to_double(e);
  if (v != 0 && std::fabs(v) <= 8 * rounding_of(e)) return 0;
  return v;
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
  if (n.op == Op::Add || n.op == Op::Mul) sort_canonical(n.args);
  unsigned long long h = ttb_hash_u64(TTB_HASH_START, (unsigned long long)n.op);
  unsigned long long bits;
  std::memcpy(&bits, &n.value, sizeof bits);
  h = ttb_hash_u64(h, bits);
  for (char c : n.fn) h = ttb_hash_u64(h, (unsigned char)c);
  bool leaf_index = n.op == Op::Param || n.op == Op::State || n.op == Op::Accel;
  unsigned long long form = leaf_index ? h : ttb_hash_u64(h, (unsigned long long)n.index);
  h = ttb_hash_u64(h, (unsigned long long)n.index);
  for (int a : n.args) {
    n.level = std::max(n.level, nodes_[a].level);
    h = ttb_hash_u64(h, nodes_[a].shape);
    form = ttb_hash_u64(form, nodes_[a].form);
  }
  n.shape = h;
  // a value of the parameters alone is read from w like any other: in the
  // form it is one opaque value, whatever parameters and constants it holds
  bool in_w = n.level == Level::Param && !n.args.empty();
  n.form = in_w ? ttb_hash_u64(TTB_HASH_START, 'w') : form;
  n.lead = leaf_index ? ((long long)n.op << 32) + n.index : -1;
  for (size_t k = 0; k < n.args.size() && n.lead < 0 && !in_w; ++k) n.lead = nodes_[n.args[k]].lead;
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

// Signs are pulled out of products, quotients and odd functions, and a sum
// is written with its first term (in canonical order) positive, so that a + b
// and -a - b are one node up to a Neg, whichever form GiNaC chose.
int Dag::make(Op op, std::vector<int> args, const std::string &fn) {
  auto negated = [&](int id, int &inner) {
    if (nodes_[id].op == Op::Neg) {
      inner = nodes_[id].args[0];
      return true;
    }
    if (nodes_[id].op == Op::Const && nodes_[id].value < 0) {
      inner = constant(-nodes_[id].value);
      return true;
    }
    inner = id;
    return false;
  };
  bool negative = false;
  int inner;
  switch (op) {
    case Op::Neg:
      if (negated(args[0], inner)) return inner;
      if (nodes_[args[0]].op == Op::Const) return constant(-nodes_[args[0]].value);
      break;
    case Op::Mul:
    case Op::Div:
      for (int &a : args) {
        negative ^= negated(a, inner);
        a = inner;
      }
      break;
    case Op::Add: {
      std::vector<int> bare(args.size());
      std::vector<bool> neg(args.size());
      for (size_t i = 0; i < args.size(); ++i) neg[i] = negated(args[i], bare[i]);
      size_t first = 0;
      for (size_t i = 1; i < args.size(); ++i)
        if (before(bare[i], bare[first])) first = i;
      if (neg[first]) {
        negative = true;
        for (size_t i = 0; i < args.size(); ++i) args[i] = neg[i] ? bare[i] : make(Op::Neg, {bare[i]});
      }
      break;
    }
    case Op::Call:
      if (negated(args[0], inner)) {
        args[0] = inner;
        negative = odd_function(fn);
        if (!negative && !even_function(fn)) args[0] = make(Op::Neg, {inner});
      }
      break;
    default:
      break;
  }
  if (negative) return make(Op::Neg, {make(op, args, fn)});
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
    id = constant(constant_value(e));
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
  } else if (is_ex_the_function(e, input)) {
    Node n;
    n.op = Op::Input;
    n.index = ex_to<numeric>(e.op(0)).to_int();
    n.value = ex_to<numeric>(e.op(1)).to_int();
    n.args = {from(e.op(2))};
    n.level = Level::Time;  // tables are bound after the precompute
    id = intern(n);
  } else if (is_ex_the_function(e, positive_power)) {
    id = make(Op::PositivePower, {from(e.op(0)), from(e.op(1))});
  } else if (is_ex_the_function(e, span)) {
    id = make(Op::Span, {from(e.op(0)), from(e.op(1)), from(e.op(2))});
  } else if (int m = multiple_angle(e); m >= 0) {
    id = m;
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

bool Dag::before(int a, int b) const {
  const Node &na = nodes_[a], &nb = nodes_[b];
  if (na.form != nb.form) return na.form < nb.form;
  if (na.lead != nb.lead) return na.lead < nb.lead;
  return na.shape < nb.shape;
}

void Dag::sort_canonical(std::vector<int> &ids) const {
  std::sort(ids.begin(), ids.end(), [&](int a, int b) { return before(a, b); });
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
  std::vector<int> terms;  // group_by_level keeps their order: sort them first
  ex sum = 0;  // constant terms, added exactly: in doubles the result would follow GiNaC's order
  for (size_t i = 0; i < e.nops(); ++i) {
    if (!has_symbol(e.op(i))) sum += e.op(i);
    else if (int t = from(e.op(i)); !is_zero(t)) terms.push_back(t);
  }
  if (!sum.is_zero() && constant_value(sum) != 0) terms.push_back(constant(constant_value(sum)));
  if (terms.empty()) return constant(0);
  sort_canonical(terms);
  return terms.size() == 1 ? terms[0] : group_by_level(Op::Add, terms);
}

// A product as numerator / denominator per level, the sign pulled out.
int Dag::from_mul(const ex &e) {
  std::vector<int> num, den;
  bool negative = false;
  ex constant_factors = 1;  // multiplied exactly, as the constant terms of a sum
  for (size_t i = 0; i < e.nops(); ++i) {
    const ex &f = e.op(i);
    if (!has_symbol(f)) {
      constant_factors *= f;
    } else if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer() &&
               ex_to<numeric>(f.op(1)).is_negative()) {
      den.push_back(integer_power(from(f.op(0)), -ex_to<numeric>(f.op(1)).to_long()));
    } else {
      num.push_back(from(f));
    }
  }
  double coeff = constant_value(constant_factors);
  if (coeff == 0) return constant(0);
  if (coeff < 0) {
    negative = true;
    coeff = -coeff;
  }
  if (coeff != 1) num.insert(num.begin(), constant(coeff));
  sort_canonical(num);
  sort_canonical(den);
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

// sin(n theta), cos(n theta) for an integer n >= 2 from sin theta and cos theta:
//   s_k = 2 cos(theta) s_(k-1) - s_(k-2),  c_k = 2 cos(theta) c_(k-1) - c_(k-2),
// so the n modes of a beam at a moving point cost two calls, not 2n.
// Returns -1 when e is not of that form.
int Dag::multiple_angle(const ex &e) {
  if (!is_ex_the_function(e, sin) && !is_ex_the_function(e, cos)) return -1;
  const ex &arg = e.op(0);
  if (!is_a<mul>(arg)) return -1;
  const ex &coeff = arg.op(arg.nops() - 1);
  if (!is_a<numeric>(coeff) || !ex_to<numeric>(coeff).is_integer()) return -1;
  long n = ex_to<numeric>(coeff).to_long();
  if (std::labs(n) < 2 || std::labs(n) > 64) return -1;
  bool is_sin = is_ex_the_function(e, sin);
  ex theta = arg / coeff;
  int s1 = make(Op::Call, {from(theta)}, "sin"), c1 = make(Op::Call, {from(theta)}, "cos");
  int two_c = make(Op::Mul, {constant(2), c1});
  int prev = is_sin ? constant(0) : constant(1), cur = is_sin ? s1 : c1;
  for (long k = 2; k <= std::labs(n); ++k) {
    int next = make(Op::Mul, {two_c, cur});
    if (!is_zero(prev)) next = make(Op::Add, {next, make(Op::Neg, {prev})});
    prev = cur;
    cur = next;
  }
  return (n < 0 && is_sin) ? make(Op::Neg, {cur}) : cur;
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
