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
