// dag.h: stage 3, the optimiser's expression graph.
//
// GiNaC expressions are translated into one hash-consed graph shared by every
// emitted function, so a subexpression that occurs twice anywhere is one node.
// Each node has a level, the latest thing it depends on: a constant, the
// parameters, the time, or the state. Sums and products are regrouped by
// level (parameter factors first, then time, then state), so that parameter-
// only parts become nodes of their own, hoisted into the per-parameter-set
// precompute, and time-only parts (mode shapes at moving points) are computed
// once per call. Integer powers become products by repeated squaring, and
// sin/cos of integer multiples of one angle come from a recurrence.
#pragma once
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace ttb {

enum class Level { Constant = 0, Param = 1, Time = 2, State = 3 };

enum class Op {
  Const,  // value
  Param,  // p[index]
  Time,   // t
  State,  // x[index]
  Accel,  // q''[index]
  Add, Mul, Div, Neg, Sqrt, Pow,
  Call,   // fn(args)
  Span,   // args: x, a, b
  Input   // input index, derivative order value, at args[0]; never below time level
};

struct Node {
  Op op;
  std::vector<int> args;
  double value = 0;
  int index = 0;
  std::string fn;
  Level level = Level::Constant;
  // A hash of the node's structure, not of its id or of GiNaC's term order
  // (which follows memory addresses): sums and products sort their terms by
  // it, so the emitted code is the same, byte for byte, at every run.
  unsigned long long shape = 0;
};

class Dag {
 public:
  // Leaves for the symbols: parameters, time, states x = [q, q'], and q''.
  void bind(const GiNaC::ex &symbol, Op op, int index);
  int from(const GiNaC::ex &e);  // translate (memoised)
  int constant(double v);
  int make(Op op, std::vector<int> args, const std::string &fn = "");
  const Node &operator[](int id) const { return nodes_[id]; }
  size_t size() const { return nodes_.size(); }
  bool is_zero(int id) const { return nodes_[id].op == Op::Const && nodes_[id].value == 0; }

 private:
  int leaf(Op op, int index, double value, Level level);
  int intern(Node n);
  int from_add(const GiNaC::ex &e);
  int from_mul(const GiNaC::ex &e);
  int from_power(const GiNaC::ex &base, const GiNaC::ex &exponent);
  int integer_power(int base, long n);
  int multiple_angle(const GiNaC::ex &e);
  int group_by_level(Op op, const std::vector<int> &items);
  void sort_by_shape(std::vector<int> &ids) const;

  using Key = std::tuple<int, std::vector<int>, double, int, std::string>;
  std::vector<Node> nodes_;
  std::map<Key, int> interned_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_;
  std::map<GiNaC::ex, std::pair<Op, int>, GiNaC::ex_is_less> symbols_;
};

}  // namespace ttb
