// lua_frontend.cpp: the model language, symbolic expressions as Lua userdata.
//
// An expression is a full userdata holding a GiNaC::ex, with arithmetic
// metamethods (after Lua's own lauxlib idiom: luaL_newmetatable, __gc).
// Lua numbers become exact rationals (0.1 is 1/10), so emitted constants are
// the ones the user wrote and generation is deterministic.
#include "lua_frontend.h"

#include <lua.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstddef>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "errors.h"
#include "functions.h"
#include "ttb_blocks.h"
#include "ttb_hash.h"
#include "ttb_paths.h"
#include "ttb_fs.h"
#include "ttb_sandbox.h"
#include "ttb_substructure.h"

namespace ttb {
using namespace GiNaC;

namespace {

const char *const EX_META = "ttb.ex";
const char *const FRONTEND_KEY = "ttb.frontend";

struct Frontend {
  Model model;
  std::string libdir;
  std::string model_file;  // its user blocks are found from its folder (ttb_blocks.h)
  std::string chunk;  // "@path" of the model file
  std::map<std::string, SourcePlace> taken;  // every declared name, where
  std::set<std::string> outputs;
  SourcePlace duration_where;  // where duration() was called, once it was
  std::map<std::string, double> given;  // ttbgen --arg NAME=VALUE
};

Frontend &frontend(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, FRONTEND_KEY);
  auto *f = static_cast<Frontend *>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return *f;
}

// The innermost Lua line running now, and the model file's line when the
// innermost one lies in a building block.
SourcePlace place(lua_State *L) {
  lua_Debug ar;
  std::string inner, user;
  const std::string &chunk = frontend(L).chunk;
  for (int level = 0; lua_getstack(L, level, &ar); ++level) {
    lua_getinfo(L, "Sl", &ar);
    if (ar.currentline <= 0) continue;
    std::string here = std::string(ar.source[0] == '@' ? ar.source + 1 : ar.short_src) + ":" +
                       std::to_string(ar.currentline);
    if (inner.empty()) inner = here;
    if (chunk == ar.source) {
      user = here;
      break;
    }
  }
  if (inner.empty()) return frontend(L).model.source;
  if (user.empty() || user == inner) return inner;
  return inner + " (called from " + user + ")";
}

// An error in the model file. Thrown as a C++ exception so that destructors
// run; guard<> turns it into a Lua error once no C++ object is alive.
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(lua_State *L, const std::string &msg) {
  throw ModelError(place(L) + ": " + msg);
}

// Every C function Lua calls runs through guard: a C++ exception (ours, or
// GiNaC's, e.g. a division by zero) must not cross Lua's longjmp frames.
template <lua_CFunction F>
int guard(lua_State *L) {
  {
    std::string message;
    try {
      return F(L);
    } catch (const ModelError &e) {
      message = e.what();
    } catch (const std::exception &e) {
      message = place(L) + ": " + e.what();
    }
    lua_pushstring(L, message.c_str());
  }
  return lua_error(L);
}

const size_t MAX_NAME = 128, MAX_TEXT = 512;  // an identifier; a unit or a meaning

bool valid_name(const std::string &s) {
  if (s.empty() || s.size() > MAX_NAME || !(std::isalpha((unsigned char)s[0]) || s[0] == '_'))
    return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum((unsigned char)c) || c == '_'; });
}

// A name as a message shows it: at most 40 characters, control characters as '?'.
std::string shown(const std::string &name) {
  std::string r = name.substr(0, 40);
  for (char &c : r)
    if ((unsigned char)c < 0x20 || c == 0x7f) c = '?';
  return name.size() > 40 ? r + "..." : r;
}

// A unit or a meaning: printable text (UTF-8 welcome), no control characters,
// so that it reads the same in every message, file and emitted string.
std::string checked_text(lua_State *L, const char *s, size_t len, const std::string &what);

// Shortest decimal that reads back as v, as an exact rational.
ex exact_number(double v) {
  char buf[64];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*e", prec - 1, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  const char *e = std::strchr(buf, 'e');
  long exponent = std::strtol(e + 1, nullptr, 10);
  std::string digits;
  bool negative = buf[0] == '-';
  for (const char *c = buf; c < e; ++c)
    if (std::isdigit((unsigned char)*c)) digits += *c;
  exponent -= long(digits.size()) - 1;
  numeric mant(digits.c_str());
  numeric value = mant * pow(numeric(10), numeric(exponent));
  return negative ? ex(-value) : ex(value);
}

ex *test_ex(lua_State *L, int i) { return static_cast<ex *>(luaL_testudata(L, i, EX_META)); }

void push_ex(lua_State *L, const ex &e) {
  void *mem = lua_newuserdatauv(L, sizeof(ex), 0);
  new (mem) ex(e);
  luaL_setmetatable(L, EX_META);
}

ex to_ex(lua_State *L, int i, const char *what) {
  if (lua_type(L, i) == LUA_TNUMBER) {
    if (lua_isinteger(L, i)) return numeric(long(lua_tointeger(L, i)));
    double v = lua_tonumber(L, i);
    if (!std::isfinite(v)) fail(L, std::string(what) + " is not a finite number");
    return exact_number(v);
  }
  if (ex *e = test_ex(L, i)) return *e;
  fail(L, std::string(what) + " must be an expression or a number, not a " + luaL_typename(L, i));
}

// An expression written out larger than GROWTH_TREE nodes, and more than
// GROWTH_RATIO times its graph, is refused: a subexpression used several
// times within itself (e = sin(e) * cos(e) + e, 25 times: 75 nodes, 3^25
// written out) would make GiNaC's differentiation and evaluation, which walk
// trees, run for ever. The shipped models, examples and tests stay below
// 27 300 nodes written out and 10.5 times their graph.
const double GROWTH_TREE = 50000, GROWTH_RATIO = 100;

// Argument i as an expression that reaches the model (an energy, a force, an
// output, an argument of dot ...), checked for exponential growth.
ex model_ex(lua_State *L, int i, const char *what) {
  ex e = to_ex(L, i, what);
  ExpressionSize size = expression_size(e);
  if (size.tree > GROWTH_TREE && size.tree > GROWTH_RATIO * double(size.graph)) {
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "%s grows exponentially: written out it has %.3g terms from %zu distinct ones (a "
                  "subexpression used within itself, e = f(e) + e, repeated); nest it fewer times",
                  what, size.tree, size.graph);
    fail(L, msg);
  }
  return e;
}

// Symbol sets of the model, to classify what an expression depends on.
struct Dependence {
  bool q = false, qd = false, qdd = false, t = false;
  bool field = false;                   // a substructure's field at a point
  bool field_rate = false, field_acc = false;  // of its velocities, its accelerations
  bool any_state() const { return q || qd || qdd || t || field; }
};

