// test_symbolic: the generator's Euler–Lagrange equations equal equations
// derived by hand (written out in each model file's header) for small models:
// a pendulum on a cart (state-dependent M) and a two-mass chain.
#include <ginac/ginac.h>

#include <cstdio>
#include <map>
#include <string>

#include "lagrange.h"
#include "lua_frontend.h"

using namespace GiNaC;

static int failures = 0, checks = 0;

#define CHECK_ZERO(expr, what)                                                            \
  do {                                                                                    \
    ex d_ = (expr);                                                                       \
    ++checks;                                                                             \
    if (!d_.is_zero()) {                                                                  \
      std::fprintf(stderr, "%s:%d: %s differs from the hand derivation by ", __FILE__,  \
                   __LINE__, what);                                                       \
      std::cerr << d_ << "\n";                                                            \
      ++failures;                                                                         \
    }                                                                                     \
  } while (0)

struct Symbols {
  std::map<std::string, ex> s;
  explicit Symbols(const ttb::Model &m) {
    for (const auto &p : m.params) s[p.name] = p.sym;
    for (const auto &c : m.coords) {
      s[c.name] = c.q;
      s["d" + c.name] = c.qd;
    }
    s["t"] = m.t;
  }
  const ex &operator[](const std::string &n) const { return s.at(n); }
};

// Differences of trigonometric expressions: sin^2 = 1 - cos^2, then expand.
static ex reduce(const ex &e, const ex &angle) {
  return e.expand().subs(pow(sin(angle), 2) == 1 - pow(cos(angle), 2)).expand();
}

static void pendulum_cart(const std::string &models) {
  ttb::Model m = ttb::load_model(models + "/pendulum_cart.lua", models);
  ttb::Equations eq = ttb::derive(m);
  Symbols s(m);
  ex mc = s["mc"], mb = s["m"], l = s["l"], g = s["g"], c = s["c"], F = s["F"];
  ex th = s["th"], dth = s["dth"], dx = s["dx"];
  ex M[2][2] = {{mc + mb, mb * l * cos(th)}, {mb * l * cos(th), mb * l * l}};
  ex f[2] = {mb * l * sin(th) * dth * dth - c * dx + F, -mb * g * l * sin(th)};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) CHECK_ZERO(reduce(eq.M[i][j] - M[i][j], th), "pendulum_cart M");
    CHECK_ZERO(reduce(eq.f[i] - f[i], th), "pendulum_cart f");
  }
  if (eq.mass_kind != ttb::MassKind::State) {
    std::fprintf(stderr, "pendulum_cart: mass matrix should be state-dependent\n");
    ++failures;
  }
}

static void two_mass_chain(const std::string &models) {
  ttb::Model m = ttb::load_model(models + "/two_mass_chain.lua", models);
  ttb::Equations eq = ttb::derive(m);
  Symbols s(m);
  ex y1 = s["y1"], y2 = s["y2"], dy1 = s["dy1"], dy2 = s["dy2"];
  ex M[2][2] = {{s["m1"], 0}, {0, s["m2"]}};
  ex f[2] = {-s["k1"] * y1 + s["k2"] * (y2 - y1) - s["c1"] * dy1 + s["c2"] * (dy2 - dy1) -
                 s["m1"] * s["g"],
             -s["k2"] * (y2 - y1) - s["c2"] * (dy2 - dy1) - s["m2"] * s["g"] +
                 s["F0"] * cos(s["W"] * s["t"])};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) CHECK_ZERO((eq.M[i][j] - M[i][j]).expand(), "two_mass_chain M");
    CHECK_ZERO((eq.f[i] - f[i]).expand(), "two_mass_chain f");
  }
  // static residual g = dV/dq - Q(q' = 0); its Jacobian K is taken on the
  // optimiser's graph and checked against differences of g by the verifier
  ex g[2] = {s["k1"] * y1 - s["k2"] * (y2 - y1) + s["m1"] * s["g"],
             s["k2"] * (y2 - y1) + s["m2"] * s["g"] - s["F0"] * cos(s["W"] * s["t"])};
  for (int i = 0; i < 2; ++i) CHECK_ZERO((eq.g[i] - g[i]).expand(), "two_mass_chain g");
}

int main(int argc, char **argv) {
  std::string models = argc > 1 ? argv[1] : "models";
  try {
    pendulum_cart(models);
    two_mass_chain(models);
  } catch (const std::exception &e) {
    std::fprintf(stderr, "test_symbolic: %s\n", e.what());
    return 1;
  }
  std::printf("%d passed, %d failed\n", checks - failures, failures);
  return failures ? 1 : 0;
}
