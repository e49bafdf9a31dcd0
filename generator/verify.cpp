#include "verify.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <sstream>

#include "blame.h"
#include "errors.h"
#include "cwriter.h"
#include "functions.h"
#include "progress.h"
#include "ttb_dense.h"
#include "ttb_instance.h"
#include "ttb_model.h"
#include "ttb_paths.h"
#include "ttb_spawn.h"
#include "ttb_spline.h"
#include "ttb_substructure.h"

namespace ttb {
using namespace GiNaC;

void compile_shared(const std::string &c_file, const std::string &so_file,
                    const std::string &include_dir, const std::string &kernels) {
  const char *cc = std::getenv("CC");
  std::string dir = c_file.substr(0, c_file.find_last_of('/') + 1), log = so_file + ".log";
  // gnu99: ISO C99 with the GNU extensions, among them no trigraphs. -pipe:
  // no assembly file between the compiler's passes to be left behind.
  std::vector<std::string> args = {cc && *cc ? cc : "cc", "-std=gnu99", "-O2", "-fPIC", "-shared", "-pipe",
                                   "-I", include_dir, "-I", dir.empty() ? "." : dir,
                                   "-o", so_file, c_file};
  if (!kernels.empty()) {  // its own copy, bound inside the object (-Bsymbolic)
    if (access(kernels.c_str(), R_OK) != 0)
      throw Error("the model holds a substructure, but the kernels it links, " + kernels +
                  ", are not there (a build or install without lib/)");
    args.push_back(kernels);
    args.push_back("-Wl,-Bsymbolic");
  }
  args.push_back("-lm");
  std::vector<char *> argv;
  for (std::string &a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ttb_child child;
  ttb_error err;
  int rc = ttb_spawn(&child, argv.data(), log.c_str(), 0, &err);
  if (rc == 0) rc = ttb_spawn_wait(&child, "the C compiler", &err);
  std::ifstream in(log);
  std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(log.c_str());
  if (rc != 0) throw Error(std::string(err.msg) + " on " + c_file + ":\n" + output);
}

namespace {

double value_of(const ex &e, const exmap &at) {
  ex v = e.subs(at, subs_options::no_pattern).evalf();
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
    throw Error("internal: cannot evaluate " + to_text(e) + " numerically");
  return ex_to<numeric>(v).to_double();
}

// Solves A y = b (LU with partial pivoting, ttb_dense.h).
std::vector<double> dense_solve(const std::vector<std::vector<double>> &A, std::vector<double> b) {
  int n = int(b.size());
  std::vector<double> a(size_t(n) * n), colmax(n, 0.0);
  std::vector<int> piv(n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      a[i + size_t(j) * n] = A[i][j];
      colmax[j] = std::max(colmax[j], std::fabs(A[i][j]));
    }
  if (ttb_lu_factor(n, a.data(), piv.data(), colmax.data(), 0.0) >= 0)
    throw Error("the mass matrix is singular at a verification point");
  ttb_lu_solve(n, a.data(), piv.data(), b.data());
  return b;
}

// "at t = 0.25", where a verification point lies, for messages.
std::string at_time(double t) {
  std::ostringstream s;
  s.precision(6);
  s << "at t = " << t;
  return s.str();
}

// got against want, each entry to rtol of itself plus 1e-6 of the largest;
// throws naming the entry and where.
void check_close(const std::string &what, const std::vector<double> &got,
                 const std::vector<double> &want, double rtol, const std::string &where) {
  double scale = 0;
  for (double v : want) scale = std::max(scale, std::fabs(v));
  for (size_t i = 0; i < got.size(); ++i) {
    double err = std::fabs(got[i] - want[i]);
    if (!(err <= rtol * (std::fabs(want[i]) + 1e-6 * scale) + 1e-300)) {
      std::ostringstream s;
      s.precision(17);
      s << "verification failed: " << what << "[" << i << "] " << where << ": emitted " << got[i]
        << ", reference " << want[i];
      throw Error(s.str());
    }
  }
}

class Checker {
 public:
  Checker(const Model &m, const Equations &eq, const ttb_model *d);
  ~Checker() {
    unbind_input_tables();
    ttb_instance_free(scratch_);
  }

  std::string run(int points);

 private:
  void precompute();
  std::vector<double> work(const std::vector<double> &p) const;
  std::vector<double> rhs(double t, const std::vector<double> &x) const;
  std::vector<double> rhs_p(double t, const std::vector<double> &x, const std::vector<double> &p) const;
  void check_point(double t, const std::vector<double> &x);
  void check_jacobian(const std::string &what, const ttb_sparsity *sp, const std::vector<double> &vals,
                      const std::vector<std::vector<double>> &fd, const std::string &where) const;
  void check_matrix(const std::string &what, const std::vector<double> &J,
                    const std::vector<bool> &in_pattern, const std::vector<std::vector<double>> &fd,
                    const std::string &where) const;
  std::vector<std::vector<double>> differences(
      size_t n, std::vector<double> z, double floor,
      const std::function<std::vector<double>(const std::vector<double> &)> &f) const;
  void check_sensitivities(double t, const std::vector<double> &x, const std::vector<double> &xd,
                           const std::string &where);
  // The fitted parameters' values, and p_ with them replaced by z.
  std::vector<double> fitted() const {
    std::vector<double> z;
    for (int c = 0; c < d_->nfit; ++c) z.push_back(p_[d_->fit_params[c]]);
    return z;
  }
  std::vector<double> with_fitted(const std::vector<double> &z) const {
    std::vector<double> p = p_;
    for (int c = 0; c < d_->nfit; ++c) p[d_->fit_params[c]] = z[c];
    return p;
  }
  std::string state_name(int i) const {
    return i < nq_ ? d_->coord_names[i] : std::string("d/dt ") + d_->coord_names[i - nq_];
  }

  const Model &m_;
  const Equations &eq_;
  const ttb_model *d_;
  int nq_, nx_;
  std::vector<double> p_, w_;
  ttb_instance *scratch_ = nullptr;  // the model with the test profiles, at any p
  mutable std::vector<std::vector<double>> noise_;  // rounding error of the last differences()
};

// Each input gets a smooth profile (two harmonics, 1 mm) on [-1000, 1000] m,
// attached to the instance the emitted code is evaluated with.
Checker::Checker(const Model &m, const Equations &eq, const ttb_model *d)
    : m_(m), eq_(eq), d_(d), nq_(d->nq), nx_(d->nx), p_(d->param_defaults, d->param_defaults + d->np) {
  ttb_error err;
  if (!(scratch_ = ttb_instance_new(d, &err))) throw Error(err.msg);
  const long npoints = 8001;
  const double x0 = -1000, h = 0.25;
  std::vector<double> y(npoints);
  for (int k = 0; k < d_->ninput; ++k) {
    for (long j = 0; j < npoints; ++j) {
      double x = x0 + j * h;
      y[j] = 1e-3 * (std::sin(2 * M_PI * x / 7.3 + k) + 0.3 * std::cos(2 * M_PI * x / 2.1));
    }
    ttb_profile pr = {x0, h, npoints, y.data()};
    if (ttb_instance_attach(scratch_, d_->input_names[k], &pr, &err)) throw Error(err.msg);
  }
}

// The work array for parameters p, empty when the precompute fails there.
std::vector<double> Checker::work(const std::vector<double> &p) const {
  ttb_instance_set_params(scratch_, p.data());
  if (ttb_instance_update(scratch_, nullptr) != 0) return std::vector<double>();
  return std::vector<double>(scratch_->w, scratch_->w + scratch_->nw);
}

void Checker::precompute() {
  std::vector<double> scratch(std::max(1, d_->nwork) + 1);
  int s = d_->precompute(p_.data(), scratch.data());
  if (s > 0) {
    const Coord &c = m_.coords[s - 1];
    std::string negative;
    for (const Param &p : m_.params)
      if (p.value < 0) negative += " " + p.name + " = " + c_number(p.value) + " (" + p.where + ")";
    throw Error(c.where + ": the mass matrix is not positive definite at coordinate '" + c.name +
                "' with the default parameters" +
                (negative.empty() ? ": it has no mass or inertia of its own"
                                  : "; negative defaults:" + negative));
  }
  if (s < 0) throw Error("precompute failed with status " + std::to_string(s));
}

std::vector<double> Checker::rhs(double t, const std::vector<double> &x) const {
  std::vector<double> xd(nx_);
  int s = d_->rhs(t, x.data(), p_.data(), w_.data(), xd.data());
  if (s > 0)
    throw Error(m_.coords[s - 1].where + ": the mass matrix is not positive definite at coordinate '" +
                m_.coords[s - 1].name + "' (t = " + std::to_string(t) + ")");
  return xd;
}

std::vector<double> Checker::rhs_p(double t, const std::vector<double> &x,
                                   const std::vector<double> &p) const {
  std::vector<double> w = work(p), xd(nx_);
  if (w.empty() || d_->rhs(t, x.data(), p.data(), w.data(), xd.data()))
    throw Error("a parameter step of the finite-difference check failed");
  return xd;
}


// Entry (i, j) of the CSC values against fd[i][j]; zeros outside the pattern.
void Checker::check_jacobian(const std::string &what, const ttb_sparsity *sp,
                             const std::vector<double> &vals,
                             const std::vector<std::vector<double>> &fd, const std::string &where) const {
  size_t nrow = fd.size(), ncol = fd.empty() ? 0 : fd[0].size();
  std::vector<double> J(nrow * ncol, 0.0);
  std::vector<bool> in(nrow * ncol, false);
  for (size_t j = 0; j < ncol; ++j)
    for (int k = sp->colind[j]; k < sp->colind[j + 1]; ++k) {
      J[sp->row[k] + j * nrow] = vals[k];
      in[sp->row[k] + j * nrow] = true;
    }
  check_matrix(what, J, in, fd, where);
}

// J (dense, column-major) against finite differences fd[i][j], each entry to
// 1e-5 of itself plus 1e-7 of the largest entry of its row.
void Checker::check_matrix(const std::string &what, const std::vector<double> &J,
                           const std::vector<bool> &in_pattern,
                           const std::vector<std::vector<double>> &fd, const std::string &where) const {
  size_t nrow = fd.size(), ncol = fd.empty() ? 0 : fd[0].size();
  for (size_t i = 0; i < nrow; ++i) {
    double rowmax = 0;
    for (size_t j = 0; j < ncol; ++j) rowmax = std::max({rowmax, std::fabs(fd[i][j]), std::fabs(J[i + j * nrow])});
    for (size_t j = 0; j < ncol; ++j) {
      double got = J[i + j * nrow], err = std::fabs(got - fd[i][j]);
      double noise = noise_.empty() ? 0.0 : noise_[i][j];
      if (err <= 1e-5 * std::fabs(fd[i][j]) + 1e-7 * rowmax + noise) continue;
      std::ostringstream s;
      s.precision(10);
      s << "verification failed: " << what << " (" << i << ", " << j << ")"
        << (in_pattern.empty() || in_pattern[i + j * nrow] ? "" : ", outside the sparsity pattern,")
        << " " << where << ": emitted " << got << ", finite differences " << fd[i][j];
      throw Error(s.str());
    }
  }
}

// Central differences of f (returning n values) over the entries of z at
// steps h and h/2, Richardson's extrapolation D(h/2) + (D(h/2) - D(h))/3,
// and in noise_ their error: the rounding, 100 eps max(|f|) / (h/2), plus
// the truncation |D(h/2) - D(h)| that the extrapolation's h^4 term stays
// below (a steep function, such as positive_power near its kink, has a
// large h^2 term; a parameter whose default is 0 gets a small step next to
// a large output).
std::vector<std::vector<double>> Checker::differences(
    size_t n, std::vector<double> z, double floor,
    const std::function<std::vector<double>(const std::vector<double> &)> &f) const {
  std::vector<std::vector<double>> fd(n, std::vector<double>(z.size()));
  noise_.assign(n, std::vector<double>(z.size(), 0.0));
  for (size_t j = 0; j < z.size(); ++j) {
    double z0 = z[j], h = 6e-6 * std::max(floor, std::fabs(z0));
    std::vector<double> d1(n), d2(n), big(n, 0.0);  // big: max |f_i| at the h/2 steps
    auto central = [&](double step, std::vector<double> &d) {
      z[j] = z0 + step;
      std::vector<double> a = f(z);
      z[j] = z0 - step;
      std::vector<double> b = f(z);
      z[j] = z0;
      for (size_t i = 0; i < n; ++i) {
        d[i] = (a[i] - b[i]) / (2 * step);
        big[i] = std::max(std::fabs(a[i]), std::fabs(b[i]));
      }
    };
    central(h, d1);
    central(h / 2, d2);
    for (size_t i = 0; i < n; ++i) {
      fd[i][j] = d2[i] + (d2[i] - d1[i]) / 3;
      noise_[i][j] = 100 * 2.2e-16 * big[i] / (h / 2) + std::fabs(d2[i] - d1[i]);
    }
  }
  return fd;
}

void Checker::check_point(double t, const std::vector<double> &x) {
  std::string where = at_time(t);
  exmap at;
  for (size_t i = 0; i < m_.params.size(); ++i) at[m_.params[i].sym] = numeric(p_[i]);
  at[m_.t] = numeric(t);
  for (int i = 0; i < nq_; ++i) {
    at[m_.coords[i].q] = numeric(x[i]);
    at[m_.coords[i].qd] = numeric(x[nq_ + i]);
  }
  // rhs against a dense solve of GiNaC's M and f
  std::vector<std::vector<double>> M(nq_, std::vector<double>(nq_));
  std::vector<double> f(nq_);
  for (int i = 0; i < nq_; ++i) {
    f[i] = value_of(eq_.f[i], at);
    for (int j = 0; j < nq_; ++j) M[i][j] = eq_.M[i][j].is_zero() ? 0.0 : value_of(eq_.M[i][j], at);
  }
  std::vector<double> qdd = dense_solve(M, f), xd = rhs(t, x);
  std::vector<double> want(x.begin() + nq_, x.end());
  want.insert(want.end(), qdd.begin(), qdd.end());
  check_close("rhs", xd, want, 1e-9, where);

  // mass matrix
  std::vector<double> Md(nq_ * nq_), Mg, Mr;
  d_->mass(t, x.data(), p_.data(), w_.data(), Md.data());
  for (int j = 0; j < nq_; ++j)
    for (int i = 0; i < nq_; ++i) {
      Mg.push_back(Md[i + j * nq_]);
      Mr.push_back(M[i][j]);
    }
  check_close("mass", Mg, Mr, 1e-12, where);

  // outputs
  for (int i = 0; i < nq_; ++i) at[m_.coords[i].qdd] = numeric(qdd[i]);
  std::vector<double> y(std::max(1, d_->ny)), y_ref;
  d_->outputs(t, x.data(), xd.data(), p_.data(), w_.data(), y.data());
  for (const Output &o : m_.outputs) y_ref.push_back(value_of(o.value, at));
  y.resize(d_->ny);
  check_close("outputs", y, y_ref, 1e-9, where);

  // jac_x and jac_p against central differences of rhs
  std::vector<double> jac(d_->jac_x_sparsity->colind[nx_]);
  d_->jac_x(t, x.data(), p_.data(), w_.data(), nullptr, jac.data());
  check_jacobian("jac_x", d_->jac_x_sparsity, jac,
                 differences(nx_, x, 1.0, [&](const std::vector<double> &z) { return rhs(t, z); }),
                 where);
  if (d_->nfit > 0) {
    std::vector<double> jp(nx_ * d_->nfit);
    d_->jac_p(t, x.data(), p_.data(), w_.data(), jp.data());
    check_matrix("jac_p", jp, {},
                 differences(nx_, fitted(), 1e-3,
                             [&](const std::vector<double> &z) { return rhs_p(t, x, with_fitted(z)); }),
                 where);
  }

  // static residual and its Jacobian
  std::vector<double> q(x.begin(), x.begin() + nq_), g(nq_), K(d_->stiff_sparsity->colind[nq_] + 1);
  d_->static_residual(t, q.data(), p_.data(), w_.data(), g.data(), K.data());
  std::vector<double> g_ref;
  for (int i = 0; i < nq_; ++i) g_ref.push_back(value_of(eq_.g[i], at));
  check_close("static_residual", g, g_ref, 1e-9, where);
  auto fdK = differences(nq_, q, 1.0, [&](const std::vector<double> &z) {
    std::vector<double> gz(nq_);
    d_->static_residual(t, z.data(), p_.data(), w_.data(), gz.data(), nullptr);
    return gz;
  });
  check_jacobian("stiffness", d_->stiff_sparsity, K, fdK, where);
  check_sensitivities(t, x, xd, where);
}

// outputs_jac and static_jac_p against central differences of the emitted
// outputs (x, then q'' through xdot, then the fitted parameters with w
// recomputed) and of the static residual.
void Checker::check_sensitivities(double t, const std::vector<double> &x, const std::vector<double> &xd,
                                  const std::string &where) {
  int ny = d_->ny, nf = d_->nfit;
  if (ny > 0) {
    std::vector<double> Jx(ny * nx_), Ja(ny * nq_), Jp(std::max(1, ny * nf));
    d_->outputs_jac(t, x.data(), xd.data(), p_.data(), w_.data(), Jx.data(), Ja.data(), Jp.data());
    auto y_of = [&](const std::vector<double> &xx, const std::vector<double> &xdd,
                    const std::vector<double> &pp, const std::vector<double> &ww) {
      std::vector<double> y(ny);
      d_->outputs(t, xx.data(), xdd.data(), pp.data(), ww.data(), y.data());
      return y;
    };
    check_matrix("outputs_jac dy/dx", Jx, {},
                 differences(ny, x, 1.0, [&](const std::vector<double> &z) { return y_of(z, xd, p_, w_); }),
                 where);
    std::vector<double> qdd(xd.begin() + nq_, xd.end());
    check_matrix("outputs_jac dy/dq''", Ja, {},
                 differences(ny, qdd, 1.0,
                             [&](const std::vector<double> &z) {
                               std::vector<double> xdd = xd;
                               std::copy(z.begin(), z.end(), xdd.begin() + nq_);
                               return y_of(x, xdd, p_, w_);
                             }),
                 where);
    if (nf > 0) {
      Jp.resize(ny * nf);
      check_matrix("outputs_jac dy/dp", Jp, {},
                   differences(ny, fitted(), 1e-3,
                               [&](const std::vector<double> &z) {
                                 std::vector<double> pp = with_fitted(z);
                                 return y_of(x, xd, pp, work(pp));
                               }),
                   where);
    }
  }
  if (nf > 0) {
    std::vector<double> q(x.begin(), x.begin() + nq_), G(nq_ * nf);
    d_->static_jac_p(t, q.data(), p_.data(), w_.data(), G.data());
    check_matrix("static_jac_p", G, {},
                 differences(nq_, fitted(), 1e-3,
                             [&](const std::vector<double> &z) {
                               std::vector<double> pp = with_fitted(z), g(nq_);
                               std::vector<double> ww = work(pp);
                               d_->static_residual(t, q.data(), pp.data(), ww.data(), g.data(), nullptr);
                               return g;
                             }),
                 where);
  }
}

std::string Checker::run(int points) {
  precompute();
  w_ = work(p_);  // GiNaC reads the inputs from the tables in w_, as the emitted code does
  for (int k = 0; k < d_->ninput; ++k) bind_input_table(k, w_.data() + long(w_[d_->input_base + k]));
  if (d_->nreport > 0) {
    std::vector<double> r(d_->nreport), r_ref;
    d_->reports(p_.data(), r.data());
    for (const Report &rep : m_.reports) r_ref.push_back(value_of(rep.value, default_values(m_)));
    check_close("reports", r, r_ref, 1e-12, "at the defaults");
  }
  double t_end = 1;
  if (d_->duration) {
    d_->duration(p_.data(), &t_end);
    if (!(t_end > 0 && std::isfinite(t_end))) {
      std::string where = m_.source;
      for (const Contribution &c : m_.contributions)
        if (c.what == "duration") where = c.where;
      throw Error(where + ": the duration is not a positive finite time at the defaults");
    }
  }
  for (const SamplePoint &s : sample_points(nq_, points, t_end)) check_point(s.t, s.x);
  return "verified rhs, mass, outputs and static residual against GiNaC; jac_x" +
         std::string(d_->nfit ? ", jac_p, static_jac_p" : "") +
         ", outputs_jac and stiffness against finite differences at " +
         std::to_string(points) + " random points";
}

}  // namespace

// A model with substructures (ttb_subsys.h): the emitted whole against the
// core's GiNaC equations with the field points computed from the state by the
// kernels (which test_substructure tests on their own), and its Jacobians
// against central differences over the core's columns, the DOFs under the
// points and a sample of the others.
class SubsChecker {
 public:
  SubsChecker(const Model &m, const Equations &eq, const ttb_model *d)
      : m_(m), eq_(eq), d_(d), ng_(int(m.coords.size())), nq_(d->nq), nx_(d->nx),
        p_(d->param_defaults, d->param_defaults + d->np) {
    ttb_error err{};
    long wsub = 0;
    int at = ng_;
    for (const Substructure &sb : m.subs) {
      ttb_sub *sub = ttb_sub_new(&sb.spec, &err);
      if (!sub) throw Error(sb.where + ": " + err.msg);
      subs_.push_back(sub);
      at_.push_back(at);
      at += ttb_sub_ndof(sub);
      wsub += ttb_sub_nwork(sub);
    }
    if (at != nq_) throw Error("internal: the substructures' DOFs do not add up to the descriptor's");
    long wat = d->nwork - wsub;
    for (ttb_sub *sub : subs_) {
      wat_.push_back(wat);
      wat += ttb_sub_nwork(sub);
    }
    if (!(in_ = ttb_instance_new(d, &err))) throw Error(err.msg);
  }
  ~SubsChecker() {
    ttb_instance_free(in_);
    for (ttb_sub *sub : subs_) ttb_sub_free(sub);
  }

  std::string run(int points) {
    ttb_error err{};
    if (ttb_instance_update(in_, &err)) throw Error(std::string("verification: ") + err.msg);
    w_ = in_->w;
    double t_end = 1;
    if (d_->duration) d_->duration(p_.data(), &t_end);
    if (!(t_end > 0 && std::isfinite(t_end))) t_end = 1;
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < points; ++k) {
      double t = t_end * (k + 0.5) / points;
      std::vector<double> x(nx_);
      for (int i = 0; i < nx_; ++i) x[i] = (i % nq_ < ng_ ? 1e-2 : 1e-4) * u(rng);
      check_point(t, x, rng);
    }
    return "verified rhs, outputs and static residual of the core against GiNaC with the "
           "substructures' kernels; jac_x" +
           std::string(d_->nfit ? ", jac_p, static_jac_p, outputs_jac" : "") +
           " and stiffness against finite differences at " +
           std::to_string(points) + " random points";
  }

 private:
  const double *sub_w(size_t s, ttb_sub_block b) const {
    return w_ + wat_[s] + ttb_sub_w_offset(subs_[s], b);
  }
  std::vector<double> positions(double t) const {
    exmap at;
    for (size_t i = 0; i < m_.params.size(); ++i) at[m_.params[i].sym] = numeric(p_[i]);
    at[m_.t] = numeric(t);
    std::vector<double> pos;
    for (const FieldPoint &pt : m_.points) pos.push_back(value_of(pt.x, at));
    return pos;
  }
  double z_of(int k, double xk, const double *q, const double *qd, const double *qdd) const {
    const FieldPoint &pt = m_.points[k];
    const double *base = pt.torder == 0 ? q : pt.torder == 1 ? qd : qdd;
    return base ? ttb_sub_field(subs_[pt.sub], pt.line, pt.order, xk, base + at_[pt.sub]) : 0.0;
  }
  // The reference [q', q''] and lam at (t, x).
  std::vector<double> reference(double t, const std::vector<double> &x, exmap &at) const {
    std::vector<double> pos = positions(t);
    for (size_t i = 0; i < m_.params.size(); ++i) at[m_.params[i].sym] = numeric(p_[i]);
    at[m_.t] = numeric(t);
    for (int i = 0; i < ng_; ++i) {
      at[m_.coords[i].q] = numeric(x[i]);
      at[m_.coords[i].qd] = numeric(x[nq_ + i]);
    }
    for (size_t k = 0; k < m_.points.size(); ++k)
      if (m_.points[k].torder < 2)
        at[m_.points[k].sym] = numeric(z_of(int(k), pos[k], x.data(), x.data() + nq_, nullptr));
    std::vector<std::vector<double>> M(ng_, std::vector<double>(ng_));
    std::vector<double> f(ng_);
    for (int i = 0; i < ng_; ++i) {
      f[i] = value_of(eq_.f[i], at);
      for (int j = 0; j < ng_; ++j) M[i][j] = eq_.M[i][j].is_zero() ? 0.0 : value_of(eq_.M[i][j], at);
    }
    std::vector<double> qdd = ng_ ? dense_solve(M, f) : std::vector<double>();
    std::vector<double> xd(nx_, 0.0);
    for (int i = 0; i < ng_; ++i) {
      xd[i] = x[nq_ + i];
      xd[nq_ + i] = qdd[i];
      at[m_.coords[i].qdd] = numeric(qdd[i]);
    }
    for (size_t s = 0; s < subs_.size(); ++s) {
      int a = at_[s], n = ttb_sub_ndof(subs_[s]);
      for (int i = 0; i < n; ++i) xd[a + i] = x[nq_ + a + i];
      ttb_sub_accel(subs_[s], w_ + wat_[s], x.data() + a, x.data() + nq_ + a, nullptr, xd.data() + nq_ + a);
    }
    for (size_t k = 0; k < m_.points.size(); ++k) {
      double lam = value_of(eq_.lam[k], at);
      const FieldPoint &pt = m_.points[k];
      std::vector<double> r(ttb_sub_ndof(subs_[pt.sub]), 0.0);
      ttb_sub_spread(subs_[pt.sub], pt.line, pt.order, pos[k], lam, r.data());
      const double *minv = sub_w(pt.sub, TTB_SUB_MINV);
      for (size_t i = 0; i < r.size(); ++i) xd[nq_ + at_[pt.sub] + i] += minv[i] * r[i];
    }
    for (size_t k = 0; k < m_.points.size(); ++k)
      if (m_.points[k].torder == 2)
        at[m_.points[k].sym] = numeric(z_of(int(k), pos[k], nullptr, nullptr, xd.data() + nq_));
    return xd;
  }
  std::vector<double> rhs(double t, const std::vector<double> &x) const {
    std::vector<double> xd(nx_);
    if (d_->rhs(t, x.data(), p_.data(), w_, xd.data())) throw Error("verification: rhs failed");
    return xd;
  }
  std::vector<double> residual(double t, const std::vector<double> &q) const {
    std::vector<double> g(nq_);
    if (d_->static_residual(t, q.data(), p_.data(), w_, g.data(), nullptr))
      throw Error("verification: static_residual failed");
    return g;
  }
  // Column j of a CSC matrix against central differences of f at z.
  void check_column(const std::string &what, const ttb_sparsity *sp, const std::vector<double> &vals,
                    int j, std::vector<double> z,
                    const std::function<std::vector<double>(const std::vector<double> &)> &f,
                    double t) const {
    std::vector<double> col(sp->nrow, 0.0);
    for (int k = sp->colind[j]; k < sp->colind[j + 1]; ++k) col[sp->row[k]] = vals[k];
    check_dense(what, col, j, z, f, t);
  }
  // An emitted column col of df/dz_j against central differences of f at z.
  void check_dense(const std::string &what, const std::vector<double> &col, int j,
                   std::vector<double> z,
                   const std::function<std::vector<double>(const std::vector<double> &)> &f,
                   double t) const {
    double z0 = z[j], h = 1e-6 * std::max(1e-3, std::fabs(z0));
    z[j] = z0 + h;
    std::vector<double> a = f(z);
    z[j] = z0 - h;
    std::vector<double> b = f(z);
    double big = 0, cmax = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      big = std::max({big, std::fabs(a[i]), std::fabs(b[i])});
      cmax = std::max(cmax, std::fabs(col[i]));
    }
    for (size_t i = 0; i < a.size(); ++i) {
      double fd = (a[i] - b[i]) / (2 * h), err = std::fabs(fd - col[i]);
      if (err <= 1e-5 * std::fabs(fd) + 1e-7 * cmax + 1e-9 * big / h) continue;
      std::ostringstream s;
      s.precision(10);
      s << "verification failed: " << what << " (" << i << ", " << j << ") " << at_time(t)
        << ": emitted " << col[i] << ", finite differences " << fd;
      throw Error(s.str());
    }
  }
  void check_point(double t, const std::vector<double> &x, std::mt19937_64 &rng) {
    exmap at;
    std::vector<double> want = reference(t, x, at), xd = rhs(t, x);
    check_close("rhs", xd, want, 1e-9, at_time(t));
    std::vector<double> y(std::max(1, d_->ny)), y_ref;
    d_->outputs(t, x.data(), want.data(), p_.data(), w_, y.data());
    for (const Output &o : m_.outputs) y_ref.push_back(value_of(o.value, at));
    y.resize(d_->ny);
    check_close("outputs", y, y_ref, 1e-9, at_time(t));

    // static residual: the core's g and the forces at rest on the substructures
    std::vector<double> q(x.begin(), x.begin() + nq_), qz(nx_, 0.0);
    std::copy(q.begin(), q.end(), qz.begin());
    exmap rest;
    std::vector<double> gref(nq_, 0.0);
    reference(t, qz, rest);
    for (int i = 0; i < ng_; ++i) gref[i] = value_of(eq_.g[i], rest);
    std::vector<double> pos = positions(t);
    for (size_t s = 0; s < subs_.size(); ++s)
      ttb_sub_static(subs_[s], w_ + wat_[s], q.data() + at_[s], nullptr, gref.data() + at_[s]);
    for (size_t k = 0; k < m_.points.size(); ++k) {
      const FieldPoint &pt = m_.points[k];
      std::vector<double> r(ttb_sub_ndof(subs_[pt.sub]), 0.0);
      ttb_sub_spread(subs_[pt.sub], pt.line, pt.order, pos[k], value_of(eq_.lamS[k], rest), r.data());
      for (size_t i = 0; i < r.size(); ++i) gref[at_[pt.sub] + i] -= r[i];
    }
    check_close("static_residual", residual(t, q), gref, 1e-9, at_time(t));

    // Jacobians over the core's columns, the DOFs under the points, and a sample
    std::set<int> cols;
    for (int i = 0; i < ng_; ++i) cols.insert(i);
    for (size_t k = 0; k < m_.points.size(); ++k) {
      const FieldPoint &pt = m_.points[k];
      int dof[4];
      double N[4];
      int nd = ttb_sub_shape(subs_[pt.sub], pt.line, pt.order, pos[k], dof, N);
      for (int i = 0; i < nd; ++i)
        if (dof[i] >= 0) cols.insert(at_[pt.sub] + dof[i]);
    }
    std::uniform_int_distribution<int> pick(ng_, std::max(ng_, nq_ - 1));
    for (int i = 0; i < 12 && nq_ > ng_; ++i) cols.insert(pick(rng));
    std::vector<double> jac(d_->jac_x_sparsity->colind[nx_]), K(d_->stiff_sparsity->colind[nq_] + 1);
    d_->jac_x(t, x.data(), p_.data(), w_, nullptr, jac.data());
    d_->static_residual(t, q.data(), p_.data(), w_, nullptr, K.data());
    auto f = [&](const std::vector<double> &z) { return rhs(t, z); };
    auto g = [&](const std::vector<double> &z) { return residual(t, z); };
    for (int c : cols) {
      check_column("jac_x", d_->jac_x_sparsity, jac, c, x, f, t);
      check_column("jac_x", d_->jac_x_sparsity, jac, nq_ + c, x, f, t);
      check_column("stiffness", d_->stiff_sparsity, K, c, q, g, t);
    }
    if (d_->nfit > 0) check_fit(t, x, want, cols);
  }