Dependence depends(const Model &m, const ex &e) {
  Dependence d;
  for (const SymRef &r : m.symbols.in(e)) {
    d.q = d.q || r.kind == SymKind::Q;
    d.qd = d.qd || r.kind == SymKind::Qd;
    d.qdd = d.qdd || r.kind == SymKind::Qdd;
    d.t = d.t || r.kind == SymKind::Time;
    if (r.kind == SymKind::Field) {
      d.field = true;
      d.field_rate = d.field_rate || m.points[r.index].torder == 1;
      d.field_acc = d.field_acc || m.points[r.index].torder == 2;
    }
  }
  return d;
}

// The symbol of the field point (sub, line, order, torder) at x (model.h
// FieldPoint), registered once: the same point read twice is one symbol.
ex field_point(Model &m, int sub, int line, int order, int torder, const ex &x) {
  for (const FieldPoint &pt : m.points)
    if (pt.sub == sub && pt.line == line && pt.order == order && pt.torder == torder &&
        pt.x.is_equal(x))
      return pt.sym;
  if (m.points.size() >= TTB_SUB_MAX_POINTS)
    throw Error("more than " + std::to_string(TTB_SUB_MAX_POINTS) +
                " points read on substructures (each position, derivative and rate one): "
                "the runtime's work per point grows with their square");
  static const char *const what[] = {"w", "slope", "curvature"};
  static const char *const rate[] = {"", "_rate", "_acc"};
  FieldPoint pt;
  pt.sub = sub;
  pt.line = line;
  pt.order = order;
  pt.torder = torder;
  pt.x = x;
  pt.sym = realsymbol(m.subs[sub].name + "_" + what[order] + rate[torder] + "_" +
                      std::to_string(m.points.size()));
  m.symbols.add(pt.sym, SymKind::Field, int(m.points.size()));
  m.points.push_back(pt);
  m.point_loads.push_back(0);
  return pt.sym;
}

// de/dt with e's coordinates and velocities moving: only those e holds. A
// field point z(x(t), t) moves with its DOFs and its position:
//   dz/dt = z at torder + 1 + dx/dt z at order + 1.
ex total_derivative(Model &m, const ex &e) {
  ex r = 0;
  for (const SymRef &s : m.symbols.in(e)) {
    if (s.kind == SymKind::Time) r += e.diff(m.t);
    const Coord *c = s.kind == SymKind::Q || s.kind == SymKind::Qd ? &m.coords[s.index] : nullptr;
    if (s.kind == SymKind::Q) r += e.diff(c->q) * c->qd;
    if (s.kind == SymKind::Qd) r += e.diff(c->qd) * c->qdd;
    if (s.kind == SymKind::Field) {
      FieldPoint pt = m.points[s.index];  // a copy: field_point may grow the vector
      if (pt.torder >= 2)
        throw Error("the acceleration of a substructure's field cannot be differentiated again");
      ex dz = field_point(m, pt.sub, pt.line, pt.order, pt.torder + 1, pt.x);
      ex v = pt.x.diff(m.t);
      if (!v.is_zero()) {
        if (pt.order >= 2)
          throw Error("a moving point reads the third derivative of a substructure's field "
                      "(the derivative of its curvature), which its cubic elements do not hold");
        dz += v * field_point(m, pt.sub, pt.line, pt.order + 1, pt.torder, pt.x);
      }
      r += e.diff(pt.sym) * dz;
    }
  }
  return r;
}

// ---- expression metamethods ----

int ex_gc(lua_State *L) {
  static_cast<ex *>(luaL_checkudata(L, 1, EX_META))->~ex();
  return 0;
}

int ex_tostring(lua_State *L) {
  std::ostringstream s;
  s << *static_cast<ex *>(luaL_checkudata(L, 1, EX_META));
  lua_pushstring(L, s.str().c_str());
  return 1;
}

template <typename Op>
int ex_binary(lua_State *L) {
  push_ex(L, Op()(to_ex(L, 1, "left operand"), to_ex(L, 2, "right operand")));
  return 1;
}

struct Add { ex operator()(const ex &a, const ex &b) { return a + b; } };
struct Sub { ex operator()(const ex &a, const ex &b) { return a - b; } };
struct Mul { ex operator()(const ex &a, const ex &b) { return a * b; } };
struct Div { ex operator()(const ex &a, const ex &b) { return a / b; } };
struct Pow { ex operator()(const ex &a, const ex &b) { return pow(a, b); } };

int ex_unm(lua_State *L) {
  push_ex(L, -to_ex(L, 1, "operand"));
  return 1;
}

int ex_compare(lua_State *L) {
  fail(L, "symbolic expressions cannot be compared with < or <=; "
          "use span(x, a, b) for a condition on a position");
}

// ---- mathematical functions: numbers stay numbers, expressions stay symbolic ----

template <ex (*F)(const ex &), double (*N)(double)>
int math1(lua_State *L) {
  if (lua_type(L, 1) == LUA_TNUMBER) {
    lua_pushnumber(L, N(lua_tonumber(L, 1)));
  } else {
    push_ex(L, F(to_ex(L, 1, "argument")));
  }
  return 1;
}

ex ex_sin(const ex &x) { return sin(x); }
ex ex_cos(const ex &x) { return cos(x); }
ex ex_tan(const ex &x) { return tan(x); }
ex ex_exp(const ex &x) { return exp(x); }
ex ex_log(const ex &x) { return log(x); }
ex ex_sqrt(const ex &x) { return sqrt(x); }
ex ex_abs(const ex &x) { return abs(x); }
ex ex_sinh(const ex &x) { return sinh(x); }
ex ex_cosh(const ex &x) { return cosh(x); }
ex ex_atan(const ex &x) { return atan(x); }
double n_sin(double x) { return std::sin(x); }
double n_cos(double x) { return std::cos(x); }
double n_tan(double x) { return std::tan(x); }
double n_exp(double x) { return std::exp(x); }
double n_log(double x) { return std::log(x); }
double n_sqrt(double x) { return std::sqrt(x); }
double n_abs(double x) { return std::fabs(x); }
double n_sinh(double x) { return std::sinh(x); }
double n_cosh(double x) { return std::cosh(x); }
double n_atan(double x) { return std::atan(x); }

int l_span(lua_State *L) {
  push_ex(L, span(to_ex(L, 1, "position"), to_ex(L, 2, "start"), to_ex(L, 3, "end")));
  return 1;
}

