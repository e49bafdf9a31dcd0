#include "lagrange.h"

#include <algorithm>
#include <map>

#include "errors.h"
#include "functions.h"

namespace ttb {
using namespace GiNaC;

// Every derivative below is taken term by term and only by the symbols the
// term holds (symbols.h): a spring touches two or three coordinates, a
// wheel's contact a wheelset and the modes under it, so the cost is the size
// of the model times the few coordinates per term, not the number of
// coordinates times the size of the whole energy.

namespace {

// Sums collected term by term into entries (i) or (i, j), built once at the end.
class SparseVector {
 public:
  void add(int i, const ex &term) {
    if (!term.is_zero()) parts_[i].push_back(term);
  }
  // Entry i of a dense vector of n: the sums.
  std::vector<ex> dense(size_t n) const {
    std::vector<ex> v(n, ex(0));
    for (const auto &[i, terms] : parts_) v[i] = sum_of(terms);
    return v;
  }

 private:
  std::map<int, exvector> parts_;
};

class SparseMatrix {
 public:
  void add(int i, int j, const ex &term) {
    if (!term.is_zero()) parts_[{i, j}].push_back(term);
  }
  ExMatrix dense(size_t n) const {
    ExMatrix A(n, std::vector<ex>(n, ex(0)));
    for (const auto &[ij, terms] : parts_) A[ij.first][ij.second] = sum_of(terms);
    return A;
  }
  // The entries as sums, by (i, j).
  std::map<std::pair<int, int>, ex> sums() const {
    std::map<std::pair<int, int>, ex> s;
    for (const auto &[ij, terms] : parts_) s[ij] = sum_of(terms);
    return s;
  }