  // The fitted parameters' functions (ttb_subsys_sens.c): jac_p and
  // static_jac_p against central differences of the composed rhs and static
  // residual with w recomputed, outputs_jac over the same columns as jac_x
  // and over the parameters.
  void check_fit(double t, const std::vector<double> &x, const std::vector<double> &xd,
                 const std::set<int> &cols) {
    int nf = d_->nfit, ny = d_->ny;
    std::vector<double> pf(nf), jp(nx_ * nf), G(nq_ * nf), Jx(ny * nx_), Ja(ny * nq_),
        Jp(std::max(1, ny * nf)), q(x.begin(), x.begin() + nq_);
    for (int k = 0; k < nf; ++k) pf[k] = p_[d_->fit_params[k]];
    d_->jac_p(t, x.data(), p_.data(), w_, jp.data());
    d_->static_jac_p(t, q.data(), p_.data(), w_, G.data());
    d_->outputs_jac(t, x.data(), xd.data(), p_.data(), w_, Jx.data(), Ja.data(), Jp.data());
    auto outputs = [&](const std::vector<double> &xx, const std::vector<double> &xdd) {
      std::vector<double> y(std::max(1, ny));
      d_->outputs(t, xx.data(), xdd.data(), p_.data(), w_, y.data());
      y.resize(ny);
      return y;
    };
    // f at the fitted parameters z, w recomputed (and restored after)
    auto at_params = [&](const std::function<std::vector<double>()> &f) {
      return [&, f](const std::vector<double> &z) {
        for (int k = 0; k < nf; ++k) p_[d_->fit_params[k]] = z[k];
        ttb_error err{};
        ttb_instance_set_params(in_, p_.data());
        if (ttb_instance_update(in_, &err)) throw Error(std::string("verification: ") + err.msg);
        std::vector<double> r = f();
        for (int k = 0; k < nf; ++k) p_[d_->fit_params[k]] = pf[k];
        ttb_instance_set_params(in_, p_.data());
        ttb_instance_update(in_, &err);
        return r;
      };
    };
    auto slice = [](const std::vector<double> &a, size_t n, int c) {
      return std::vector<double>(a.begin() + n * c, a.begin() + n * (c + 1));
    };
    for (int k = 0; k < nf; ++k) {
      check_dense("jac_p", slice(jp, nx_, k), k, pf, at_params([&] { return rhs(t, x); }), t);
      check_dense("static_jac_p", slice(G, nq_, k), k, pf, at_params([&] { return residual(t, q); }), t);
      if (ny) check_dense("outputs_jac dy/dp", slice(Jp, ny, k), k, pf,
                          at_params([&] { return outputs(x, xd); }), t);
    }
    if (!ny) return;
    for (int c : cols) {
      for (int j : {c, nq_ + c})
        check_dense("outputs_jac dy/dx", slice(Jx, ny, j), j, x,
                    [&](const std::vector<double> &z) { return outputs(z, xd); }, t);
      check_dense("outputs_jac dy/dq''", slice(Ja, ny, c), nq_ + c, xd,
                  [&](const std::vector<double> &z) { return outputs(x, z); }, t);
    }
  }