// positive_power(x, a): x^a for x > 0, 0 otherwise; a must be a number.
int l_positive_power(lua_State *L) {
  if (lua_type(L, 2) != LUA_TNUMBER) fail(L, "positive_power: the exponent must be a number");
  if (lua_type(L, 1) == LUA_TNUMBER) {
    double x = lua_tonumber(L, 1);
    lua_pushnumber(L, x > 0 ? std::pow(x, lua_tonumber(L, 2)) : 0.0);
  } else {
    push_ex(L, positive_power(to_ex(L, 1, "base"), to_ex(L, 2, "exponent")));
  }
  return 1;
}

// ---- the model language ----

void claim_name(lua_State *L, const std::string &name, const char *kind) {
  Frontend &f = frontend(L);
  if (!valid_name(name))
    fail(L, std::string(kind) + " name '" + shown(name) + "' is not an identifier (letters, digits, _; at most " +
                std::to_string(MAX_NAME) + " characters)");
  auto it = f.taken.find(name);
  if (it != f.taken.end()) fail(L, "'" + name + "' is already declared at " + it->second);
  f.taken[name] = place(L);
}

std::string checked_text(lua_State *L, const char *s, size_t len, const std::string &what) {
  if (len > MAX_TEXT) fail(L, what + " is longer than " + std::to_string(MAX_TEXT) + " characters");
  for (size_t i = 0; i < len; ++i)
    if ((unsigned char)s[i] < 0x20 || s[i] == 0x7f)
      fail(L, what + " holds a control character (a newline, tab or NUL); write it on one line");
  return std::string(s, len);
}

// Argument i, a string, whole: a NUL inside it stays (and fails the checks of a
// name or a text) instead of cutting it short.
std::string string_arg(lua_State *L, int i) {
  size_t len;
  const char *s = luaL_checklstring(L, i, &len);
  return std::string(s, len);
}

// Argument i, an optional text (nil: empty), checked.
std::string text_arg(lua_State *L, int i, const std::string &what) {
  if (lua_isnoneornil(L, i)) return "";
  size_t len;
  const char *s = lua_tolstring(L, i, &len);
  if (!s || lua_type(L, i) != LUA_TSTRING) fail(L, what + " must be a string");
  return checked_text(L, s, len, what);
}

std::string opt_string(lua_State *L, int tbl, int index, const std::string &what) {
  lua_rawgeti(L, tbl, index);
  std::string r;
  if (lua_type(L, -1) == LUA_TSTRING) {
    size_t len;
    const char *t = lua_tolstring(L, -1, &len);
    r = checked_text(L, t, len, what);
  } else if (!lua_isnil(L, -1)) {
    fail(L, what + " must be a string");
  }
  lua_pop(L, 1);
  return r;
}

int param_missing(lua_State *L) {
  fail(L, std::string("unknown parameter '") + luaL_checkstring(L, 2) + "'");
}

// params { name = { default, "unit", "meaning", fit = true }, ... }
// Returns a table of parameter symbols; a misspelt field is an error.
int l_params(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  Frontend &f = frontend(L);
  std::vector<std::string> names;
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    if (lua_type(L, -2) != LUA_TSTRING) fail(L, "params: every key must be a parameter name");
    size_t len;
    const char *key = lua_tolstring(L, -2, &len);
    names.push_back(std::string(key, len));
    lua_pop(L, 1);
  }
  std::sort(names.begin(), names.end());  // pairs() order is not deterministic
  lua_newtable(L);
  int result = lua_gettop(L);
  for (const std::string &name : names) {
    claim_name(L, name, "parameter");
    lua_getfield(L, 1, name.c_str());
    int spec = lua_gettop(L);
    Param p;
    p.name = name;
    p.where = place(L);
    if (lua_type(L, spec) == LUA_TNUMBER) {
      p.value = lua_tonumber(L, spec);
    } else if (lua_type(L, spec) == LUA_TTABLE) {
      lua_rawgeti(L, spec, 1);
      if (lua_type(L, -1) != LUA_TNUMBER)
        fail(L, "parameter '" + name + "': its first entry, the default value, must be a number");
      p.value = lua_tonumber(L, -1);
      lua_pop(L, 1);
      p.unit = opt_string(L, spec, 2, "parameter '" + name + "': the unit");
      p.meaning = opt_string(L, spec, 3, "parameter '" + name + "': the meaning");
      lua_getfield(L, spec, "fit");
      p.fit = lua_toboolean(L, -1);
      lua_pop(L, 1);
    } else {
      fail(L, "parameter '" + name + "' must be { default, unit, meaning }");
    }
    if (!std::isfinite(p.value)) fail(L, "parameter '" + name + "': default is not finite");
    p.sym = realsymbol(name);
    f.model.symbols.add(p.sym, SymKind::Param, int(f.model.params.size()));
    f.model.params.push_back(p);
    push_ex(L, p.sym);
    lua_setfield(L, result, name.c_str());
    lua_pop(L, 1);
  }
  lua_newtable(L);
  lua_pushcfunction(L, guard<param_missing>);
  lua_setfield(L, -2, "__index");
  ttb_sandbox_lock(L, -1);
  lua_setmetatable(L, result);
  return 1;
}

// coord("name", "unit", "meaning") -> the coordinate q; dot(q) is its velocity.
int l_coord(lua_State *L) {
  std::string name = string_arg(L, 1);
  claim_name(L, name, "coordinate");
  Frontend &f = frontend(L);
  Coord c;
  c.name = name;
  c.unit = text_arg(L, 2, "coordinate '" + name + "': the unit");
  c.meaning = text_arg(L, 3, "coordinate '" + name + "': the meaning");
  c.where = place(L);
  c.q = realsymbol(name);
  c.qd = realsymbol("d" + name);
  c.qdd = realsymbol("dd" + name);
  int index = int(f.model.coords.size());
  f.model.symbols.add(c.q, SymKind::Q, index);
  f.model.symbols.add(c.qd, SymKind::Qd, index);
  f.model.symbols.add(c.qdd, SymKind::Qdd, index);
  f.model.coords.push_back(c);
  f.model.Q.push_back(0);
  push_ex(L, c.q);
  return 1;
}

int l_dot(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "dot's argument");
  if (depends(f.model, e).qdd || depends(f.model, e).field_acc)
    fail(L, "dot: the argument already holds accelerations");
  push_ex(L, total_derivative(f.model, e));
  return 1;
}

int l_ddot(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "ddot's argument");
  Dependence d = depends(f.model, e);
  if (d.qd || d.qdd || d.field_rate || d.field_acc)
    fail(L, "ddot: the argument must be a position expression (no velocities)");
  push_ex(L, total_derivative(f.model, total_derivative(f.model, e)));
  return 1;
}

void contributed(lua_State *L, const std::string &what, const ex &e) {
  frontend(L).model.contributions.push_back({what, e, place(L)});
}

