#include "emit.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>

#include "cwriter.h"
#include "dag.h"
#include "errors.h"
#include "ldl.h"
#include "progress.h"
#include "ttb_names.h"
#include "ttb_substructure.h"

namespace ttb {
using namespace GiNaC;

namespace {

using Pattern = std::vector<std::vector<bool>>;

std::string str(long v) { return std::to_string(v); }

// The one function through which user text (a unit, a meaning, the model's
// path) reaches emitted C, in code or in a comment: s as a string literal
// that means exactly s whatever bytes it holds. Printable ASCII stands for
// itself except the four bytes that could mean something else in a literal
// or in a comment around it: \ (an escape), " (the literal's end), ? (a
// trigraph) and * (half of "*/" or "/*"); those and every other byte are
// three-digit octal escapes. With no '*' in it the literal can neither end
// nor open a comment, so a comment may quote it; '/' alone is harmless and
// stays, for "m/s^2" reads better than "m\057s^2".
std::string c_string(const std::string &s) {
  std::string r = "\"";
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f && !std::strchr("\\\"?*", c)) {
      r += char(c);
    } else {
      char oct[5];
      std::snprintf(oct, sizeof oct, "\\%03o", c);
      r += oct;
    }
  }
  return r + "\"";
}

const size_t kWidth = 100;  // columns of the emitted text

// The functions a model exports, in the order the header declares them.
const char *const kFunctions[] = {"precompute", "rhs", "jac_x", "jac_p", "outputs", "outputs_jac",
                                  "mass", "static_residual", "static_jac_p", "reports", "duration"};

// The words of text, a word being what lies between spaces, except that a
// bracketed group, and an operator with the words on either side, stay one:
// "M(t, q)", "x[10] = [q, q']" and "c - 2" are never broken.
std::vector<std::string> words(const std::string &text) {
  std::vector<std::string> out;
  int depth = 0;
  bool glue = false;  // the next word joins the last one
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = std::min(text.find(' ', start), text.size());
    std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    bool op = word.size() == 1 && std::string("+-*/=").find(word) != std::string::npos;
    if ((glue || op) && !out.empty()) out.back() += " " + word;
    else out.push_back(word);
    for (char c : word) depth += (c == '(' || c == '[') - (c == ')' || c == ']');
    glue = op || depth > 0;
  }
  return out;
}

// text broken into lines of at most width columns (a longer word stands
// alone); the first line starts with `first`, the others with `rest`.
std::string wrap(const std::string &text, const std::string &first, const std::string &rest,
                 size_t width = kWidth) {
  std::string out, line = first;
  bool empty = true;  // no word on this line yet
  for (const std::string &word : words(text)) {
    if (!empty && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line = rest;
      empty = true;
    }
    line += (empty ? "" : " ") + word;
    empty = false;
  }
  return out + line + "\n";
}

// The body of a comment as it is: user text reaches a comment only quoted by
// c_string, so a "*/" here is the generator's own mistake, stopped before it
// can end a comment early.
const std::string &comment_body(const std::string &text) {
  if (text.find("*/") != std::string::npos)
    throw std::logic_error("emit: comment text holds \"*/\": " + text);
  return text;
}

// A C comment holding text, wrapped.
std::string comment(const std::string &text) {
  std::string c = wrap(comment_body(text), "/* ", "   ", kWidth - 3);
  return c.insert(c.size() - 1, " */");
}

// Lines of a legend comment: an index (p[3]), a name and what it means; a
// heading where the index is empty.
struct Entry {
  std::string index, name, text;
};
using Legend = std::vector<Entry>;

std::string padded(const std::string &s, size_t width) {
  return s + std::string(width - std::min(width, s.size()), ' ');
}

// The legend as a C comment: under each heading, indices, names and texts in
// columns, every text wrapped under itself.
std::string format(const Legend &l) {
  std::string c;
  size_t wi = 0, wn = 0;  // widths of the index and name columns under this heading
  for (size_t i = 0; i < l.size(); ++i) {
    const Entry &e = l[i];
    comment_body(e.index + e.name + e.text);
    std::string lead = c.empty() ? "/* " : "   ";
    if (e.index.empty()) {
      c += wrap(e.text, lead, "   ");
      wi = wn = 0;
      for (size_t j = i + 1; j < l.size() && !l[j].index.empty(); ++j) {
        wi = std::max(wi, l[j].index.size() + 1);
        wn = std::max(wn, l[j].name.empty() ? 0 : l[j].name.size() + 2);
      }
    } else {
      std::string label = lead + "  " + padded(e.index, wi) + padded(e.name, wn) + " ";
      c += wrap(e.text, label, std::string(label.size(), ' '));
    }
  }
  return c + "*/\n";
}

// What a meaning and a unit given by the model file say, for a legend: each
// quoted by c_string.
std::string quoted(const std::string &meaning) { return meaning.empty() ? "" : c_string(meaning); }
std::string with_unit(const std::string &unit) {
  return unit.empty() ? "" : " [" + c_string(unit) + "]";
}

// "w[a..b]", or "w[a]" for one slot
std::string range(int first, int count) {
  return "w[" + str(first) + (count > 1 ? ".." + str(first + count - 1) : "") + "]";
}

// "head(params)", broken after a comma where it would pass kWidth columns.
std::string prototype(const std::string &head, const std::string &params) {
  std::string r, line = head + "(";
  size_t start = 0;
  while (start < params.size()) {
    size_t end = params.find(", ", start);
    std::string param = params.substr(start, end == std::string::npos ? end : end - start);
    start = end == std::string::npos ? params.size() : end + 2;
    std::string tail = start < params.size() ? "," : ") {";
    if (line.back() != '(' && line.size() + 1 + param.size() + tail.size() > kWidth) {
      r += line + "\n";
      line = "   ";
    }
    line += (line.back() == '(' ? "" : " ") + param + (start < params.size() ? "," : "");
  }
  return r + line + ")";
}

// "1 value", "2 values"
std::string count(size_t n, const std::string &noun) {
  return str(long(n)) + " " + noun + (n == 1 ? "" : "s");
}

// terms joined by " + ", "0.0" for none
std::string sum_of(const std::vector<std::string> &terms) {
  std::string r;
  for (const std::string &t : terms) r += (r.empty() ? "" : " + ") + t;
  return r.empty() ? "0.0" : r;
}

// Whether C text reads the identifier name.
bool reads(const std::string &code, const std::string &name) {
  auto ident = [](char c) { return std::isalnum((unsigned char)c) || c == '_'; };
  for (size_t at = code.find(name); at != std::string::npos; at = code.find(name, at + 1)) {
    bool starts = at == 0 || !ident(code[at - 1]);
    bool ends = at + name.size() == code.size() || !ident(code[at + name.size()]);
    if (starts && ends) return true;
  }
  return false;
}

// A table `static const type name[] = {...};`, on one line when it fits, else
// several values a line, right-aligned when `align`.
template <typename T, typename F>
std::string c_array(const std::string &type, const std::string &name, const std::vector<T> &v,
                    F show, bool align = true) {
  std::string head = "static const " + type + " " + name + "[] = {";
  if (v.empty()) return head + "0};\n";  // C99 forbids empty initialisers
  std::vector<std::string> items;
  size_t width = 0;
  for (const T &x : v) {
    items.push_back(show(x));
    width = std::max(width, items.back().size());
  }
  std::string one_line;
  for (size_t i = 0; i < items.size(); ++i) one_line += (i ? ", " : "") + items[i];
  if (head.size() + one_line.size() + 3 <= kWidth) return head + one_line + "};\n";
  std::string r = head + "\n", line = " ";
  for (size_t i = 0; i < items.size(); ++i) {
    std::string item = (align ? std::string(width - items[i].size(), ' ') : "") + items[i] +
                       (i + 1 < items.size() ? "," : "");
    if (line.size() + 1 + item.size() > kWidth) {
      r += line + "\n";
      line = " ";
    }
    line += " " + item;
  }
  return r + line + "\n};\n";
}

struct Sparse {  // compressed-column pattern
  int nrow = 0, ncol = 0;
  std::vector<int> colind, row;
};

Sparse from_columns(int nrow, const std::vector<std::vector<int>> &cols) {
  Sparse s;
  s.nrow = nrow;
  s.ncol = int(cols.size());
  s.colind.push_back(0);
  for (const auto &c : cols) {
    s.row.insert(s.row.end(), c.begin(), c.end());
    s.colind.push_back(int(s.row.size()));
  }
  return s;
}

// code with its function "<model>_fn(" renamed "<model>_core_fn(": the
// precompute of a model with substructures is the core's.
std::string rename_core_in(const std::string &code, const std::string &model, const std::string &fn) {
  std::string from = model + "_" + fn + "(", to = model + "_core_" + fn + "(";
  std::string r = code;
  size_t at = r.find(from);
  if (at != std::string::npos) r.replace(at, from.size(), to);
  return r;
}

class Emitter {
 public:
  Emitter(const Model &m, const Equations &eq) : m_(m), eq_(eq), nq_(int(m.coords.size())) {
    for (size_t i = 0; i < m.params.size(); ++i) dag_.bind(m.params[i].sym, Op::Param, int(i));
    dag_.bind(m.t, Op::Time, 0);
    for (int i = 0; i < nq_; ++i) {
      dag_.bind(m.coords[i].q, Op::State, i);
      dag_.bind(m.coords[i].qd, Op::State, nq_ + i);
      dag_.bind(m.coords[i].qdd, Op::Accel, i);
    }
    // Field points of substructures: leaves after the state, x[2 nq + k]
    // (the composer, ttb_subsys.h, hands the core [q, q', z]).
    nz_ = int(m.points.size());
    for (int k = 0; k < nz_; ++k) dag_.bind(m.points[k].sym, Op::State, 2 * nq_ + k);
    subs_ = !m.subs.empty();
    for (size_t i = 0; i < m.params.size(); ++i)
      if (m.params[i].fit) fit_.push_back(int(i));
    for (int i : fit_) refuse_through_substructure(m.params[i]);
    plan_mass();
  }