  const Model &m_;
  const Equations &eq_;
  const ttb_model *d_;
  int ng_, nq_, nx_;
  std::vector<double> p_;
  std::vector<ttb_sub *> subs_;
  std::vector<int> at_;
  std::vector<long> wat_;
  ttb_instance *in_ = nullptr;
  const double *w_ = nullptr;
};

std::string check_model(const Model &m, const Equations &eq, const ttb_model *d, int points) {
  if (!m.subs.empty()) return SubsChecker(m, eq, d).run(points);
  return Checker(m, eq, d).run(points);
}

Verified verify_model(const Model &m, const Equations &eq, const VerifyOptions &opt) {
  Verified v;
  auto t0 = std::chrono::steady_clock::now();
  std::string kernels;
  if (!m.subs.empty()) {
    char path[4096];
    ttb_kernels_path(nullptr, path, sizeof path);
    kernels = path;
  }
  struct stat st;
  progress_line("compiling " + progress_size(stat(opt.c_file.c_str(), &st) == 0 ? size_t(st.st_size) : 0) +
                " of C" + (kernels.empty() ? "" : " with the kernels"));
  compile_shared(opt.c_file, opt.so_file, opt.include_dir, kernels);
  v.compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress_done("compiled", v.compile_seconds);
  void *handle = dlopen(opt.so_file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw Error(std::string("cannot load the compiled model: ") + dlerror());
  std::string symbol = m.name + "_model";
  auto *d = static_cast<const ttb_model *>(dlsym(handle, symbol.c_str()));
  if (!d) {
    dlclose(handle);
    throw Error("the compiled model has no symbol " + symbol);
  }
  if (d->abi != TTB_MODEL_ABI) {
    dlclose(handle);
    throw Error("the compiled model has descriptor ABI " + std::to_string(d->abi) + ", not " +
                std::to_string(TTB_MODEL_ABI) + ": the headers in " + opt.include_dir +
                " are not this generator's");
  }
  try {
    v.report = check_model(m, eq, d, opt.points);
    dlclose(handle);
    return v;
  } catch (...) {
    dlclose(handle);
    throw;
  }
}

}  // namespace ttb