int l_kinetic(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "kinetic energy");
  Dependence d = depends(f.model, e);
  if (d.qdd) fail(L, "kinetic energy must not hold accelerations");
  if (d.field)
    fail(L, "kinetic energy must not hold a substructure's field: a mass moving with the rail "
            "(rigid contact) is not supported on a finite-element track; couple the wheel "
            "through a contact spring (ttb.contact hertz or unilateral)");
  if (!at_most_degree_in_velocities(f.model, e, 2))
    fail(L, "kinetic energy is of degree higher than two in the velocities");
  f.model.kinetic.push_back({e, place(L)});
  contributed(L, "kinetic energy", e);
  return 0;
}

int l_potential(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "potential energy");
  Dependence d = depends(f.model, e);
  if (d.qd || d.qdd || d.field_rate || d.field_acc)
    fail(L, "potential energy must not depend on velocities or accelerations");
  f.model.V.push_back(e);
  contributed(L, "potential energy", e);
  return 0;
}

int l_dissipation(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "dissipation function");
  if (depends(f.model, e).qdd || depends(f.model, e).field_acc)
    fail(L, "dissipation function must not hold accelerations");
  if (!at_most_degree_in_velocities(f.model, e, 2))
    fail(L, "Rayleigh dissipation is of degree higher than two in the velocities");
  f.model.D.push_back(e);
  contributed(L, "dissipation function", e);
  return 0;
}

// load(F, e): a force F acting along the displacement e of a point;
// its generalised forces are F de/dq.
int l_load(lua_State *L) {
  Frontend &f = frontend(L);
  ex F = model_ex(L, 1, "force");
  ex e = model_ex(L, 2, "displacement");
  if (depends(f.model, F).qdd || depends(f.model, F).field_acc)
    fail(L, "load: the force must not hold accelerations");
  Dependence de = depends(f.model, e);
  if (de.qd || de.qdd || de.field_rate || de.field_acc)
    fail(L, "load: the displacement must be a position expression");
  for (int i : f.model.symbols.in(e, SymKind::Q)) f.model.Q[i] += F * e.diff(f.model.coords[i].q);
  for (int k : f.model.symbols.in(e, SymKind::Field))
    f.model.point_loads[k] += F * e.diff(f.model.points[k].sym);
  contributed(L, "load", F * e);
  return 0;
}

int coord_index(lua_State *L, int i) {
  Frontend &f = frontend(L);
  ex e = to_ex(L, i, "coordinate");
  for (size_t k = 0; k < f.model.coords.size(); ++k)
    if (e.is_equal(f.model.coords[k].q)) return int(k);
  fail(L, "expected a coordinate made by coord()");
}

// force(q, F): generalised force F on coordinate q.
int l_force(lua_State *L) {
  Frontend &f = frontend(L);
  int k = coord_index(L, 1);
  ex F = model_ex(L, 2, "force");
  if (depends(f.model, F).qdd || depends(f.model, F).field_acc)
    fail(L, "force must not hold accelerations");
  f.model.Q[k] += F;
  contributed(L, "force on " + f.model.coords[k].name, F);
  return 0;
}

// The options table at index idx of output `name` holds only the keys
// `relative` and `event`: a misspelt one would be ignored silently.
void check_output_options(lua_State *L, int idx, const std::string &name) {
  if (!lua_istable(L, idx))
    fail(L, "output '" + name + "': the options must be a table { relative = ..., event = ... }");
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1);  // the value; the key stays for lua_next
    const char *key = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : nullptr;
    if (!key || (std::strcmp(key, "relative") != 0 && std::strcmp(key, "event") != 0))
      fail(L, "output '" + name + "': unknown option " +
                  (key ? "'" + shown(key) + "'" : std::string("(a key that is not a name)")) +
                  " (relative or event)");
  }
}

// output("name", e, "unit", { relative = true, event = true }); an event
// output's zero crossings are located by the integrators (ttb_integrate.h).
int l_output(lua_State *L) {
  Frontend &f = frontend(L);
  std::string name = string_arg(L, 1);
  if (!valid_name(name)) fail(L, "output name '" + shown(name) + "' is not an identifier");
  if (f.outputs.count(name)) fail(L, "output '" + name + "' is declared twice");
  Output o;
  o.name = name;
  o.value = model_ex(L, 2, "output");
  o.unit = text_arg(L, 3, "output '" + name + "': the unit");
  o.where = place(L);
  if (!lua_isnoneornil(L, 4)) {
    check_output_options(L, 4, name);
    lua_getfield(L, 4, "relative");
    o.relative = lua_toboolean(L, -1);
    lua_pop(L, 1);
    lua_getfield(L, 4, "event");
    o.event = lua_toboolean(L, -1);
    lua_pop(L, 1);
    if (o.event && (depends(f.model, o.value).qdd || depends(f.model, o.value).field_acc))
      fail(L, "output '" + name + "': an event output must not hold accelerations");
  }
  f.model.outputs.push_back(o);
  contributed(L, "output '" + name + "'", o.value);
  f.outputs.insert(name);
  return 0;
}

// report("name", e, "unit"): a derived quantity of the parameters.
int l_report(lua_State *L) {
  Frontend &f = frontend(L);
  std::string name = string_arg(L, 1);
  if (!valid_name(name)) fail(L, "report name '" + shown(name) + "' is not an identifier");
  for (const Report &r : f.model.reports)
    if (r.name == name) fail(L, "report '" + name + "' is declared twice, first at " + r.where);
  Report r;
  r.name = name;
  r.value = model_ex(L, 2, "report");
  if (depends(f.model, r.value).any_state()) fail(L, "report '" + name + "' must depend on parameters only");
  r.unit = text_arg(L, 3, "report '" + name + "': the unit");
  r.where = place(L);
  f.model.reports.push_back(r);
  contributed(L, "report '" + name + "'", r.value);
  return 0;
}

// ---- substructures (ttb_substructure.h) ----

// Keys of an options table that are not in `known`: a misspelt one would be
// ignored silently.
void check_keys(lua_State *L, int idx, const std::set<std::string> &known, const std::string &what) {
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1);
    const char *key = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : nullptr;
    if (!key || !known.count(key)) {
      std::string list;
      for (const std::string &k : known) list += (list.empty() ? "" : ", ") + k;
      fail(L, what + ": unknown key " + (key ? "'" + shown(key) + "'" : std::string("(not a name)")) +
                  " (" + list + ")");
    }
  }
}