  EmittedModel run(const std::string &hash);

 private:
  // A fitted parameter's sensitivity is the core's: one that enters a
  // substructure's assembly (a property) or where its field is read (a
  // point's position) is refused, naming the parameter and the substructure.
  void refuse_through_substructure(const Param &par) const {
    for (const Substructure &sb : m_.subs)
      for (int j = 0; j < kSubProps; ++j)
        if (sb.props[j].has(par.sym))
          throw Error(par.where + ": parameter '" + par.name + "' is marked fit = true, but it "
                      "enters the assembly of substructure '" + sb.name + "' (its property " +
                      sub_prop_name(j) + "), whose sensitivity is not derived: fit parameters "
                      "of the vehicle and the couplings only (docs/fit.md)");
    for (const FieldPoint &pt : m_.points)
      if (pt.x.has(par.sym))
        throw Error(par.where + ": parameter '" + par.name + "' is marked fit = true, but it "
                    "moves where the model reads substructure '" + m_.subs[pt.sub].name +
                    "' (a field point's position), whose sensitivity is not derived: fit "
                    "parameters of the vehicle and the couplings only (docs/fit.md)");
  }

  // ---- the mass matrix ----
  void plan_mass();
  std::string mass_helpers();
  void fn_accelerations();
  void accelerations_call(FunctionWriter &w);
  std::vector<int> mass_rows_reached(const std::vector<int> &rows) const;
  long solve_cost() const;

  // ---- functions ----
  // A model with substructures: the functions above are the core of the
  // vehicle and couplings (file-local, over [q, q', z]); these write where
  // the points are, the properties, and the descriptor's functions, which
  // hand the work to the composer (ttb_subsys.h).
  void fn_positions();
  void fn_props();
  std::string subsys_glue();
  // "core_" + fn for a model with substructures, else fn.
  std::string core(const std::string &fn) const { return subs_ ? "core_" + fn : fn; }
  // The whole model's coordinates and work: the core's and the substructures'.
  long total_nq() const {
    long n = nq_;
    for (const Substructure &sb : m_.subs) n += sb.ndof;
    return n;
  }
  long total_nwork() const {
    long n = work_->end();
    for (const Substructure &sb : m_.subs) n += sb.nwork;
    return n;
  }
  std::string rename_core(const std::string &code, const std::string &fn) const {
    return rename_core_in(code, name_, fn);
  }
  void fn_rhs();
  void fn_jac_x();
  void fn_jac_p();
  void fn_outputs();
  void fn_static();
  void fn_duration();
  void fn_mass();
  void fn_outputs_jac();
  void fn_static_jac_p();
  void dense_jacobian(FunctionWriter &w, const std::string &name, const std::vector<GiNaC::ex> &e,
                      const std::vector<int> &z);
  std::vector<std::vector<std::pair<int, int>>> columns_of(const std::vector<int> &rows,
                                                          const std::vector<int> &vars);
  std::vector<int> nodes_of(const std::vector<GiNaC::ex> &e);
  // The graph's leaves of the fitted parameters, of x = [q, q'] and of q''.
  std::vector<int> fit_vars();
  std::vector<int> state_vars();
  std::vector<int> accel_vars();
  void fn_reports();
  std::string input_helper() const;
  void fn_precompute();
  std::string descriptor(const std::string &hash);
  std::string header(const std::string &hash) const;

  // ---- what the emitted code means ----
  std::string legend() const;
  void work_legend(Legend &l) const;
  std::string inputs() const;
  std::string failure() const;
  std::string fit_list() const;
  // Stands for the size of w in the comments, known once every function is written.
  static constexpr const char *kNwork = "@nwork@";

  // A writer whose q'' is accel[accel_at + i] (none: "") and state `state`.
  FunctionWriter writer(const std::string &accel = "", int accel_at = 0,
                        const std::string &state = "x", bool hoist = true) {
    return FunctionWriter(
        dag_, *work_,
        [=](const Node &n) -> std::string {
          switch (n.op) {
            case Op::Param: return "p[" + str(n.index) + "]";
            case Op::Time: return "t";
            case Op::State: return state + "[" + str(n.index) + "]";
            case Op::Accel:
              return accel.empty() ? "?" : accel + "[" + str(accel_at + n.index) + "]";
            default: return "?";
          }
        },
        hoist);
  }
  // Adds "int <model>_<fn>(<params>) { body }" to functions_, every parameter
  // that the body does not read cast to void, the operation count recorded.
  void define(const std::string &fn, const std::string &doc, const std::string &params,
              FunctionWriter &w, bool file_local = false) {
    std::string casts, body = w.body();
    size_t start = 0;
    while (start < params.size()) {
      size_t end = params.find(',', start);
      if (end == std::string::npos) end = params.size();
      std::string decl = params.substr(start, end - start);
      std::string name = decl.substr(decl.find_last_of(" *") + 1);
      if (!reads(body, name)) casts += (casts.empty() ? "  (void)" : " (void)") + name + ";";
      start = end + 1;
    }
    ops_.push_back({fn, w.operations()});
    std::string proto =
        prototype(std::string(file_local ? "static " : "") + "int " + name_ + "_" + fn, params);
    if (!file_local) prototypes_[fn] = proto;
    if (!casts.empty()) casts += "\n";
    functions_.push_back({fn + ": " + doc, proto + " {\n" + casts + body + "}\n\n"});
    bytes_ += functions_.back().doc.size() + functions_.back().code.size();
    progress_note("emitting: " + progress_size(bytes_) + " of C so far (" + fn + ")");
  }

  const Model &m_;
  const Equations &eq_;
  int nq_;
  std::vector<int> fit_;
  Dag dag_;
  std::unique_ptr<WorkSlots> work_;
  std::vector<std::pair<std::string, long>> ops_;
  std::map<std::string, std::string> prototypes_;  // of the functions the header declares
  struct Function {
    std::string doc, code;  // doc without its comment marks, kNwork in it for the size of w
  };
  std::vector<Function> functions_;  // in the order they were written
  size_t bytes_ = 0;                 // their size, for the progress lines

  // mass plan
  std::unique_ptr<SparseLDL> m0_;   // factor kept in w[0 ..) (constant or low rank)
  std::unique_ptr<SparseLDL> full_; // factor per evaluation (general)
  std::unique_ptr<SparseLDL> s_;    // r x r Woodbury matrix
  int rank_ = 0;
  std::vector<int> component_;      // coupling components of M, for sparsity
  std::vector<std::pair<int, int>> mass_entries_;  // lower (i, j) of the per-evaluation M
  int nctx_ = 0;
  int nz_ = 0;         // field points of substructures
  bool subs_ = false;  // the model holds substructures
  int input_base_ = 0;
  long woodbury_factor_ops_ = 0, woodbury_solve_ops_ = 0;  // beyond M0's own solve
  std::string name_;
  std::string tables_;  // file-scope index tables used by the functions
  Sparse jac_pattern_, stiff_pattern_;
  Sparse lam_jac_pattern_, lam_stiff_pattern_;  // dlam/d[x, z], dlamS/d[q, z] (substructures)
  // The structural non-zeros of d e / d vars.
  Sparse pattern_of(const std::vector<GiNaC::ex> &e, const std::vector<int> &vars) {
    auto G = columns_of(nodes_of(e), vars);
    std::vector<std::vector<int>> cols(vars.size());
    for (size_t c = 0; c < vars.size(); ++c)
      for (auto &entry : G[c]) cols[c].push_back(entry.first);
    return from_columns(int(e.size()), cols);
  }
};

void Emitter::plan_mass() {
  name_ = m_.name;
  auto lower_of = [&](const ExMatrix &A) {
    Pattern p(nq_, std::vector<bool>(nq_, false));
    for (int i = 0; i < nq_; ++i)
      for (int j = 0; j <= i; ++j) p[i][j] = (i == j) || !A[i][j].is_zero();
    return p;
  };
  std::vector<int> parent(nq_);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  auto join = [&](int a, int b) { parent[find(a)] = find(b); };
  const ExMatrix &structure = eq_.low_rank ? eq_.M0 : eq_.M;
  for (int i = 0; i < nq_; ++i)
    for (int j = 0; j < i; ++j)
      if (!structure[i][j].is_zero()) join(i, j);

  int factor_size = 0;
  if (eq_.mass_kind == MassKind::Constant || eq_.low_rank) {
    m0_ = std::make_unique<SparseLDL>(lower_of(structure));
    factor_size = m0_->size();
  }
  if (eq_.low_rank) {
    rank_ = int(eq_.V.size());
    for (const auto &v : eq_.V) {
      int first = -1;
      for (int i = 0; i < nq_; ++i)
        if (!v[i].is_zero()) {
          if (first >= 0) join(first, i);
          first = i;
        }
    }
    s_ = std::make_unique<SparseLDL>(Pattern(rank_, std::vector<bool>(rank_, true)));
    nctx_ = 2 * nq_ * rank_ + s_->size();
  } else if (eq_.mass_kind != MassKind::Constant) {
    Pattern p = lower_of(eq_.M);
    full_ = std::make_unique<SparseLDL>(p);
    for (int j = 0; j < nq_; ++j)
      for (int i = j; i < nq_; ++i)
        if (p[i][j]) mass_entries_.push_back({i, j});
    nctx_ = full_->size();
  }
  component_.resize(nq_);
  for (int i = 0; i < nq_; ++i) component_[i] = find(i);
  input_base_ = factor_size;
  work_ = std::make_unique<WorkSlots>(factor_size + int(m_.inputs.size()));
}

