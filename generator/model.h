// model.h: a model as the Lua front end leaves it, before any derivation.
//
// Everything is a GiNaC expression in the symbols below: parameters p, time t,
// coordinates q, velocities q' and accelerations q'' (the last only in outputs).
// The Lagrangian stages read this and nothing of Lua.
#pragma once
#include <ginac/ginac.h>

#include <cstdint>
#include <string>
#include <vector>

#include "symbols.h"
#include "ttb_substructure.h"

namespace ttb {

// A place in a model file ("models/three_mass.lua:12"), for error messages.
using SourcePlace = std::string;

struct Param {
  std::string name, unit, meaning;
  double value = 0;     // default
  bool fit = false;     // marked for fitting: gets a column of dF/dp
  SourcePlace where;
  GiNaC::realsymbol sym;
};

struct Coord {
  std::string name, unit, meaning;
  SourcePlace where;
  GiNaC::realsymbol q, qd, qdd;
};

// A block of the user's the model loaded (ttb_blocks.h): its relative path
// ("my/block"), the file found and the hash of the content that was read.
struct UserBlock {
  std::string rel, path;
  uint64_t content;
};

struct Output {
  std::string name, unit;
  SourcePlace where;
  GiNaC::ex value;
  bool relative = false;  // reported as change from its value at the initial time
  bool event = false;     // its zero crossings are located (an event function)
};

// A function of position supplied at run time (a table), e.g. an irregularity.
struct Input {
  std::string name, unit, meaning;
  SourcePlace where;
};

// A linear substructure held as sparse data (ttb_substructure.h): its
// layout in numbers, its properties as parameter expressions (one per double
// of ttb_sub_props, in that struct's order), its DOF and work counts.
struct Substructure {
  std::string name;
  ttb_sub_spec spec{};
  std::vector<GiNaC::ex> props;  // kSubProps entries, as ttb_sub_props lays them out
  int ndof = 0;     // its DOFs (ttb_sub_ndof of the layout)
  long nwork = 0;   // doubles of its assembled values (ttb_sub_nwork)
  SourcePlace where;
};
constexpr int kSubProps = int(sizeof(ttb_sub_props) / sizeof(double));
// The names of ttb_sub_props' doubles as the model language's props table
// spells them: its own (kSubOwnProps, in order), then each deck's
// (kSubDeckProps), then I_s.
constexpr int kSubOwnProps = 15, kSubDeckProps = 6;
inline const char *const *sub_own_props() {
  static const char *const own[kSubOwnProps] = {"g", "EI", "mu", "a", "b", "k_p", "c_p", "m_s",
                                                "k_b", "c_b", "m_b", "k_f", "c_f", "k_w", "c_w"};
  return own;
}
inline const char *const *sub_deck_props() {
  static const char *const deck[kSubDeckProps] = {"EI", "mu", "a", "b", "k_d", "c_d"};
  return deck;
}
// Property j of ttb_sub_props by name: "EI", "deck[2].k_d", "I_s".
inline std::string sub_prop_name(int j) {
  if (j < kSubOwnProps) return sub_own_props()[j];
  int d = (j - kSubOwnProps) / kSubDeckProps, k = (j - kSubOwnProps) % kSubDeckProps;
  if (d >= TTB_SUB_MAX_BRIDGES) return "I_s";
  return "deck[" + std::to_string(d + 1) + "]." + sub_deck_props()[k];
}

// The field of substructure `sub` on its line `line` at the position x(t) (a
// function of time and parameters): its order-th derivative in x, of the
// DOFs' values (torder 0), velocities (1) or accelerations (2). To the
// equations it is a symbol whose value the runtime computes from the state
// by the shape functions; its time derivative is the point of torder + 1
// plus dx/dt times the point of order + 1.
struct FieldPoint {
  int sub = 0, line = 0, order = 0, torder = 0;
  GiNaC::ex x;
  GiNaC::realsymbol sym;
};

// A quantity of the parameters alone (a bare-beam frequency, a critical speed).
struct Report {
  std::string name, unit;
  SourcePlace where;
  GiNaC::ex value;
};

// A structural argument, arg("NAME", default, "meaning"): a number the model
// file reads while it loads (cars, modes), given by ttbgen --arg NAME=VALUE.
struct Arg {
  std::string name, meaning;
  double value = 0;  // the one given, else the default
  SourcePlace where;
};

// One contribution to the kinetic energy, kept apart so that the mass-matrix
// structure (constant part plus low-rank updates) can be read off it.
struct KineticTerm {
  GiNaC::ex value;
  SourcePlace where;
};

// What a line of the model file contributed (an energy, a force, an output,
// ...), to name that line when the model cannot be evaluated (blame.h).
struct Contribution {
  std::string what;  // "potential energy", "output 'x'", ...
  GiNaC::ex value;
  SourcePlace where;
};

struct Model {
  std::string name;    // C identifier, from the file name
  std::string source;  // the model file as given
  std::vector<Param> params;
  std::vector<Coord> coords;
  GiNaC::realsymbol t{"t"};
  std::vector<KineticTerm> kinetic;
  // The potential energy and the dissipation function as the sums of what
  // the model file declared, term by term: each touches few coordinates.
  GiNaC::exvector V, D;
  std::vector<GiNaC::ex> Q;  // generalised forces, one per coordinate
  SymbolTable symbols;       // every parameter, t, q, q' and q'' by index
  std::vector<Output> outputs;
  std::vector<Input> inputs;
  std::vector<Report> reports;
  std::vector<Arg> args;     // in the order declared
  std::vector<Substructure> subs;
  std::vector<FieldPoint> points;    // every field point the model reads
  std::vector<GiNaC::ex> point_loads;  // per point: the loads' generalised force on it
  std::vector<Contribution> contributions;
  std::vector<UserBlock> blocks;  // the user's blocks it loaded, in order (not the library's)
  GiNaC::ex duration;        // default end time, a parameter expression
  bool has_duration = false;

  GiNaC::ex kinetic_energy() const {
    GiNaC::ex T = 0;
    for (const auto &k : kinetic) T += k.value;
    return T;
  }
};

// Substitution that puts the parameter defaults in.
GiNaC::exmap default_values(const Model &m);

// Whether e, its velocities scaled to s q', is a polynomial of degree at most
// `degree` in s (kinetic energies and dissipation: 2; a mass square's root: 1).
bool at_most_degree_in_velocities(const Model &m, const GiNaC::ex &e, int degree);

}  // namespace ttb