// Field `key` of the table at idx, a plain number (the layout is structural:
// numbers when the model is generated), or `fallback` when absent (NaN:
// required).
double layout_number(lua_State *L, int idx, const char *key, double fallback, const std::string &what) {
  lua_getfield(L, idx, key);
  double v = fallback;
  if (!lua_isnil(L, -1)) {
    if (lua_type(L, -1) != LUA_TNUMBER)
      fail(L, what + ": " + key + " must be a number (the layout is fixed when the model is "
                               "generated; use arg() to vary it)");
    v = lua_tonumber(L, -1);
  }
  lua_pop(L, 1);
  if (!std::isfinite(v)) fail(L, what + ": " + key + " must be given as a finite number");
  return v;
}

// A list of numbers at field `key` (absent: none), at most `max`.
int layout_list(lua_State *L, int idx, const char *key, double *out, int max, const std::string &what) {
  lua_getfield(L, idx, key);
  int n = 0;
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) fail(L, what + ": " + key + " must be a list of numbers");
    n = int(luaL_len(L, -1));
    if (n > max) fail(L, what + ": " + key + " holds more than " + std::to_string(max) + " positions");
    for (int i = 1; i <= n; ++i) {
      lua_rawgeti(L, -1, i);
      if (lua_type(L, -1) != LUA_TNUMBER || !std::isfinite(lua_tonumber(L, -1)))
        fail(L, what + ": " + key + "[" + std::to_string(i) + "] must be a finite number");
      out[i - 1] = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  return n;
}

// Field `key` of the table at idx as a parameter expression (absent: 0).
ex property(lua_State *L, int idx, const char *key, const std::string &what) {
  lua_getfield(L, idx, key);
  ex e = 0;
  if (!lua_isnil(L, -1)) {
    e = model_ex(L, -1, (what + ": " + key).c_str());
    if (depends(frontend(L).model, e).any_state())
      fail(L, what + ": " + key + " must be a parameter expression (no time, no coordinates)");
  }
  lua_pop(L, 1);
  return e;
}

// One choice among names at field `key` (absent: the first).
int layout_choice(lua_State *L, int idx, const char *key, std::initializer_list<const char *> names,
                  const std::string &what) {
  lua_getfield(L, idx, key);
  int r = 0;
  if (!lua_isnil(L, -1)) {
    const char *v = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
    r = -1;
    int k = 0;
    std::string list;
    for (const char *n : names) {
      if (std::strcmp(v, n) == 0) r = k;
      list += (k++ ? ", " : "") + std::string(n);
    }
    if (r < 0) fail(L, what + ": " + key + " must be one of " + list);
  }
  lua_pop(L, 1);
  return r;
}