// Rows of M^-1 b that can be non-zero when b is non-zero on `rows`.
std::vector<int> Emitter::mass_rows_reached(const std::vector<int> &rows) const {
  std::vector<int> out;
  for (int i = 0; i < nq_; ++i)
    for (int r : rows)
      if (component_[i] == component_[r]) {
        out.push_back(i);
        break;
      }
  return out;
}

// Static helpers: <name>_solve(w, ctx, b) solves M y = b in place, and for a
// varying M, <name>_factor(w, in, ctx) prepares ctx from this evaluation's M
// (general: lower entries of M in `in`; low rank: the columns of V in `in`).
std::string Emitter::mass_helpers() {
  std::string nq = str(nq_), r = str(rank_), c;
  auto w_at = [](int k) { return "w[" + str(k) + "]"; };
  std::string solve_doc = "b[" + nq + "] = M^-1 b in place, ";
  if (m0_) {
    c += comment("m0_solve: b[" + nq + "] = " + (eq_.low_rank ? "M0" : "M") +
                 "^-1 b in place, with its L D L^T in w (precompute).");
    c += "static void " + name_ + "_m0_solve(const double *w, double *b) {\n";
    c += m0_->solve(w_at, [](int i) { return "b[" + str(i) + "]"; });
    c += "}\n\n";
  }
  if (full_) {
    std::map<std::pair<int, int>, int> at;
    for (size_t k = 0; k < mass_entries_.size(); ++k) at[mass_entries_[k]] = int(k);
    c += comment("factor: L D L^T of this evaluation's mass matrix into ctx[" + str(nctx_) +
                 "], from its lower entries, column by column, in m[" + str(mass_entries_.size()) +
                 "]. Returns 0, or 1 + k when it is not positive definite, k the coordinate whose "
                 "pivot failed.");
    c += "static int " + name_ + "_factor(const double *w, const double *m, double *ctx) {\n";
    c += "  (void)w;\n";
    c += full_->factor(
        [&](int i, int j) {
          auto it = at.find({i, j});
          return it == at.end() ? std::string("0.0") : "m[" + str(it->second) + "]";
        },
        [](int k) { return "ctx[" + str(k) + "]"; },
        [](int j) { return "return " + str(1 + j) + ";"; });
    c += "  return 0;\n}\n\n";
    c += comment("solve: " + solve_doc + "M factorised in ctx by factor.");
    c += "static void " + name_ + "_solve(const double *w, const double *ctx, double *b) {\n";
    c += "  (void)w;\n";
    c += full_->solve([](int k) { return "ctx[" + str(k) + "]"; },
                      [](int i) { return "b[" + str(i) + "]"; });
    c += "}\n\n";
  } else if (s_) {
    // ctx = [V (nq x r), Z = M0^-1 V (nq x r), LDL^T of S = I + V^T Z], every
    // product over the structural non-zeros only: a moving point's column of V
    // touches the modes of the beams under it, not the whole model.
    std::string zoff = str(nq_ * rank_), soff = str(2 * nq_ * rank_);
    std::vector<std::vector<int>> nzv(rank_), nzz(rank_);
    for (int k = 0; k < rank_; ++k)
      for (int i = 0; i < nq_; ++i)
        if (!eq_.V[k][i].is_zero()) nzv[k].push_back(i);
    for (int k = 0; k < rank_; ++k)  // M0^-1 spreads a column over its coupled rows
      for (int i = 0; i < nq_; ++i)
        if (m0_->diagonal() ? !eq_.V[k][i].is_zero() : true) nzz[k].push_back(i);
    auto at = [&](const char *a, int i, int k) { return std::string(a) + "[" + str(i + k * nq_) + "]"; };
    c += comment("factor: the Woodbury factors of M = M0 + V V^T into ctx[" + str(nctx_) +
                 "] = [V, Z = M0^-1 V, L D L^T of S = I + V^T Z], from the " + r + " columns of V "
                 "in v[" + str(nq_ * rank_) + "]. Returns 0, or 1 + k when S is not positive "
                 "definite, k the first coordinate of the failing column of V.");
    c += "static int " + name_ + "_factor(const double *w, const double *v, double *ctx) {\n";
    c += "  double *z = ctx + " + zoff + ", *s = ctx + " + soff + ";\n";
    c += "  double S[" + str(rank_ * rank_) + "];\n";
    c += "  memcpy(ctx, v, sizeof(double) * " + str(nq_ * rank_) + ");\n";
    if (m0_->diagonal()) {
      for (int k = 0; k < rank_; ++k)
        for (int i : nzv[k]) {
          c += "  " + at("z", i, k) + " = " + at("v", i, k) + " * w[" + str(m0_->dinv_index(i)) + "];\n";
          woodbury_factor_ops_ += 1;
        }
    } else {
      woodbury_factor_ops_ += rank_ * m0_->solve_operations();
      c += "  memcpy(z, v, sizeof(double) * " + str(nq_ * rank_) + ");\n";
      for (int k = 0; k < rank_; ++k) c += "  " + name_ + "_m0_solve(w, z + " + str(k * nq_) + ");\n";
    }
    for (int j = 0; j < rank_; ++j)
      for (int i = j; i < rank_; ++i) {
        std::vector<std::string> terms;
        if (i == j) terms.push_back("1.0");
        for (int l : nzv[i])
          if (std::find(nzz[j].begin(), nzz[j].end(), l) != nzz[j].end())
            terms.push_back(at("v", l, i) + " * " + at("z", l, j));
        woodbury_factor_ops_ += 2 * long(terms.size()) - (i == j) - 1;
        c += "  S[" + str(i + j * rank_) + "] = " + sum_of(terms) + ";\n";
      }
    woodbury_factor_ops_ += s_->factor_operations();
    woodbury_solve_ops_ += s_->solve_operations();
    c += s_->factor([&](int i, int j) { return "S[" + str(i + j * rank_) + "]"; },
                    [](int k) { return "s[" + str(k) + "]"; },
                    [&](int j) { return "return " + str(1 + (nzv[j].empty() ? 0 : nzv[j][0])) + ";"; });
    c += "  return 0;\n}\n\n";
    c += comment("solve: " + solve_doc + "as y - Z S^-1 V^T y with y = M0^-1 b (Woodbury), the "
                 "factors in ctx from factor.");
    c += "static void " + name_ + "_solve(const double *w, const double *ctx, double *b) {\n";
    c += "  const double *v = ctx, *z = ctx + " + zoff + ", *s = ctx + " + soff + ";\n";
    c += "  double u[" + r + "];\n";
    c += "  " + name_ + "_m0_solve(w, b);\n";
    for (int k = 0; k < rank_; ++k) {
      std::vector<std::string> terms;
      for (int l : nzv[k]) terms.push_back(at("v", l, k) + " * b[" + str(l) + "]");
      woodbury_solve_ops_ += std::max(0L, 2 * long(terms.size()) - 1);
      c += "  u[" + str(k) + "] = " + sum_of(terms) + ";\n";
    }
    c += s_->solve([](int k) { return "s[" + str(k) + "]"; },
                   [](int i) { return "u[" + str(i) + "]"; });
    for (int k = 0; k < rank_; ++k)
      for (int l : nzz[k]) {
        c += "  b[" + str(l) + "] -= " + at("z", l, k) + " * u[" + str(k) + "];\n";
        woodbury_solve_ops_ += 2;
      }
    c += "}\n\n";
  } else {
    c += comment("solve: " + solve_doc + "M constant, factorised in w (ctx unused).");
    c += "static void " + name_ + "_solve(const double *w, const double *ctx, double *b) {\n";
    c += "  (void)ctx;\n";
    c += "  " + name_ + "_m0_solve(w, b);\n";
    c += "}\n\n";
  }
  return c;
}

long Emitter::solve_cost() const {
  if (full_) return full_->solve_operations();
  return m0_->solve_operations() + woodbury_solve_ops_;
}

// q'' = M^-1 f of this evaluation into f, the mass factorisation in ctx: one
// static function that rhs, jac_x and jac_p all call.
void Emitter::fn_accelerations() {
  FunctionWriter w = writer();
  if (full_) w.text("  double m[" + str(mass_entries_.size()) + "];\n");
  if (s_) w.text("  double v[" + str(nq_ * rank_) + "] = {0.0};\n");
  for (int i = 0; i < nq_; ++i) w.assign("f[" + str(i) + "]", dag_.from(eq_.f[i]));
  for (size_t k = 0; k < mass_entries_.size(); ++k) {
    auto [i, j] = mass_entries_[k];
    w.assign("m[" + str(k) + "]", dag_.from(eq_.M[i][j]));
  }
  for (int k = 0; k < rank_; ++k)
    for (int i = 0; i < nq_; ++i)
      if (!eq_.V[k][i].is_zero()) w.assign("v[" + str(i + k * nq_) + "]", dag_.from(eq_.V[k][i]));
  if (full_ || s_) {
    w.text("  {\n    int status = " + name_ + "_factor(w, " + std::string(full_ ? "m" : "v") +
               ", ctx);\n    if (status) return status;\n  }\n",
           full_ ? full_->factor_operations() : woodbury_factor_ops_);
  }
  w.text("  " + name_ + "_solve(w, ctx, f);\n  return 0;\n", solve_cost());
  std::string ctx = "ctx[" + str(nctx_) + "]";
  std::string factor = full_ ? "with the LDL^T of M(t, q) in " + ctx
                       : s_  ? "with the Woodbury factors of M = M0 + V V^T in " + ctx
                             : "M factorised in w by the precompute (ctx unused)";
  define("accelerations",
         "q'' = M^-1 f(t, q, q') into f[" + str(nq_) + "], " + factor +
             ", for rhs, jac_x and jac_p. " + inputs() + " " + failure(),
         "double t, const double *x, const double *p, const double *w, double *f, double *ctx",
         w, true);
}

