// lua_frontend.h: stage 1 of the generator, load a Lua model file into a Model.
//
// The file runs in a sandbox. Visible are the model language,
//   params { name = { default, "unit", "meaning", fit = true } }   parameters
//   coord("name", "unit")                     a generalised coordinate q
//   t, dot(e), ddot(e)                        time, total time derivatives
//   kinetic(T), potential(V), dissipation(D)  energies (T at most quadratic in q')
//   load(F, e), force(q, F)                   a force along the displacement e of
//                                             a point, a generalised force on q
//   output("name", e, "unit", { relative = true })
//   duration(e), report("name", e, "unit")    of the parameters alone
//   input("name", "unit", "meaning")          a function of position (a table)
//   span(x, a, b)                             1 on [a, b], 0 elsewhere
//   value(e), is_parameter(e), parameters_in(e)   questions building blocks ask
//   arg("NAME", default, "meaning")          a structural argument: the number
//                                             ttbgen --arg NAME=VALUE gives, else
//                                             the default (an integer when it is one)
//   fail("message"), require "ttb.<block>", print(...) (to stderr)
//   sin cos tan exp log sqrt abs sinh cosh atan, pi   on numbers and expressions
// and a safe part of Lua's library: the basic functions without load, dofile,
// io or os; math without random; string without dump; table and unpack.
// `require` loads only the building blocks `ttb.<name>` from the library
// folder. Any mistake stops loading with a ttb::Error naming file and line.
#pragma once
#include <map>
#include <string>

#include "model.h"

namespace ttb {
// libdir is the folder that holds ttb/<block>.lua (the project's models/);
// given the values of the model's arg()s (an error names one it lacks).
Model load_model(const std::string &path, const std::string &libdir,
                 const std::map<std::string, double> &given = {});
// While a model loads, "file:line" of the Lua line last seen running (for the
// message when a limit stops the generator), else "".
const char *loading_line();
}  // namespace ttb