// substructure { name, kind = "track" | "beam" | "track2", layout numbers, props = { ... } }
// -> its index, for field(s, line, order, x). Checked and sized at once by the
// runtime's own layout code (ttb_sub_new), so the model knows its DOFs.
int l_substructure(lua_State *L) {
  Frontend &f = frontend(L);
  luaL_checktype(L, 1, LUA_TTABLE);
  Substructure sub;
  lua_getfield(L, 1, "name");
  sub.name = lua_type(L, -1) == LUA_TSTRING ? string_arg(L, -1) : std::string();
  lua_pop(L, 1);
  claim_name(L, sub.name, "substructure");
  std::string what = "substructure '" + sub.name + "'";
  check_keys(L, 1, {"name", "kind", "x_a", "x_b", "l_s", "sleeper_offset", "rail_per_bay", "ends",
                    "decks", "elements", "inner", "props", "b_r", "b_b"}, what);
  ttb_sub_spec &sp = sub.spec;
  const ttb_sub_kind kinds[] = {TTB_SUB_TRACK, TTB_SUB_BEAM, TTB_SUB_TRACK2};
  sp.kind = kinds[layout_choice(L, 1, "kind", {"track", "beam", "track2"}, what)];
  const bool track = sp.kind == TTB_SUB_TRACK || sp.kind == TTB_SUB_TRACK2;
  sp.x_a = layout_number(L, 1, "x_a", NAN, what);
  sp.x_b = layout_number(L, 1, "x_b", NAN, what);
  if (sp.kind != TTB_SUB_TRACK2) {
    lua_getfield(L, 1, "b_r");
    lua_getfield(L, 1, "b_b");
    if (!lua_isnil(L, -1) || !lua_isnil(L, -2))
      fail(L, what + ": b_r and b_b (the rails' and the ballast's lateral offsets) belong to "
                     "kind = \"track2\"");
    lua_pop(L, 2);
  }
  if (track) {
    if (sp.kind == TTB_SUB_TRACK2) {
      sp.b_r = layout_number(L, 1, "b_r", NAN, what);
      sp.b_b = layout_number(L, 1, "b_b", sp.b_r, what);
    }
    sp.l_s = layout_number(L, 1, "l_s", NAN, what);
    sp.sleeper_offset = layout_number(L, 1, "sleeper_offset", 0, what);
    sp.rail_per_bay = int(layout_number(L, 1, "rail_per_bay", 2, what));
    sp.ends = ttb_rail_end(layout_choice(L, 1, "ends", {"free", "pinned", "fixed"}, what));
    lua_getfield(L, 1, "decks");
    int decks = lua_gettop(L);
    if (!lua_isnil(L, decks)) {
      if (!lua_istable(L, decks)) fail(L, what + ": decks must be a list of { from, to, ... }");
      int n = int(luaL_len(L, decks));
      if (n > TTB_SUB_MAX_BRIDGES)
        fail(L, what + ": more than " + std::to_string(TTB_SUB_MAX_BRIDGES) + " decks");
      for (int j = 1; j <= n; ++j) {
        lua_rawgeti(L, decks, j);
        int d = lua_gettop(L);
        std::string dw = what + " deck " + std::to_string(j);
        if (!lua_istable(L, d)) fail(L, dw + " must be a table { from, to, inner, layout }");
        check_keys(L, d, {"from", "to", "inner", "layout"}, dw);
        ttb_sub_deck &dk = sp.deck[j - 1];
        dk.from = layout_number(L, d, "from", NAN, dw);
        dk.to = layout_number(L, d, "to", NAN, dw);
        dk.ninner = layout_list(L, d, "inner", dk.inner, TTB_SUB_MAX_INNER, dw);
        dk.layout = ttb_deck_layout(layout_choice(L, d, "layout", {"bed", "spring", "lumped"}, dw));
        lua_pop(L, 1);
      }
      sp.ndeck = n;
    }
    lua_pop(L, 1);
  } else {
    sp.elements = int(layout_number(L, 1, "elements", NAN, what));
    sp.ninner = layout_list(L, 1, "inner", sp.inner, TTB_SUB_MAX_INNER, what);
  }
  ttb_error err{};
  std::unique_ptr<ttb_sub, void (*)(ttb_sub *)> built(ttb_sub_new(&sp, &err), ttb_sub_free);
  if (!built) fail(L, what + ": " + err.msg);
  sub.ndof = ttb_sub_ndof(built.get());
  sub.nwork = ttb_sub_nwork(built.get());

  // props, in the order of ttb_sub_props
  lua_getfield(L, 1, "props");
  int pr = lua_gettop(L);
  if (!lua_istable(L, pr)) fail(L, what + ": props must be a table of its properties");
  check_keys(L, pr, {"g", "EI", "mu", "a", "b", "k_p", "c_p", "m_s", "k_b", "c_b", "m_b", "k_f",
                     "c_f", "k_w", "c_w", "deck", "I_s"}, what + " props");
  static_assert(offsetof(ttb_sub_props, deck) == kSubOwnProps * sizeof(double), "ttb_sub_props layout");
  static_assert(sizeof(ttb_sub_deck_props) == kSubDeckProps * sizeof(double), "ttb_sub_deck_props layout");
  static_assert(offsetof(ttb_sub_props, I_s) ==
                    offsetof(ttb_sub_props, deck) + TTB_SUB_MAX_BRIDGES * sizeof(ttb_sub_deck_props),
                "ttb_sub_props layout: I_s after the decks");
  static_assert(sizeof(ttb_sub_props) == (15 + 6 * TTB_SUB_MAX_BRIDGES + 1) * sizeof(double),
                "ttb_sub_props layout: doubles only");
  for (int j = 0; j < kSubOwnProps; ++j) sub.props.push_back(property(L, pr, sub_own_props()[j], what));
  lua_getfield(L, pr, "deck");
  int dp = lua_gettop(L);
  int ndp = lua_istable(L, dp) ? int(luaL_len(L, dp)) : 0;
  if (!lua_isnil(L, dp) && !lua_istable(L, dp)) fail(L, what + ": props.deck must be a list");
  // a 3D track (track2): two deck lines a bridge, props.deck[2 j - 1] right, [2 j] left
  const int want = sp.kind == TTB_SUB_TRACK2 ? 2 * sp.ndeck : sp.ndeck;
  if (ndp != want && track)
    fail(L, what + ": props.deck lists " + std::to_string(ndp) + " decks, the layout " +
                std::to_string(want) + (sp.kind == TTB_SUB_TRACK2 ? " (right and left for each "
                                                                   "of its decks)" : ""));
  for (int j = 1; j <= TTB_SUB_MAX_BRIDGES; ++j) {
    if (j <= ndp) {
      lua_rawgeti(L, dp, j);
      int d = lua_gettop(L);
      std::string dw = what + " props.deck[" + std::to_string(j) + "]";
      if (!lua_istable(L, d)) fail(L, dw + " must be a table");
      check_keys(L, d, {"EI", "mu", "a", "b", "k_d", "c_d"}, dw);
      for (int k = 0; k < kSubDeckProps; ++k) sub.props.push_back(property(L, d, sub_deck_props()[k], dw));
      lua_pop(L, 1);
    } else {
      for (int k = 0; k < kSubDeckProps; ++k) sub.props.push_back(0);
    }
  }
  lua_pop(L, 1);
  if (sp.kind != TTB_SUB_TRACK2) {
    lua_getfield(L, pr, "I_s");
    if (!lua_isnil(L, -1)) fail(L, what + ": props.I_s (the sleeper's roll inertia) belongs to "
                                         "kind = \"track2\"");
    lua_pop(L, 1);
  }
  sub.props.push_back(property(L, pr, "I_s", what));
  lua_pop(L, 1);
  // the properties at the parameters' defaults, checked by the runtime's own rules
  {
    ttb_sub_props pr;
    double *v = reinterpret_cast<double *>(&pr);
    exmap defaults = default_values(f.model);
    for (int j = 0; j < kSubProps; ++j) {
      ex e = sub.props[j].subs(defaults, subs_options::no_pattern).evalf();
      v[j] = is_a<numeric>(e) && ex_to<numeric>(e).is_real() ? ex_to<numeric>(e).to_double() : NAN;
    }
    if (ttb_sub_check(built.get(), &pr, &err))
      fail(L, what + " at the parameters' defaults: " + err.msg);
  }
  sub.where = place(L);
  f.model.subs.push_back(sub);
  lua_pushinteger(L, lua_Integer(f.model.subs.size() - 1));
  return 1;
}

// field(s, line, order, x): the order-th x-derivative (0, 1, 2) of line
// `line`'s deflection of substructure s at the position x(t).
int l_field(lua_State *L) {
  Frontend &f = frontend(L);
  lua_Integer s = luaL_checkinteger(L, 1), line = luaL_checkinteger(L, 2),
              order = luaL_checkinteger(L, 3);
  if (s < 0 || s >= lua_Integer(f.model.subs.size())) fail(L, "field: no such substructure");
  const Substructure &sub = f.model.subs[size_t(s)];
  int nlines = sub.spec.kind == TTB_SUB_TRACK    ? 1 + sub.spec.ndeck
               : sub.spec.kind == TTB_SUB_TRACK2 ? 2 + 2 * sub.spec.ndeck
                                                 : 1;
  if (line < 0 || line >= nlines)
    fail(L, "field: substructure '" + sub.name + "' has lines 0 to " + std::to_string(nlines - 1));
  if (order < 0 || order > 2) fail(L, "field: the order is 0 (deflection), 1 (slope) or 2 (curvature)");
  ex x = model_ex(L, 4, "field position");
  Dependence d = depends(f.model, x);
  if (d.q || d.qd || d.qdd || d.field)
    fail(L, "field: the position must be a function of time and parameters only");
  push_ex(L, field_point(f.model, int(s), int(line), int(order), 0, x));
  return 1;
}

// zeta(x): the input's index is an upvalue of its __call, out of a model's reach.
int input_call(lua_State *L) {
  int k = int(lua_tointeger(L, lua_upvalueindex(1)));
  push_ex(L, input(k, 0, to_ex(L, 2, "input position")));
  return 1;
}

// input("name", "unit", "meaning") -> a function of position, zeta(x); its
// derivatives follow from dot() and ddot() through the chain rule.
int l_input(lua_State *L) {
  Frontend &f = frontend(L);
  std::string name = string_arg(L, 1);
  claim_name(L, name, "input");
  Input in;
  in.name = name;
  in.unit = text_arg(L, 2, "input '" + name + "': the unit");
  in.meaning = text_arg(L, 3, "input '" + name + "': the meaning");
  in.where = place(L);
  f.model.inputs.push_back(in);
  lua_newtable(L);
  lua_pushstring(L, name.c_str());
  lua_setfield(L, -2, "name");
  lua_newtable(L);
  lua_pushinteger(L, lua_Integer(f.model.inputs.size() - 1));
  lua_pushcclosure(L, guard<input_call>, 1);
  lua_setfield(L, -2, "__call");
  ttb_sandbox_lock(L, -1);
  lua_setmetatable(L, -2);
  return 1;
}