// In a caller: f = q'' and ctx from the accelerations function.
void Emitter::accelerations_call(FunctionWriter &w) {
  w.text("  double f[" + str(nq_) + "], ctx[" + str(std::max(1, nctx_)) + "];\n  {\n"
         "    int status = " + name_ + "_accelerations(t, x, p, w, f, ctx);\n"
         "    if (status) return status;\n  }\n");
}

void Emitter::fn_rhs() {
  FunctionWriter w = writer("f");
  for (int k = 0; k < nz_; ++k) w.assign("lam[" + str(k) + "]", dag_.from(eq_.lam[k]));
  accelerations_call(w);
  w.text("  {\n    int i;\n    for (i = 0; i < " + str(nq_) + "; ++i) {\n      xdot[i] = x[" +
         str(nq_) + " + i];\n      xdot[" + str(nq_) + " + i] = f[i];\n    }\n  }\n  return 0;\n");
  if (subs_) {
    define("core_rhs",
           "xdot[" + str(2 * nq_) + "] = [q', q''] of the coordinates and lam[" + str(nz_) +
               "], the forces on the substructures at their field points. " + inputs() + " " +
               failure(),
           "double t, const double *x, const double *p, const double *w, double *xdot, double *lam",
           w, true);
    return;
  }
  define("rhs",
         "xdot[" + str(2 * nq_) + "] = F(t, x) = [q', q''] of the first-order system. " +
             inputs() + " " + failure(),
         "double t, const double *x, const double *p, const double *w, double *xdot", w);
}

// Columns of G = d rows / d vars (graph nodes, variable leaves) as (row, node)
// lists, rows ascending, structural zeros left out.
std::vector<std::vector<std::pair<int, int>>> Emitter::columns_of(const std::vector<int> &rows,
                                                                  const std::vector<int> &vars) {
  std::map<int, size_t> column;
  for (size_t c = 0; c < vars.size(); ++c) column[vars[c]] = c;
  std::vector<std::vector<std::pair<int, int>>> cols(vars.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    std::vector<int> support = dag_.support(rows[i]);  // a copy: derivatives add nodes
    for (int v : support) {
      auto c = column.find(v);
      if (c == column.end()) continue;
      int d = dag_.derivative(rows[i], v);
      if (!dag_.is_zero(d)) cols[c->second].push_back({int(i), d});
    }
  }
  return cols;
}

// The graph nodes of expressions.
std::vector<int> Emitter::nodes_of(const std::vector<ex> &e) {
  std::vector<int> r;
  for (const ex &x : e) r.push_back(dag_.from(x));
  return r;
}

void Emitter::fn_jac_x() {
  auto G = columns_of(nodes_of(eq_.R), state_vars());
  int nx = 2 * nq_ + nz_;  // columns: the state, then the field points (substructures)
  std::vector<std::vector<int>> jcols(nx), gcols(nx);
  for (int c = 0; c < nx; ++c) {
    if (c >= nq_ && c < 2 * nq_) jcols[c].push_back(c - nq_);
    std::vector<int> rows;
    for (auto &e : G[c]) rows.push_back(e.first);
    gcols[c] = rows;
    for (int r : mass_rows_reached(rows)) jcols[c].push_back(nq_ + r);
  }
  Sparse J = from_columns(2 * nq_, jcols), Gs = from_columns(nq_, gcols);
  jac_pattern_ = J;

  FunctionWriter w = writer("f");
  if (subs_) {
    std::vector<ex> lam(eq_.lam.begin(), eq_.lam.end());
    lam_jac_pattern_ = pattern_of(lam, state_vars());
    dense_jacobian(w, "jl", lam, state_vars());
    for (int k = 0; k < nz_; ++k) w.assign("lam[" + str(k) + "]", dag_.from(eq_.lam[k]));
  }
  accelerations_call(w);
  w.text("  if (xdot) {\n    int i;\n    for (i = 0; i < " + str(nq_) + "; ++i) {\n      xdot[i] = x[" +
         str(nq_) + " + i];\n      xdot[" + str(nq_) + " + i] = f[i];\n    }\n  }\n");
  w.text("  double g[" + str(std::max<size_t>(1, Gs.row.size())) + "];\n");
  int k = 0;
  for (int c = 0; c < nx; ++c)
    for (auto &e : G[c]) w.assign("g[" + str(k++) + "]", e.second);
  tables_ += comment("The pattern of g = dR/dx (" + str(nq_) + " x " + str(nx) +
                     ") in jac_x, in compressed columns as above.");
  tables_ += c_array("int", name_ + "_gcol", Gs.colind, [](int v) { return str(v); });
  tables_ += c_array("int", name_ + "_grow", Gs.row, [](int v) { return str(v); });
  std::string body;
  body += "  {\n";
  body += "    const int *colind = " + name_ + "_jac_colind, *row = " + name_ + "_jac_row;\n";
  body += "    const int *gcol = " + name_ + "_gcol, *grow = " + name_ + "_grow;\n";
  body += "    double b[" + str(nq_) + "];\n";
  body += "    int col, j, k;\n";
  body += "    for (col = 0; col < " + str(nx) + "; ++col) {\n";
  body += "      k = colind[col];\n";
  body += "      if (col >= " + str(nq_) + (subs_ ? " && col < " + str(2 * nq_) : std::string()) +
          ") jac[k++] = 1.0;\n";
  body += "      if (gcol[col] == gcol[col + 1]) continue;\n";
  body += "      memset(b, 0, sizeof b);\n";
  body += "      for (j = gcol[col]; j < gcol[col + 1]; ++j) b[grow[j]] = g[j];\n";
  body += "      " + name_ + "_solve(w, ctx, b);\n";
  body += "      for (; k < colind[col + 1]; ++k) jac[k] = -b[row[k] - " + str(nq_) + "];\n";
  body += "    }\n  }\n";
  if (subs_)
    body += "  memcpy(dlam, jl, sizeof(double) * " + str(std::max(1, nz_ * nx)) + ");\n";
  body += "  return 0;\n";
  long ncols = 0;
  for (int cc = 0; cc < nx; ++cc) ncols += !G[cc].empty();
  w.text(body, ncols * solve_cost());
  if (subs_) {
    define("core_jac_x",
           "jac = d[q', q'']/d[x, z] (" + str(2 * nq_) + " x " + str(nx) + "), the field points z[" +
               str(nz_) + "] after the state, in the compressed columns of " + name_ +
               "_jac_colind and _jac_row, as rhs's xdot unless NULL, lam[" + str(nz_) +
               "] as core_rhs's and dlam = dlam/d[x, z], dense column-major. " + inputs() + " " +
               failure(),
           "double t, const double *x, const double *p, const double *w, double *xdot, "
           "double *jac, double *lam, double *dlam",
           w, true);
    return;
  }
  define("jac_x",
         "jac = dF/dx (" + str(nx) + " x " + str(nx) + "), its " +
             count(J.row.size(), "structural non-zero") + " in the compressed columns of " + name_ +
             "_jac_colind and _jac_row, and xdot[" + str(nx) + "] = F(t, x) unless NULL. "
             "Column c: 1 in row c - " + str(nq_) + " for a velocity, then -M^-1 dR/dx_c, "
             "dR/dx in g[" + str(Gs.row.size()) + "] by the columns of " + name_ +
             "_gcol and _grow. " + inputs() + " " + failure(),
         "double t, const double *x, const double *p, const double *w, double *xdot, double *jac",
         w);
}

void Emitter::fn_jac_p() {
  auto G = columns_of(nodes_of(eq_.R), fit_vars());
  FunctionWriter w = writer("f");
  if (subs_) dense_jacobian(w, "jlp", std::vector<ex>(eq_.lam.begin(), eq_.lam.end()), fit_vars());
  accelerations_call(w);
  int nfit = int(fit_.size()), nx = 2 * nq_;
  w.text("  double b[" + str(nq_) + "];\n  int i;\n  memset(jac, 0, sizeof(double) * " +
         str(nx * nfit) + ");\n");
  long ops = 0;
  for (int c = 0; c < nfit; ++c) {
    if (G[c].empty()) continue;
    w.text("  memset(b, 0, sizeof b);\n");
    for (auto &e : G[c]) w.assign("b[" + str(e.first) + "]", e.second);
    w.text("  " + name_ + "_solve(w, ctx, b);\n  for (i = 0; i < " + str(nq_) +
           "; ++i) jac[" + str(nq_ + c * nx) + " + i] = -b[i];\n");
    ops += solve_cost();
  }
  if (subs_) {
    w.text("  memcpy(dlam, jlp, sizeof jlp);\n  return 0;\n", ops);
    define("core_jac_p",
           "jac = d[q', q'']/dp_fit at fixed field points z[" + str(nz_) + "] (x[" +
               str(2 * nq_) + "] on), dense " + str(nx) + " x " + str(nfit) +
               " column-major, p_fit = " + fit_list() + ": column k is [0; -M^-1 dR/dp_k]; dlam = "
               "dlam/dp_fit, dense " + str(nz_) + " x " + str(nfit) + ". " + inputs() + " " +
               failure(),
           "double t, const double *x, const double *p, const double *w, double *jac, double *dlam",
           w, true);
    return;
  }
  w.text("  return 0;\n", ops);
  define("jac_p",
         "jac = dF/dp_fit, dense " + str(nx) + " x " + str(nfit) +
             " column-major, p_fit = " + fit_list() +
             ": column k is [0; -M^-1 dR/dp_k]. " + inputs() + " " + failure(),
         "double t, const double *x, const double *p, const double *w, double *jac", w);
}