 private:
  std::map<std::pair<int, int>, exvector> parts_;
};

bool has_velocity(const Model &m, const ex &e) { return m.symbols.holds(e, {SymKind::Qd}); }

bool is_parameter_only(const Model &m, const ex &e) {
  return !m.symbols.holds(e, {SymKind::Time, SymKind::Q, SymKind::Qd, SymKind::Qdd});
}

// The kinetic energy read as a sum of c * e^2 with e linear in q' (rank-one
// terms) and whatever is not of that form (general terms).
struct KineticSplit {
  std::vector<std::pair<ex, ex>> squares;  // (c, e)
  std::vector<ex> general;
};

void split_kinetic(const Model &m, const ex &e, const ex &coeff, KineticSplit &out) {
  if (!has_velocity(m, e)) {  // no part in M, but maybe in the forces
    out.general.push_back(coeff * e);
    return;
  }
  if (is_a<add>(e)) {
    for (size_t i = 0; i < e.nops(); ++i) split_kinetic(m, e.op(i), coeff, out);
    return;
  }
  if (is_a<mul>(e)) {
    ex rest = 1, moving;
    int n_moving = 0;
    for (size_t i = 0; i < e.nops(); ++i) {
      if (has_velocity(m, e.op(i))) {
        moving = e.op(i);
        ++n_moving;
      } else {
        rest *= e.op(i);
      }
    }
    if (n_moving == 1) {
      split_kinetic(m, moving, coeff * rest, out);
      return;
    }
  }
  if (is_a<power>(e) && e.op(1).is_equal(2) && at_most_degree_in_velocities(m, e.op(0), 1) &&
      !has_velocity(m, coeff)) {
    out.squares.push_back({coeff, e.op(0)});
    return;
  }
  out.general.push_back(coeff * e);
}

// d^2 T / dq'_i dq'_j of every term of T into M.
void add_hessian(const Model &m, const ex &T, SparseMatrix &M) {
  for (const ex &term : terms_of(T))
    for (int i : m.symbols.in(term, SymKind::Qd)) {
      ex pi = term.diff(m.coords[i].qd);
      for (int j : m.symbols.in(pi, SymKind::Qd)) M.add(i, j, pi.diff(m.coords[j].qd));
    }
}

// de/dt with the coordinates moving (q' terms only: e holds no q'').
ex total_derivative(const Model &m, const ex &e) {
  ex r = 0;
  for (const SymRef &s : m.symbols.in(e)) {
    if (s.kind == SymKind::Time) r += e.diff(m.t);
    if (s.kind == SymKind::Q) r += e.diff(m.coords[s.index].q) * m.coords[s.index].qd;
  }
  return r;
}

// The coordinates whose q or q' an expression holds.
std::vector<int> coordinates_in(const Model &m, const ex &e) {
  std::vector<int> out;
  for (const SymRef &s : m.symbols.in(e))
    if (s.kind == SymKind::Q || s.kind == SymKind::Qd) out.push_back(s.index);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Decide M0 + V V^T: every general term must be constant, and the rank small.
void find_low_rank(const Model &m, const KineticSplit &split, Equations &eq) {
  size_t n = m.coords.size();
  SparseMatrix M0;
  std::vector<std::vector<ex>> V;
  for (const ex &g : split.general) {
    SparseMatrix H;
    add_hessian(m, g, H);
    for (const auto &[ij, Hij] : H.sums()) {
      if (!is_parameter_only(m, Hij)) return;  // a general varying term: full solve
      M0.add(ij.first, ij.second, Hij);
    }
  }
  for (const auto &[c, e] : split.squares) {
    std::vector<int> nz = m.symbols.in(e, SymKind::Qd);
    std::vector<ex> a(n, ex(0));
    bool constant = is_parameter_only(m, c);
    for (int i : nz) {
      a[i] = e.diff(m.coords[i].qd);
      constant = constant && is_parameter_only(m, a[i]);
    }
    if (constant) {
      for (int i : nz)
        for (int j : nz)
          if (!a[i].is_zero() && !a[j].is_zero()) M0.add(i, j, 2 * c * a[i] * a[j]);
    } else {
      ex s = sqrt(2 * c);
      for (int i : nz) a[i] = a[i].is_zero() ? ex(0) : s * a[i];
      V.push_back(a);
    }
  }
  if (V.empty() || 2 * V.size() > n) return;
  eq.low_rank = true;
  eq.M0 = M0.dense(n);
  eq.V = V;
}

// -(d/dt dT/dq'_i - dT/dq_i) without the q'' terms, for T = c e^2 with
// e = a . q' + b:  dT/dq'_i = 2 c e a_i, so the part is
//   -2 c a_i de/dt|_(q''=0) - 2 c e (da_i/dt - de/dq_i) - 2 (dc/dt) e a_i + (dc/dq_i) e^2.
// For the velocity of a point (e = dr/dt) the middle bracket vanishes, and
// the whole is a_i times one scalar: the moving-mass force stays O(n).
void add_square_forces(const Model &m, const ex &c, const ex &e, SparseVector &f) {
  ex edot = total_derivative(m, e);  // q' terms only: e has no q''
  ex cdot = total_derivative(m, c);
  std::vector<int> touched = coordinates_in(m, e);
  for (int i : coordinates_in(m, c)) touched.push_back(i);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (int i : touched) {
    const Coord &ci = m.coords[i];
    ex a = e.diff(ci.qd);
    ex h = total_derivative(m, a) - e.diff(ci.q);
    if (!h.is_zero() && h.expand().is_zero()) h = 0;
    ex fi = -2 * c * a * edot - 2 * c * e * h - 2 * cdot * e * a + c.diff(ci.q) * pow(e, 2);
    f.add(i, fi);
  }
}

// The same part for any kinetic energy: -(d/dt dT/dq'_i - dT/dq_i)|_(q''=0).
void add_general_forces(const Model &m, const ex &T, SparseVector &f) {
  for (const ex &term : terms_of(T))
    for (int i : coordinates_in(m, term)) {
      const Coord &ci = m.coords[i];
      ex pi = term.diff(ci.qd);
      f.add(i, term.diff(ci.q) - total_derivative(m, pi));
    }
}

}  // namespace

std::vector<ex> state_symbols(const Model &m) {
  std::vector<ex> x;
  for (const Coord &c : m.coords) x.push_back(c.q);
  for (const Coord &c : m.coords) x.push_back(c.qd);
  return x;
}

Equations derive(const Model &m) {
  Equations eq;
  eq.model = &m;
  size_t n = m.coords.size();
  SparseMatrix M;
  for (const KineticTerm &k : m.kinetic) add_hessian(m, k.value, M);
  eq.M = M.dense(n);

  // f = Q - dV/dq - dD/dq' + the kinetic forces; g = dV/dq - Q(q' = 0).
  SparseVector f, g;
  for (size_t i = 0; i < n; ++i) f.add(int(i), m.Q[i]);
  for (const ex &V : m.V)
    for (const ex &term : terms_of(V))
      for (int i : m.symbols.in(term, SymKind::Q)) {
        ex dV = term.diff(m.coords[i].q);
        f.add(i, -dV);
        g.add(i, dV);
      }
  for (const ex &D : m.D)
    for (const ex &term : terms_of(D))
      for (int i : m.symbols.in(term, SymKind::Qd)) f.add(i, -term.diff(m.coords[i].qd));
  exmap at_rest;
  for (const Coord &c : m.coords) at_rest[c.qd] = 0;
  for (const FieldPoint &pt : m.points)
    if (pt.torder > 0) at_rest[pt.sym] = 0;
  for (size_t i = 0; i < n; ++i)
    if (!m.Q[i].is_zero()) g.add(int(i), -m.Q[i].subs(at_rest, subs_options::no_pattern));

  // The forces on the substructures at their field points.
  SparseVector lam, lamS;
  for (size_t k = 0; k < m.points.size(); ++k)
    if (!m.point_loads[k].is_zero()) {
      lam.add(int(k), m.point_loads[k]);
      lamS.add(int(k), m.point_loads[k].subs(at_rest, subs_options::no_pattern));
    }
  for (const ex &V : m.V)
    for (const ex &term : terms_of(V))
      for (int k : m.symbols.in(term, SymKind::Field)) {
        ex dV = term.diff(m.points[k].sym);
        lam.add(k, -dV);
        lamS.add(k, -dV);
      }
  for (const ex &D : m.D)
    for (const ex &term : terms_of(D))
      for (int k : m.symbols.in(term, SymKind::Field))
        if (m.points[k].torder == 1) lam.add(k, -term.diff(m.points[k].sym));
  eq.lam = lam.dense(m.points.size());
  eq.lamS = lamS.dense(m.points.size());

  KineticSplit split;
  for (const KineticTerm &k : m.kinetic) split_kinetic(m, k.value, 1, split);
  // c e^2 = c (-e)^2: e expanded (how GiNaC groups it follows memory
  // addresses), with the sign whose stable hash is positive, in a fixed order.
  for (auto &sq : split.squares) {
    sq.second = sq.second.expand();
    if (stable_hash(sq.second).sign < 0) sq.second = (-sq.second).expand();
  }
  auto key = [](const std::pair<ex, ex> &sq) {
    return std::make_pair(stable_hash(sq.second).hash, stable_hash(sq.first).hash);
  };
  std::sort(split.squares.begin(), split.squares.end(),
            [&](const auto &a, const auto &b) { return key(a) < key(b); });
  for (const auto &[c, e] : split.squares) add_square_forces(m, c, e, f);
  for (const ex &gen : split.general) add_general_forces(m, gen, f);
  eq.f = f.dense(n);
  eq.g = g.dense(n);

  bool time = false, state = false;
  for (auto &row : eq.M)
    for (auto &Mij : row) {
      if (Mij.is_zero()) continue;
      time = time || m.symbols.holds(Mij, {SymKind::Time});
      state = state || m.symbols.holds(Mij, {SymKind::Q});
    }
  eq.mass_kind = state ? MassKind::State : time ? MassKind::Time : MassKind::Constant;
  if (eq.mass_kind != MassKind::Constant) find_low_rank(m, split, eq);

  for (size_t i = 0; i < n; ++i) {
    exvector r{-eq.f[i]};
    for (size_t j = 0; j < n; ++j)
      if (!eq.M[i][j].is_zero()) r.push_back(eq.M[i][j] * m.coords[j].qdd);
    eq.R.push_back(sum_of(r));
  }
  return eq;
}

}  // namespace ttb