int l_duration(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "duration");
  if (depends(f.model, e).any_state()) fail(L, "duration must depend on parameters only");
  if (f.model.has_duration) fail(L, "duration is declared twice, first at " + f.duration_where);
  f.duration_where = place(L);
  f.model.duration = e;
  contributed(L, "duration", e);
  f.model.has_duration = true;
  return 0;
}

int l_is_parameter(lua_State *L) {
  Frontend &f = frontend(L);
  if (lua_type(L, 1) == LUA_TNUMBER) {
    lua_pushboolean(L, 1);
  } else {
    lua_pushboolean(L, !depends(f.model, model_ex(L, 1, "argument")).any_state());
  }
  return 1;
}

// value(e): the number e takes at the parameter defaults, or nil when it
// depends on coordinates or time.
int l_value(lua_State *L) {
  Frontend &f = frontend(L);
  if (lua_type(L, 1) == LUA_TNUMBER) {
    lua_pushvalue(L, 1);
    return 1;
  }
  ex e = model_ex(L, 1, "argument");
  if (depends(f.model, e).any_state()) {
    lua_pushnil(L);
    return 1;
  }
  ex v = e.subs(default_values(f.model), subs_options::no_pattern).evalf();
  if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) {
    lua_pushnil(L);
  } else {
    lua_pushnumber(L, ex_to<numeric>(v).to_double());
  }
  return 1;
}

// Names of parameters in e, for messages.
int l_parameters_in(lua_State *L) {
  Frontend &f = frontend(L);
  ex e = model_ex(L, 1, "argument");
  lua_newtable(L);
  int n = 0;
  for (const Param &p : f.model.params)
    if (e.has(p.sym)) {
      lua_pushstring(L, p.name.c_str());
      lua_rawseti(L, -2, ++n);
    }
  return 1;
}

// fail("message"): a model error at the current line, for building blocks.
int l_fail(lua_State *L) { fail(L, luaL_checkstring(L, 1)); }

// arg("NAME", default, "meaning") -> the value ttbgen --arg NAME=VALUE gave,
// else the default: an integer when it is one (for j = 1, MODES works).
int l_arg(lua_State *L) {
  Frontend &f = frontend(L);
  std::string name = string_arg(L, 1);
  claim_name(L, name, "argument");
  Arg a;
  a.name = name;
  if (lua_type(L, 2) != LUA_TNUMBER || !std::isfinite(lua_tonumber(L, 2)))
    fail(L, "argument '" + name + "': the default must be a finite number");
  a.value = lua_tonumber(L, 2);
  a.meaning = text_arg(L, 3, "argument '" + name + "': the meaning");
  a.where = place(L);
  auto given = f.given.find(name);
  if (given != f.given.end()) a.value = given->second;
  f.model.args.push_back(a);
  if (a.value == std::floor(a.value) && std::fabs(a.value) < 9007199254740992.0)
    lua_pushinteger(L, lua_Integer(a.value));
  else
    lua_pushnumber(L, a.value);
  return 1;
}

// An --arg the model declared no arg() for: the names it has.
void check_given(const Model &m, const std::map<std::string, double> &given) {
  for (const auto &g : given) {
    if (std::any_of(m.args.begin(), m.args.end(), [&](const Arg &a) { return a.name == g.first; }))
      continue;
    std::string names;
    for (const Arg &a : m.args) names += (names.empty() ? "" : ", ") + a.name;
    throw Error("model " + m.name + " has no argument " + g.first +
                (names.empty() ? "; it declares none (arg(\"NAME\", default, \"meaning\"))"
                               : "; its arguments: " + names));
  }
}

// ---- running files in the sandbox (ttb_sandbox.h) ----

// Load and run a chunk from path with the model environment as _ENV; leaves
// its results. An error in it comes back as a ModelError, so that the C++
// frames between (require's) unwind properly.
int run_sandboxed(lua_State *L, const std::string &path, int nresults) {
  lua_getfield(L, LUA_REGISTRYINDEX, "ttb.env");
  int status = ttb_sandbox_load(L, path.c_str(), -1);
  if (status == LUA_ERRFILE) throw ModelError(place(L) + ": " + lua_tostring(L, -1));  // e.g. a FIFO
  if (status == LUA_OK) {
    lua_remove(L, -2);
    status = lua_pcall(L, 0, nresults, 0);
  }
  if (status != LUA_OK) {
    std::string message = ttb_sandbox_message(L, status);
    throw ModelError(message);
  }
  return nresults;
}

// The file of block `name` (dotted identifiers, "my.block" -> my/block.lua):
// ttb.<name> from the shipped library, any other as ttb_block_find finds it
// (the model file's folder, then $TTB_PATH); "" when none has it. rel = the
// relative path without .lua.
std::string block_file(const Frontend &f, const std::string &name, std::string &rel) {
  rel.clear();
  for (size_t start = 0;;) {
    size_t dot = name.find('.', start);
    std::string part = name.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!valid_name(part)) return "";
    rel += (rel.empty() ? "" : "/") + part;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (name.rfind("ttb.", 0) == 0)  // not opened here: ttb_sandbox_load refuses a FIFO
    return access((f.libdir + "/" + rel + ".lua").c_str(), R_OK) == 0 ? f.libdir + "/" + rel + ".lua" : "";
  char path[TTB_PATH_MAX];
  return ttb_block_find(f.model_file.c_str(), rel.c_str(), path) == 0 ? path : "";
}

// require "ttb.name" (a shipped block) or "my.block" (a block of the user's
// beside the model file or on $TTB_PATH), loaded once, into the sandbox.
int l_require(lua_State *L) {
  std::string name = string_arg(L, 1);
  Frontend &f = frontend(L);
  lua_getfield(L, LUA_REGISTRYINDEX, "ttb.loaded");
  lua_getfield(L, -1, name.c_str());
  if (!lua_isnil(L, -1)) return 1;
  lua_pop(L, 1);
  std::string rel, path = block_file(f, shown(name) == name ? name : "", rel);
  uint64_t content = TTB_HASH_START;
  if (path.empty())
    fail(L, "require: no building block '" + shown(name) + "' (ttb.<name> from the library, " +
                "others as <folder>/<name>.lua beside the model file or on TTB_PATH)");
  if (name.rfind("ttb.", 0) != 0) {
    if (ttb_hash_file(&content, path.c_str()) != 0) fail(L, "require: cannot read " + path);
    f.model.blocks.push_back({rel, path, content});
  }
  run_sandboxed(L, path, 1);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, -1);
  lua_setfield(L, -3, name.c_str());
  return 1;
}