void Emitter::fn_outputs() {
  FunctionWriter w = writer("xdot", nq_);
  for (size_t i = 0; i < m_.outputs.size(); ++i)
    w.assign("y[" + str(i) + "]", dag_.from(m_.outputs[i].value));
  w.text("  return 0;\n");
  define(core("outputs"),
         "y[" + str(m_.outputs.size()) + "], the outputs listed above, at (t, x); xdot[" +
             str(2 * nq_) + "] = F(t, x) as rhs returns it (for q''). " + inputs() +
             " Returns 0.",
         "double t, const double *x, const double *xdot, const double *p, const double *w, "
         "double *y",
         w, subs_);
}

// Dense derivatives of expressions e over the variables z, column-major into
// the local array `name`: only the non-zero entries are assigned, the rest is memset.
void Emitter::dense_jacobian(FunctionWriter &w, const std::string &name,
                             const std::vector<ex> &e, const std::vector<int> &z) {
  w.text("  double " + name + "[" + str(std::max<size_t>(1, e.size() * z.size())) + "];\n  memset(" +
         name + ", 0, sizeof " + name + ");\n");
  auto G = columns_of(nodes_of(e), z);
  for (size_t c = 0; c < z.size(); ++c)
    for (auto &[i, d] : G[c]) w.assign(name + "[" + str(i + c * e.size()) + "]", d);
}

std::vector<int> Emitter::fit_vars() {
  std::vector<int> ps;
  for (int i : fit_) ps.push_back(dag_.variable(Op::Param, i));
  return ps;
}

std::vector<int> Emitter::state_vars() {
  std::vector<int> xs;
  for (int i = 0; i < 2 * nq_ + nz_; ++i) xs.push_back(dag_.variable(Op::State, i));
  return xs;
}

std::vector<int> Emitter::accel_vars() {
  std::vector<int> a;
  for (int i = 0; i < nq_; ++i) a.push_back(dag_.variable(Op::Accel, i));
  return a;
}

// Output sensitivities: Jx = dy/dx (ny x nx), Ja = dy/dq'' (ny x nq), Jp = dy/dp_fit.
void Emitter::fn_outputs_jac() {
  std::vector<ex> y;
  for (const Output &o : m_.outputs) y.push_back(o.value);
  size_t ny = y.size(), nx = 2 * nq_ + nz_;  // substructures: the field points after x
  FunctionWriter w = writer("xdot", nq_);
  dense_jacobian(w, "jx", y, state_vars());
  dense_jacobian(w, "ja", y, accel_vars());
  if (!fit_.empty()) dense_jacobian(w, "jp", y, fit_vars());
  auto copy = [](const std::string &to, const std::string &from, size_t n) {
    return "  if (" + to + ") memcpy(" + to + ", " + from + ", sizeof(double) * " + str(n) + ");\n";
  };
  w.text(copy("Jx", "jx", ny * nx) + copy("Ja", "ja", ny * nq_) +
         (fit_.empty() ? "" : copy("Jp", "jp", ny * fit_.size())) + "  return 0;\n");
  std::string rows = str(ny) + " x ";
  define(core("outputs_jac"),
         "the outputs' sensitivities at (t, x), dense column-major, each NULL when not "
         "wanted: Jx = dy/dx (" + rows + str(nx) + (subs_ ? ", the field points after the state" : "") +
             "), Ja = dy/dq'' (" + rows + str(nq_) +
             "), " + (fit_.empty() ? "Jp untouched (no fitted parameters)"
                                   : "Jp = dy/dp_fit (" + rows + str(fit_.size()) + ")") +
             "; xdot as for outputs. " + inputs() + " Returns 0.",
         "double t, const double *x, const double *xdot, const double *p, const double *w, "
         "double *Jx, double *Ja, double *Jp",
         w, subs_);
}

// G = dg/dp_fit (nq x nfit) of the static residual, for the sensitivity of the
// initial equilibrium: dq0/dp = -K^-1 G.
void Emitter::fn_static_jac_p() {
  FunctionWriter w = writer("", 0, "q");
  dense_jacobian(w, "gp", eq_.g, fit_vars());
  w.text("  memcpy(G, gp, sizeof(double) * " + str(nq_ * fit_.size()) + ");\n");
  if (subs_) {
    dense_jacobian(w, "jlsp", std::vector<ex>(eq_.lamS.begin(), eq_.lamS.end()), fit_vars());
    w.text("  memcpy(dlam, jlsp, sizeof jlsp);\n  return 0;\n");
    define("core_static_jac_p",
           "G = dg/dp_fit of the core's static residual at q = [q, 0, z] as for core_static, dense " +
               str(nq_) + " x " + str(fit_.size()) + " column-major, p_fit = " + fit_list() +
               ", and dlam = dlam/dp_fit of the forces at rest, dense " + str(nz_) + " x " +
               str(fit_.size()) + ". Returns 0.",
           "double t, const double *q, const double *p, const double *w, double *G, double *dlam",
           w, true);
    return;
  }
  w.text("  return 0;\n");
  define("static_jac_p",
         "G = dg/dp_fit of the static residual at q[" + str(nq_) + "], dense " + str(nq_) +
             " x " + str(fit_.size()) + " column-major, p_fit = " + fit_list() +
             ", for the sensitivity dq0/dp = -K^-1 G of the equilibrium. Returns 0.",
         "double t, const double *q, const double *p, const double *w, double *G", w);
}

void Emitter::fn_static() {
  std::vector<int> g = nodes_of(eq_.g), q(state_vars());
  q.resize(nq_);
  for (int k = 0; k < nz_; ++k) q.push_back(dag_.variable(Op::State, 2 * nq_ + k));
  auto K = columns_of(g, q);
  int ncol = nq_ + nz_;  // q, then the field points
  std::vector<std::vector<int>> cols(ncol);
  std::vector<int> entries;  // nodes of K in CSC order
  for (int j = 0; j < ncol; ++j)
    for (auto &[i, d] : K[j]) {
      cols[j].push_back(i);
      entries.push_back(d);
    }
  stiff_pattern_ = from_columns(nq_, cols);
  FunctionWriter w = writer("", 0, "q");
  if (subs_) {
    std::vector<ex> lamS(eq_.lamS.begin(), eq_.lamS.end());
    lam_stiff_pattern_ = pattern_of(lamS, q);
    w.text("  double ls[" + str(std::max(1, nz_)) + "];\n");
    for (int k = 0; k < nz_; ++k) w.assign("ls[" + str(k) + "]", dag_.from(eq_.lamS[k]));
    dense_jacobian(w, "jls", lamS, q);
    w.text("  if (lam) memcpy(lam, ls, sizeof(double) * " + str(nz_) + ");\n"
           "  if (dlam) memcpy(dlam, jls, sizeof(double) * " + str(std::max(1, nz_ * ncol)) + ");\n");
  }
  w.text("  double gl[" + str(nq_) + "], Kl[" + str(std::max<size_t>(1, entries.size())) + "];\n");
  for (int i = 0; i < nq_; ++i) w.assign("gl[" + str(i) + "]", g[i]);
  for (size_t k = 0; k < entries.size(); ++k) w.assign("Kl[" + str(k) + "]", entries[k]);
  w.text("  if (g) memcpy(g, gl, sizeof gl);\n  if (K) memcpy(K, Kl, sizeof(double) * " +
         str(entries.size()) + ");\n  return 0;\n");
  if (subs_) {
    define("core_static",
           "g[" + str(nq_) + "] = dV/dq - Q(t, q, q' = 0) at q = [q, 0, z] (the field points z[" +
               str(nz_) + "] from q[" + str(2 * nq_) + "] on), K = dg/d[q, z] (" + str(nq_) +
               " x " + str(ncol) + "), its " + count(entries.size(), "structural non-zero") +
               " in the compressed columns of " + name_ +
               "_stiff_colind and _stiff_row, lam[" + str(nz_) +
               "] the forces on the substructures at rest and dlam = dlam/d[q, z], dense "
               "column-major; each may be NULL. Returns 0.",
           "double t, const double *q, const double *p, const double *w, double *g, double *K, "
           "double *lam, double *dlam",
           w, true);
    return;
  }
  define("static_residual",
         "g[" + str(nq_) + "] = dV/dq - Q(t, q, q' = 0), the static residual at q[" +
             str(nq_) + "], and K = dg/dq, its " + count(entries.size(), "structural non-zero") +
             " in the compressed columns of " + name_ +
             "_stiff_colind and _stiff_row; either may be NULL. Returns 0.",
         "double t, const double *q, const double *p, const double *w, double *g, double *K",
         w);
}

void Emitter::fn_duration() {
  FunctionWriter w = writer("", 0, "x", false);  // called without w
  w.assign("*t_end", dag_.from(m_.duration));
  w.text("  return 0;\n");
  define("duration", "*t_end, the default end time of a run, from p[" +
                         str(m_.params.size()) + "] alone. Returns 0.",
         "const double *p, double *t_end", w);
}

