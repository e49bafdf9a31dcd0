#include "cwriter.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace ttb {

std::string c_number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    char whole[40];
    std::snprintf(whole, sizeof whole, "%.1f", v);
    return whole;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  for (int prec = 1; prec < 17; ++prec) {
    char shorter[40];
    std::snprintf(shorter, sizeof shorter, "%.*g", prec, v);
    if (std::strtod(shorter, nullptr) == v) {
      std::strcpy(buf, shorter);
      break;
    }
  }
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

int WorkSlots::slot(int node) {
  auto it = slots_.find(node);
  if (it != slots_.end()) return it->second;
  int s = end();
  slots_[node] = s;
  order_.push_back(node);
  return s;
}

FunctionWriter::FunctionWriter(const Dag &dag, WorkSlots &work,
                               std::function<std::string(const Node &)> leaf, bool hoist)
    : dag_(dag), work_(work), leaf_(std::move(leaf)), hoist_(hoist) {}

void FunctionWriter::assign(const std::string &lvalue, int node) {
  pieces_.push_back({false, lvalue, node, false});
  count_uses(node);
}

void FunctionWriter::assign_named(const std::string &lvalue, int node) {
  pieces_.push_back({false, lvalue, node, true});
  count_uses(node);
}

void FunctionWriter::text(const std::string &code, long operations) {
  pieces_.push_back({true, code, -1, false});
  ops_ += operations;
}

static bool is_leaf(const Node &n) {
  return n.op == Op::Const || n.op == Op::Param || n.op == Op::Time || n.op == Op::State ||
         n.op == Op::Accel;
}

bool hoisted(const Dag &dag, int node, bool hoist) {
  return hoist && dag[node].level <= Level::Param && !is_leaf(dag[node]);
}

void FunctionWriter::count_uses(int node) {
  if (++uses_[node] > 1) return;  // children counted on the first visit
  if (hoisted(dag_, node, hoist_)) return;
  for (int a : dag_[node].args) count_uses(a);
}

// The C text that denotes node, emitting its temporary first when needed.
std::string FunctionWriter::ref(int node, std::string &out) {
  const Node &n = dag_[node];
  if (is_leaf(n)) return n.op == Op::Const ? c_number(n.value) : leaf_(n);
  if (hoisted(dag_, node, hoist_)) return "w[" + std::to_string(work_.slot(node)) + "]";
  auto it = names_.find(node);
  if (it != names_.end()) return it->second;
  std::string e = expr(node, out);
  if (uses_[node] <= 1) return e;
  std::string name = "t" + std::to_string(temps_++);
  out += "  const double " + name + " = " + e + ";\n";
  names_[node] = name;
  return name;
}

std::string FunctionWriter::child(int node, std::string &out, bool in_sum) {
  std::string r = ref(node, out);
  const Node &n = dag_[node];
  bool named = names_.count(node) || is_leaf(n) || hoisted(dag_, node, hoist_);
  if (named) return (n.op == Op::Const && n.value < 0) ? "(" + r + ")" : r;
  bool atomic = n.op == Op::Call || n.op == Op::Sqrt || n.op == Op::Pow || n.op == Op::Span ||
                n.op == Op::Input ||
                (in_sum && n.op != Op::Add);
  return atomic ? r : "(" + r + ")";
}

std::string FunctionWriter::expr(int node, std::string &out) {
  const Node &n = dag_[node];
  std::vector<std::string> a;
  for (size_t i = 0; i < n.args.size(); ++i)
    a.push_back(child(n.args[i], out, n.op == Op::Add));
  std::string r;
  switch (n.op) {
    case Op::Add:
    case Op::Mul: {
      const char *sep = n.op == Op::Add ? " + " : " * ";
      for (size_t i = 0; i < a.size(); ++i) r += (i ? sep : "") + a[i];
      ops_ += long(a.size()) - 1;
      return r;
    }
    case Op::Div: ops_ += 1; return a[0] + " / " + a[1];
    case Op::Neg: ops_ += 1; return "-" + a[0];
    case Op::Sqrt: ops_ += 1; return "sqrt(" + a[0] + ")";
    case Op::Pow: ops_ += 1; return "pow(" + a[0] + ", " + a[1] + ")";
    case Op::Call: ops_ += 1; return n.fn + "(" + a[0] + ")";
    case Op::Input:
      ops_ += 10;
      return "input_value(w, " + std::to_string(n.index) + ", " + std::to_string(int(n.value)) +
             ", " + a[0] + ")";
    case Op::Span:
      ops_ += 2;
      return "(" + a[0] + " >= " + a[1] + " && " + a[0] + " <= " + a[2] + " ? 1.0 : 0.0)";
    default: return "?";
  }
}

std::string FunctionWriter::body() {
  std::string out;
  for (const Piece &p : pieces_) {
    if (p.is_text) {
      out += p.code_or_lvalue;
    } else {
      std::string r = ref(p.node, out);
      out += "  " + p.code_or_lvalue + " = " + r + ";\n";
      if (p.names_node && !names_.count(p.node)) names_[p.node] = p.code_or_lvalue;
    }
  }
  return out;
}

}  // namespace ttb