// The model environment: the sandbox's (ttb_sandbox.h) with the model language.
void build_sandbox(lua_State *L, Frontend &f) {
  ttb_sandbox_push_env(L);
  int env = lua_gettop(L);
  const luaL_Reg language[] = {
      {"params", guard<l_params>},         {"coord", guard<l_coord>},
      {"dot", guard<l_dot>},               {"ddot", guard<l_ddot>},
      {"kinetic", guard<l_kinetic>},       {"potential", guard<l_potential>},
      {"dissipation", guard<l_dissipation>}, {"load", guard<l_load>},
      {"force", guard<l_force>},           {"output", guard<l_output>},
      {"duration", guard<l_duration>},     {"report", guard<l_report>},
      {"input", guard<l_input>},     {"is_parameter", guard<l_is_parameter>},
      {"value", guard<l_value>},           {"parameters_in", guard<l_parameters_in>},
      {"require", guard<l_require>},      {"arg", guard<l_arg>},
      {"span", guard<l_span>},            {"fail", guard<l_fail>},
      {"positive_power", guard<l_positive_power>},
      {"substructure", guard<l_substructure>}, {"field", guard<l_field>},
      {"sin", guard<math1<ex_sin, n_sin>>},    {"cos", guard<math1<ex_cos, n_cos>>},
      {"tan", guard<math1<ex_tan, n_tan>>},    {"exp", guard<math1<ex_exp, n_exp>>},
      {"log", guard<math1<ex_log, n_log>>},    {"sqrt", guard<math1<ex_sqrt, n_sqrt>>},
      {"abs", guard<math1<ex_abs, n_abs>>},    {"sinh", guard<math1<ex_sinh, n_sinh>>},
      {"cosh", guard<math1<ex_cosh, n_cosh>>}, {"atan", guard<math1<ex_atan, n_atan>>},
      {nullptr, nullptr}};
  luaL_setfuncs(L, language, 0);
  push_ex(L, Pi);
  lua_setfield(L, env, "pi");
  push_ex(L, f.model.t);
  lua_setfield(L, env, "t");
  ttb_sandbox_seal(L, env);
  lua_setfield(L, LUA_REGISTRYINDEX, "ttb.env");
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, "ttb.loaded");
}

void register_expressions(lua_State *L) {
  luaL_newmetatable(L, EX_META);
  const luaL_Reg meta[] = {{"__gc", guard<ex_gc>},           {"__tostring", guard<ex_tostring>},
                           {"__add", guard<ex_binary<Add>>}, {"__sub", guard<ex_binary<Sub>>},
                           {"__mul", guard<ex_binary<Mul>>}, {"__div", guard<ex_binary<Div>>},
                           {"__pow", guard<ex_binary<Pow>>}, {"__unm", guard<ex_unm>},
                           {"__lt", guard<ex_compare>},      {"__le", guard<ex_compare>},
                           {nullptr, nullptr}};
  luaL_setfuncs(L, meta, 0);
  ttb_sandbox_lock(L, -1);
  lua_pop(L, 1);
}

// The prelude (ttb/prelude.lua) returns the building blocks every model sees
// without require: spring, gravity, include, ...
void install_prelude(lua_State *L) {
  std::string path = frontend(L).libdir + "/ttb/prelude.lua";
  run_sandboxed(L, path, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, "ttb.env");
  lua_pushnil(L);
  while (lua_next(L, -3)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_rawset(L, -4);
  }
  lua_pop(L, 2);
}

int load_protected(lua_State *L) {
  Frontend *f = static_cast<Frontend *>(lua_touserdata(L, 1));
  register_expressions(L);
  build_sandbox(L, *f);
  install_prelude(L);
  run_sandboxed(L, f->model.source, 0);
  return 0;
}

std::string model_name(const std::string &path) {
  std::string base = path.substr(path.find_last_of('/') + 1);
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".lua") == 0)
    base.resize(base.size() - 4);
  return base;
}

}  // namespace

// e with its velocities scaled, s q', is a polynomial of degree <= degree in s.
bool at_most_degree_in_velocities(const Model &m, const ex &e, int degree) {
  realsymbol s("s");
  exmap scale;
  for (int i : m.symbols.in(e, SymKind::Qd)) scale[m.coords[i].qd] = s * m.coords[i].qd;
  for (int k : m.symbols.in(e, SymKind::Field))
    if (m.points[k].torder == 1) scale[m.points[k].sym] = s * m.points[k].sym;
  return e.subs(scale, subs_options::no_pattern).diff(s, degree + 1).expand().is_zero();
}

exmap default_values(const Model &m) {
  exmap values;
  for (const Param &p : m.params) values[p.sym] = exact_number(p.value);
  return values;
}

namespace {
lua_State *loading = nullptr;  // the state of the model being loaded, for loading_line()
}

const char *loading_line() { return loading ? ttb_sandbox_last_line(loading) : ""; }

Model load_model(const std::string &path, const std::string &libdir,
                 const std::map<std::string, double> &given) {
  ttb_error err;
  if (ttb_input_file(path.c_str(), TTB_SANDBOX_FILE_MAX, "model file", &err) != 0)
    throw Error(path + ": cannot open the model file (" + err.msg + ")");
  Frontend f;
  f.model.symbols.add(f.model.t, SymKind::Time, 0);
  f.model.source = path;
  f.model.name = model_name(path);
  if (!valid_name(f.model.name))
    throw Error(path + ": the file name must be an identifier, it names the model's C symbols");
  f.libdir = libdir;
  f.model_file = path;
  f.chunk = "@" + path;
  f.given = given;

  lua_State *L = ttb_sandbox_open(nullptr);
  if (!L) throw Error("cannot create a Lua state");
  lua_pushlightuserdata(L, &f);
  lua_setfield(L, LUA_REGISTRYINDEX, FRONTEND_KEY);
  lua_pushcfunction(L, guard<load_protected>);
  lua_pushlightuserdata(L, &f);
  loading = L;
  int status = lua_pcall(L, 1, 0, 0);
  loading = nullptr;
  std::string message = status == LUA_OK ? "" : ttb_sandbox_message(L, status);
  ttb_sandbox_close(L);
  if (status != LUA_OK) throw Error(message);
  check_given(f.model, given);
  if (f.model.coords.empty() && f.model.subs.empty()) throw Error(path + ": the model declares no coordinate");
  if (f.model.kinetic.empty() && f.model.subs.empty()) throw Error(path + ": the model has no kinetic energy");
  return std::move(f.model);
}

}  // namespace ttb