void Emitter::fn_mass() {
  FunctionWriter w = writer("", 0, "q");
  w.text("  memset(M, 0, sizeof(double) * " + str(nq_ * nq_) + ");\n");
  for (int j = 0; j < nq_; ++j)
    for (int i = 0; i < nq_; ++i)
      if (!eq_.M[i][j].is_zero()) w.assign("M[" + str(i + j * nq_) + "]", dag_.from(eq_.M[i][j]));
  w.text("  return 0;\n");
  define(core("mass"),
         "M = the mass matrix at (t, q[" + str(nq_) + "]), dense " + str(nq_) + " x " +
             str(nq_) + " column-major. Returns 0.",
         "double t, const double *q, const double *p, const double *w, double *M", w, subs_);
}

void Emitter::fn_reports() {
  FunctionWriter w = writer("", 0, "x", false);  // called without w
  for (size_t i = 0; i < m_.reports.size(); ++i)
    w.assign("r[" + str(i) + "]", dag_.from(m_.reports[i].value));
  w.text("  return 0;\n");
  define("reports",
         "r[" + str(m_.reports.size()) + "], the reports listed above, from p[" +
             str(m_.params.size()) + "] alone. Returns 0.",
         "const double *p, double *r", w);
}

// Input k's table sits where w[input_base + k] says (bound by the runtime).
std::string Emitter::input_helper() const {
  if (m_.inputs.empty()) return "";
  return comment("input_value: the order-th derivative of input k at x, from the spline table at "
                 "w + w[" + str(input_base_) + " + k]; 0.0 when the caller bound none.") +
         "static double input_value(const double *w, int k, int order, double x) {\n"
         "  const long at = (long)w[" + str(input_base_) + " + k];\n"
         "  return at > 0 ? ttb_spline_eval(w + at, order, x) : 0.0;\n}\n\n";
}

// Runs last: every other function has named the parameter-level nodes it reads.
void Emitter::fn_precompute() {
  FunctionWriter w(
      dag_, *work_,
      [](const Node &n) { return n.op == Op::Param ? "p[" + str(n.index) + "]" : std::string("?"); },
      false);
  std::vector<int> slots;  // children before parents
  std::set<int> seen;
  std::function<void(int)> visit = [&](int node) {
    if (!seen.insert(node).second) return;
    for (int a : dag_[node].args) visit(a);
    if (work_->has(node)) slots.push_back(node);
  };
  for (int node : work_->nodes()) visit(node);
  for (int node : slots) w.assign_named("w[" + str(work_->at(node)) + "]", node);
  if (m0_) {
    const ExMatrix &M0 = eq_.low_rank ? eq_.M0 : eq_.M;
    std::vector<std::pair<int, int>> entries;
    for (int j = 0; j < nq_; ++j)
      for (int i = j; i < nq_; ++i)
        if (i == j || !M0[i][j].is_zero()) entries.push_back({i, j});
    std::map<std::pair<int, int>, int> at;
    w.text("  double m0[" + str(entries.size()) + "];\n");
    for (size_t k = 0; k < entries.size(); ++k) {
      at[entries[k]] = int(k);
      w.assign("m0[" + str(k) + "]", dag_.from(M0[entries[k].first][entries[k].second]));
    }
    w.text(m0_->factor(
               [&](int i, int j) {
                 auto it = at.find({i, j});
                 return it == at.end() ? std::string("0.0") : "m0[" + str(it->second) + "]";
               },
               [](int k) { return "w[" + str(k) + "]"; },
               [](int j) { return "return " + str(1 + j) + ";"; }),
           m0_->factor_operations());
  }
  w.text("  return 0;\n");
  std::string factor = !m0_           ? ""
                       : eq_.low_rank ? ", and M0 of M = M0 + V V^T as L D L^T"
                                      : ", and M = L D L^T";
  define("precompute",
         "w[" + std::string(kNwork) + "] from p[" + str(m_.params.size()) +
             "], once per parameter set: the values listed under Work above" + factor +
             (m_.inputs.empty() ? ". " : ", but not the input table offsets. ") +
             (m0_ ? "Returns 0, or 1 + k when " + std::string(eq_.low_rank ? "M0" : "M") +
                        " is not positive definite, k the coordinate whose pivot failed."
                  : "Returns 0."),
         "const double *p, double *w", w, subs_);
  if (subs_) functions_.back().code = rename_core(functions_.back().code, "precompute");
}


// The arrays every evaluation reads, for the comments.
std::string Emitter::inputs() const {
  return "x[" + str(2 * nq_) + "] = [q, q'], p[" + str(m_.params.size()) + "], w[" + kNwork +
         "] (read only).";
}

// When the accelerations, and so rhs, jac_x and jac_p, fail.
std::string Emitter::failure() const {
  if (full_)
    return "Returns 0, or 1 + k when the mass matrix is not positive definite at (t, q), k the "
           "coordinate whose pivot failed.";
  if (s_)
    return "Returns 0, or 1 + k when S = I + V^T M0^-1 V is not positive definite, k the first "
           "coordinate of the failing column of V.";
  return "Returns 0.";
}

std::string Emitter::fit_list() const {
  std::string r;
  for (size_t k = 0; k < fit_.size(); ++k)
    r += (k ? ", " : "") + m_.params[fit_[k]].name + " (p[" + str(fit_[k]) + "])";
  return r;
}

// Every index of p, x, y, the inputs, the reports and w, and what it holds.
std::string Emitter::legend() const {
  Legend l;
  l.push_back({"", "", "Parameters p[" + str(m_.params.size()) + "]:"});
  for (size_t i = 0; i < m_.params.size(); ++i) {
    const Param &p = m_.params[i];
    l.push_back({"p[" + str(i) + "]", p.name,
                 quoted(p.meaning) + with_unit(p.unit) + (p.fit ? ", fitted" : "")});
  }
  l.push_back({"", "", "States x[" + str(2 * nq_) + "] = [q, q']:"});
  for (int i = 0; i < nq_; ++i)
    l.push_back({"x[" + str(i) + "]", m_.coords[i].name,
                 with_unit(m_.coords[i].unit) + ", its velocity in x[" + str(nq_ + i) + "]"});
  if (!m_.outputs.empty()) l.push_back({"", "", "Outputs y[" + str(m_.outputs.size()) + "]:"});
  for (size_t i = 0; i < m_.outputs.size(); ++i) {
    const Output &o = m_.outputs[i];
    l.push_back({"y[" + str(i) + "]", o.name,
                 with_unit(o.unit) + (o.relative ? ", as change from its initial value" : "")});
  }
  if (!m_.inputs.empty()) l.push_back({"", "", "Inputs k, functions of position:"});
  for (size_t k = 0; k < m_.inputs.size(); ++k) {
    const Input &in = m_.inputs[k];
    l.push_back({str(k), in.name, quoted(in.meaning) + with_unit(in.unit)});
  }
  if (!m_.reports.empty()) l.push_back({"", "", "Reports r[" + str(m_.reports.size()) + "]:"});
  for (size_t i = 0; i < m_.reports.size(); ++i)
    l.push_back({"r[" + str(i) + "]", m_.reports[i].name, with_unit(m_.reports[i].unit)});
  work_legend(l);
  return format(l);
}

// The slots of w: the mass factor, the input table offsets, and each value of
// the parameters alone that the functions read instead of computing it.
void Emitter::work_legend(Legend &l) const {
  l.push_back({"", "", "Work w[" + str(work_->end()) + "], filled by " + name_ +
                           "_precompute from p, read by every other function:"});
  if (m0_) {
    int n = m0_->n(), nl = m0_->size() - 2 * n;
    std::string of = eq_.low_rank ? "M0 = L D L^T" : "M = L D L^T";
    if (nl > 0)
      l.push_back({range(0, nl), "", "L of " + of + ", below the diagonal, column by column"});
    l.push_back({range(nl, n), "", "d of " + of + ", by coordinate"});
    l.push_back({range(nl + n, n), "", "1 / d"});
  }
  for (size_t k = 0; k < m_.inputs.size(); ++k)
    l.push_back({range(input_base_ + int(k), 1), "",
                 "offset in w of input " + str(k) + "'s table (" + m_.inputs[k].name +
                     "), set by the caller; 0 for none"});
  std::function<std::string(const Node &)> name = [&](const Node &n) {
    return n.op == Op::Param ? m_.params[n.index].name : std::string("?");
  };
  for (int node : work_->nodes())
    l.push_back({range(work_->at(node), 1), "", describe(dag_, node, name, 60)});
}

std::string Emitter::header(const std::string &hash) const {
  std::string n = name_, c;
  c += "/* Generated by ttbgen from " + c_string(m_.source) + " (sources " + hash + "). Do not edit. */\n";
  c += "#ifndef TTB_GENERATED_" + n + "_H\n#define TTB_GENERATED_" + n + "_H\n";
  c += "#include \"ttb_model.h\"\n\n";
  const std::pair<std::string, std::pair<size_t, std::string>> sizes[] = {
      {"NQ", {size_t(total_nq()), "coordinates q"}},
      {"NX", {size_t(2 * total_nq()), "states x = [q, q']"}},
      {"NP", {m_.params.size(), "parameters p"}},
      {"NFIT", {fit_.size(), "fitted parameters, the columns of jac_p"}},
      {"NY", {m_.outputs.size(), "outputs y"}},
      {"NINPUT", {m_.inputs.size(), "inputs, functions of position bound as tables in w"}},
      {"NREPORT", {m_.reports.size(), "reports r"}},
      {"NWORK", {size_t(total_nwork()), "doubles of w that precompute fills"}},
      {"NNZ_JAC_X", {jac_pattern_.row.size(), "structural non-zeros of jac_x"}},
      {"NNZ_STIFF", {stiff_pattern_.row.size(), "structural non-zeros of K in static_residual"}}};
  size_t width = 0;
  for (const auto &[macro, value] : sizes)
    width = std::max(width, (n + "_" + macro + " " + str(long(value.first))).size());
  for (const auto &[macro, value] : sizes) {
    std::string define = n + "_" + macro + " " + str(long(value.first));
    c += "#define " + define + std::string(width - define.size(), ' ') + "  /* " + value.second +
         " */\n";
  }
  c += "\nextern const ttb_model " + n + "_model;\n\n";
  c += "/* The functions, documented in " + n + ".c and runtime/ttb_model.h. */\n";
  for (const char *fn : kFunctions)
    if (prototypes_.count(fn)) c += prototypes_.at(fn) + ";\n";
  c += "\n#endif\n";
  return c;
}

