// verify.h: stage 5, compile the emitted C and check it before anyone uses it.
//
// The emitted source is compiled with the system C compiler into a shared
// object and loaded. At random states, times and the default parameters:
//   rhs and outputs       against GiNaC's own evaluation of M, f and the
//                         output expressions (q'' from a dense solve);
//   static residual g     against GiNaC;
//   jac_x, jac_p, K       against central finite differences of the emitted
//                         rhs and g, and the sparsity patterns are checked to
//                         hold every non-zero the differences see.
// Any mismatch is a ttb::Error: nothing unverified leaves the generator.
#pragma once
#include <string>

#include "emit.h"

namespace ttb {

struct VerifyOptions {
  std::string c_file;       // emitted source, its header beside it
  std::string so_file;      // where the compiled object goes
  std::string include_dir;  // holds ttb_model.h
  int points = 3;
};

// Returns a one-line account of what was checked.
std::string verify_model(const Model &m, const Equations &eq, const VerifyOptions &opt);

// Compile c_file into so_file (a shared object); throws with the compiler's output.
void compile_shared(const std::string &c_file, const std::string &so_file,
                    const std::string &include_dir);

}  // namespace ttb