std::string Emitter::descriptor(const std::string &hash) {
  std::string n = name_;
  std::string c = comment("The descriptor through which the runtime knows the model "
                          "(runtime/ttb_model.h), and its tables.");
  auto names = [&](const std::string &what, auto get, size_t count) {
    std::vector<std::string> v;
    for (size_t i = 0; i < count; ++i) v.push_back(get(i));
    return c_array("char *const", n + "_" + what, v, c_string, false);
  };
  size_t np = m_.params.size(), ny = m_.outputs.size();
  if (!subs_) {  // else filled at load (subsys_glue)
    c += names("coord_names", [&](size_t i) { return m_.coords[i].name; }, size_t(nq_));
    c += names("coord_units", [&](size_t i) { return m_.coords[i].unit; }, size_t(nq_));
    c += names("coord_descr", [&](size_t i) { return m_.coords[i].meaning; }, size_t(nq_));
  }
  c += names("param_names", [&](size_t i) { return m_.params[i].name; }, np);
  c += names("param_units", [&](size_t i) { return m_.params[i].unit; }, np);
  c += names("param_descr", [&](size_t i) { return m_.params[i].meaning; }, np);
  std::vector<double> defaults;
  for (const Param &p : m_.params) defaults.push_back(p.value);
  c += c_array("double", n + "_param_defaults", defaults, c_number, false);
  c += c_array("int", n + "_fit_params", fit_, [](int v) { return str(v); });
  c += names("output_names", [&](size_t i) { return m_.outputs[i].name; }, ny);
  c += names("output_units", [&](size_t i) { return m_.outputs[i].unit; }, ny);
  std::vector<int> rel;
  for (const Output &o : m_.outputs) rel.push_back(o.relative);
  c += c_array("int", n + "_output_relative", rel, [](int v) { return str(v); });
  std::vector<int> event;
  for (const Output &o : m_.outputs) event.push_back(o.event);
  c += c_array("int", n + "_output_event", event, [](int v) { return str(v); });
  auto sparsity = [&](const std::string &what, const Sparse &s) {
    std::string head = "static const ttb_sparsity " + n + "_" + what + "_sparsity = {";
    std::string values = str(s.nrow) + ", " + str(s.ncol) + ", " + n + "_" + what + "_colind, " +
                         n + "_" + what + "_row};\n";
    return head + (head.size() + values.size() <= kWidth + 1 ? "" : "\n    ") + values;
  };
  if (!subs_) {  // else the whole model's patterns are built at load (subsys_glue)
    c += c_array("int", n + "_stiff_colind", stiff_pattern_.colind, [](int v) { return str(v); });
    c += c_array("int", n + "_stiff_row", stiff_pattern_.row, [](int v) { return str(v); });
    c += sparsity("stiff", stiff_pattern_);
    c += sparsity("jac", jac_pattern_);
  }
  const char *kinds[] = {"TTB_MASS_CONSTANT", "TTB_MASS_TIME", "TTB_MASS_STATE"};
  c += names("input_names", [&](size_t i) { return m_.inputs[i].name; }, m_.inputs.size());
  c += names("input_units", [&](size_t i) { return m_.inputs[i].unit; }, m_.inputs.size());
  c += names("input_descr", [&](size_t i) { return m_.inputs[i].meaning; }, m_.inputs.size());
  c += names("report_names", [&](size_t i) { return m_.reports[i].name; }, m_.reports.size());
  c += names("report_units", [&](size_t i) { return m_.reports[i].unit; }, m_.reports.size());
  c += names("arg_names", [&](size_t i) { return m_.args[i].name; }, m_.args.size());
  std::vector<double> arg_values;
  for (const Arg &a : m_.args) arg_values.push_back(a.value);
  c += c_array("double", n + "_arg_values", arg_values, c_number, false);
  c += names("arg_descr", [&](size_t i) { return m_.args[i].meaning; }, m_.args.size());
  auto field = [&](const std::string &f, const std::string &v) { c += "  ." + f + " = " + v + ",\n"; };
  auto own = [&](const std::string &f) { field(f, n + "_" + f); };
  c += "const ttb_model " + n + "_model = {\n";
  field("abi", "TTB_MODEL_ABI");
  field("name", c_string(n));
  field("source", c_string(m_.source));
  field("hash", c_string(hash));
  field("nq", str(total_nq()));
  field("nx", str(2 * total_nq()));
  field("np", str(np));
  field("nfit", str(fit_.size()));
  field("ny", str(ny));
  field("nwork", str(total_nwork()));
  field("mass_kind", kinds[int(eq_.mass_kind)]);
  field("mass_rank", str(rank_));
  for (const char *f : {"coord_names", "coord_units", "coord_descr"})
    field(f, (subs_ ? "(const char *const *)" : "") + n + "_" + f);
  for (const char *f : {"param_names", "param_units", "param_descr",
                        "param_defaults", "fit_params", "output_names", "output_units",
                        "output_relative", "output_event", "input_names", "input_units", "input_descr", "report_names",
                        "report_units"})
    own(f);
  field("narg", str(m_.args.size()));
  for (const char *f : {"arg_names", "arg_values", "arg_descr"}) own(f);
  field("ninput", str(m_.inputs.size()));
  field("input_base", str(input_base_));
  field("nreport", str(m_.reports.size()));
  field("jac_x_sparsity", "&" + n + "_jac_sparsity");
  field("stiff_sparsity", "&" + n + "_stiff_sparsity");
  for (const char *f : kFunctions) field(f, prototypes_.count(f) ? n + "_" + f : "0");
  c += "};\n";
  return c;
}

// Where each field point is: pos[k] = x_k(t), from t and the parameters.
void Emitter::fn_positions() {
  FunctionWriter w = writer();
  for (int k = 0; k < nz_; ++k) w.assign("pos[" + str(k) + "]", dag_.from(m_.points[k].x));
  w.text("  return 0;\n");
  define("core_positions",
         "pos[" + str(nz_) + "], the positions [m] of the field points at t. Returns 0.",
         "double t, const double *p, const double *w, double *pos", w, true);
}

// The properties of each substructure, ttb_sub_props laid out as doubles.
void Emitter::fn_props() {
  FunctionWriter w = writer();
  for (size_t s = 0; s < m_.subs.size(); ++s)
    for (int j = 0; j < kSubProps; ++j) {
      const ex &e = m_.subs[s].props[j];
      if (!e.is_zero()) w.assign("props[" + str(long(s) * kSubProps + j) + "]", dag_.from(e));
    }
  w.text("  return 0;\n");
  define("core_props",
         "props[" + str(long(m_.subs.size()) * kSubProps) + "]: each substructure's ttb_sub_props "
         "as doubles, from p; the caller zeroes it first. Returns 0.",
         "const double *p, const double *w, double *props", w, true);
}

// The composer's description of the model and the descriptor's functions,
// each handing its work to ttb_subsys.h.
std::string Emitter::subsys_glue() {
  std::string n = name_, c;
  long nsubdof = 0;
  c += comment("The substructures' layouts (ttb_substructure.h), in numbers.");
  c += "static const ttb_sub_spec " + n + "_specs[" + str(m_.subs.size()) + "] = {\n";
  for (const Substructure &sb : m_.subs) {
    const ttb_sub_spec &sp = sb.spec;
    auto list = [](const double *v, int k) {
      std::string r = "{";
      for (int i = 0; i < k; ++i) r += (i ? ", " : "") + c_number(v[i]);
      return r + (k ? "}" : "0}");
    };
    c += "    {.kind = " + str(sp.kind) + ", .x_a = " + c_number(sp.x_a) + ", .x_b = " +
         c_number(sp.x_b) + ", .l_s = " + c_number(sp.l_s) + ", .sleeper_offset = " +
         c_number(sp.sleeper_offset) + ",\n     .rail_per_bay = " + str(sp.rail_per_bay) +
         ", .ends = " + str(sp.ends) + ", .elements = " + str(sp.elements) + ", .ninner = " +
         str(sp.ninner) + ", .inner = " + list(sp.inner, sp.ninner) + ", .ndeck = " +
         str(sp.ndeck) + (sp.kind == TTB_SUB_TRACK2 ? ", .b_r = " + c_number(sp.b_r) +
                                  ", .b_b = " + c_number(sp.b_b) : std::string()) +
         ",\n     .deck = {";
    for (int d = 0; d < sp.ndeck; ++d)
      c += std::string(d ? ", " : "") + "{" + c_number(sp.deck[d].from) + ", " +
           c_number(sp.deck[d].to) + ", " + str(sp.deck[d].ninner) + ", " +
           list(sp.deck[d].inner, sp.deck[d].ninner) + ", " + str(sp.deck[d].layout) + "}";
    c += std::string(sp.ndeck ? "" : "{0}") + "}},\n";
    nsubdof += sb.ndof;
  }
  c += "};\n\n";
  c += comment("The field points: substructure, line, x-derivative, time derivative.");
  c += "static const ttb_subsys_point " + n + "_points[" + str(std::max(1, nz_)) + "] = {";
  for (int k = 0; k < nz_; ++k) {
    const FieldPoint &pt = m_.points[k];
    c += std::string(k ? ", " : "") + (k % 4 == 0 ? "\n    " : "") + "{" + str(pt.sub) + ", " +
         str(pt.line) + ", " + str(pt.order) + ", " + str(pt.torder) + "}";
  }
  c += std::string(nz_ ? "" : "{0, 0, 0, 0}") + "};\n\n";
  long nq = nq_ + nsubdof;
  c += comment("Filled when the model is loaded (ttb_subsys_init): names of every coordinate, "
               "the patterns of the whole model's Jacobians.");
  c += "static const char *" + n + "_coord_names[" + str(nq) + "], *" + n + "_coord_units[" +
       str(nq) + "], *" + n + "_coord_descr[" + str(nq) + "];\n";
  c += "static ttb_sparsity " + n + "_jac_sparsity, " + n + "_stiff_sparsity;\n";
  auto sparsity = [&](const std::string &what, const Sparse &sp) {
    return "static const ttb_sparsity " + n + "_core_" + what + " = {" + str(sp.nrow) + ", " +
           str(sp.ncol) + ", " + n + "_" + what + "_colind, " + n + "_" + what + "_row};\n";
  };
  c += c_array("int", n + "_stiff_colind", stiff_pattern_.colind, [](int v) { return str(v); });
  c += c_array("int", n + "_stiff_row", stiff_pattern_.row, [](int v) { return str(v); });
  c += c_array("int", n + "_lam_jac_colind", lam_jac_pattern_.colind, [](int v) { return str(v); });
  c += c_array("int", n + "_lam_jac_row", lam_jac_pattern_.row, [](int v) { return str(v); });
  c += c_array("int", n + "_lam_stiff_colind", lam_stiff_pattern_.colind, [](int v) { return str(v); });
  c += c_array("int", n + "_lam_stiff_row", lam_stiff_pattern_.row, [](int v) { return str(v); });
  c += sparsity("jac", jac_pattern_) + sparsity("stiff", stiff_pattern_) +
       sparsity("lam_jac", lam_jac_pattern_) + sparsity("lam_stiff", lam_stiff_pattern_) + "\n";
  auto names = [&](const std::string &what, auto get) {
    std::vector<std::string> v;
    for (int i = 0; i < nq_; ++i) v.push_back(get(i));
    return c_array("char *const", n + "_core_" + what, v, c_string, false);
  };
  c += names("coord_names", [&](int i) { return m_.coords[i].name; });
  c += names("coord_units", [&](int i) { return m_.coords[i].unit; });
  c += names("coord_descr", [&](int i) { return m_.coords[i].meaning; });
  c += "static ttb_subsys " + n + "_subsys = {\n";
  c += "    .ng = " + str(nq_) + ", .nz = " + str(nz_) + ", .nsub = " + str(m_.subs.size()) +
       ", .nq = " + str(nq) + ", .core_nwork = " + str(work_->end()) + ",\n";
  c += "    .specs = " + n + "_specs, .points = " + n + "_points,\n";
  c += "    .core_names = " + n + "_core_coord_names, .core_units = " + n + "_core_coord_units, "
       ".core_descr = " + n + "_core_coord_descr,\n";
  c += "    .core_jac = &" + n + "_core_jac, .core_stiff = &" + n + "_core_stiff,\n";
  c += "    .lam_jac = &" + n + "_core_lam_jac, .lam_stiff = &" + n + "_core_lam_stiff,\n";
  for (const char *f : {"precompute", "props", "positions", "rhs", "jac_x", "outputs", "mass", "static"})
    c += std::string("    .core_") + f + " = " + n + "_core_" + f + ",\n";
  if (!fit_.empty()) {
    c += "    .nfit = " + str(fit_.size()) + ", .ny = " + str(m_.outputs.size()) + ",\n";
    for (const char *f : {"jac_p", "outputs_jac", "static_jac_p"})
      c += std::string("    .core_") + f + " = " + n + "_core_" + f + ",\n";
  }
  c += "    .coord_names = " + n + "_coord_names, .coord_units = " + n + "_coord_units, "
       ".coord_descr = " + n + "_coord_descr,\n";
  c += "    .jac = &" + n + "_jac_sparsity, .stiff = &" + n + "_stiff_sparsity};\n\n";
  c += "__attribute__((constructor)) static void " + n + "_load(void) { ttb_subsys_init(&" + n +
       "_subsys); }\n";
  c += "__attribute__((destructor)) static void " + n + "_unload(void) { ttb_subsys_free(&" + n +
       "_subsys); }\n\n";
  struct Glue {
    const char *fn, *params, *args;
  };
  const Glue glue[] = {
      {"precompute", "const double *p, double *w", "p, w"},
      {"rhs", "double t, const double *x, const double *p, const double *w, double *xdot",
       "t, x, p, w, xdot"},
      {"jac_x",
       "double t, const double *x, const double *p, const double *w, double *xdot, double *jac",
       "t, x, p, w, xdot, jac"},
      {"outputs",
       "double t, const double *x, const double *xdot, const double *p, const double *w, double *y",
       "t, x, xdot, p, w, y"},
      {"mass", "double t, const double *q, const double *p, const double *w, double *M",
       "t, q, p, w, M"},
      {"static_residual",
       "double t, const double *q, const double *p, const double *w, double *g, double *K",
       "t, q, p, w, g, K"}};
  c += comment("The descriptor's functions: the whole model, vehicle and substructures, "
               "composed by ttb_subsys.h from the core above and the sparse kernels.");
  const Glue fit_glue[] = {
      {"jac_p", "double t, const double *x, const double *p, const double *w, double *jac",
       "t, x, p, w, jac"},
      {"outputs_jac",
       "double t, const double *x, const double *xdot, const double *p, const double *w, "
       "double *Jx, double *Ja, double *Jp",
       "t, x, xdot, p, w, Jx, Ja, Jp"},
      {"static_jac_p", "double t, const double *q, const double *p, const double *w, double *G",
       "t, q, p, w, G"}};
  std::vector<Glue> all(std::begin(glue), std::end(glue));
  if (!fit_.empty()) all.insert(all.end(), std::begin(fit_glue), std::end(fit_glue));
  for (const Glue &g : all) {
    std::string proto = prototype("int " + n + "_" + g.fn, g.params);
    prototypes_[g.fn] = proto;
    c += proto + " {\n  return ttb_subsys_" + g.fn + "(&" + n + "_subsys, " + g.args + ");\n}\n";
  }
  return c + "\n";
}

EmittedModel Emitter::run(const std::string &hash) {
  std::string helpers = mass_helpers();
  fn_accelerations();
  fn_rhs();
  fn_jac_x();
  if (!fit_.empty()) fn_jac_p();
  fn_outputs();
  fn_mass();
  fn_static();
  if (!subs_ || !fit_.empty()) fn_outputs_jac();
  if (!fit_.empty()) fn_static_jac_p();
  if (subs_) {
    fn_positions();
    fn_props();
  }
  if (!m_.reports.empty()) fn_reports();
  if (m_.has_duration) fn_duration();
  fn_precompute();  // last: the others have named the work slots; first in the file
  std::rotate(functions_.begin(), functions_.end() - 1, functions_.end());
  std::string fns = input_helper() + helpers;
  for (Function &f : functions_) {
    for (size_t at = f.doc.find(kNwork); at != std::string::npos; at = f.doc.find(kNwork, at))
      f.doc.replace(at, std::string(kNwork).size(), str(work_->end()));
    fns += comment(f.doc) + f.code;
  }
  if (subs_) fns += subsys_glue();
  EmittedModel out;
  out.nwork = total_nwork();
  out.operations = ops_;
  out.header = header(hash);
  std::string &c = out.source;
  c += "/* Generated by ttbgen from " + c_string(m_.source) + " (sources " + hash + "). Do not edit.\n";
  c += "   " + count(nq_, "coordinate") + ", " + count(2 * nq_, "state") + ", " +
       count(m_.params.size(), "parameter") + ", " + count(m_.outputs.size(), "output") + ", " +
       count(out.nwork, "work value") + ".\n";
  c += "   Mass matrix: " + std::string(ttb_mass_kind_name(ttb_mass_kind(eq_.mass_kind)));
  c += rank_ ? ", solved as M0 + V V^T with " + str(rank_) + " columns. */\n"
             : (full_ ? ", factorised at every evaluation. */\n" : ", factorised once. */\n");
  c += legend();
  c += "#include <math.h>\n#include <string.h>\n\n#include \"" + name_ + ".h\"\n";
  if (!m_.inputs.empty()) c += "#include \"ttb_spline.h\"\n";
  if (subs_) c += "#include \"ttb_subsys.h\"\n";
  c += "\n";
  c += comment("The pattern of jac_x, dF/dx (" + str(2 * nq_) + " x " + str(2 * nq_) +
               "), in compressed columns: the rows of column j are "
               "row[colind[j] .. colind[j + 1]).");
  c += c_array("int", name_ + "_jac_colind", jac_pattern_.colind, [](int v) { return str(v); });
  c += c_array("int", name_ + "_jac_row", jac_pattern_.row, [](int v) { return str(v); });
  c += tables_ + "\n" + fns + descriptor(hash);
  return out;
}

}  // namespace

EmittedModel emit_model(const Model &m, const Equations &eq, const std::string &hash) {
  return Emitter(m, eq).run(hash);
}

}  // namespace ttb
