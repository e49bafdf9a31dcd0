// verify.h: stage 5, compile the emitted C and check it before anyone uses it.
//
// The emitted source is compiled with the system C compiler into a shared
// object and loaded. With the default parameters (precompute first: a mass
// matrix that is not positive definite is reported with its coordinate):
//   reports               against GiNaC, and the duration is positive;
// then at random states and times, each input bound to a smooth test profile:
//   rhs                   against a dense solve of GiNaC's M and f;
//   mass                  against GiNaC's M;
//   outputs               against GiNaC's output expressions (q'' from the dense solve);
//   static_residual g     against GiNaC;
//   jac_x                 against central differences of the emitted rhs,
//   jac_p                 ... over the fitted parameters (w recomputed),
//   stiffness K           ... of the emitted g,
//   outputs_jac           dy/dx, dy/dq'' and dy/dp_fit against differences
//                         of the emitted outputs,
//   static_jac_p          against differences of the emitted g over p_fit;
// the sparsity patterns of jac_x and K are checked with them: a difference
// outside the pattern is an error. Any mismatch is a ttb::Error: nothing
// unverified leaves the generator.
#pragma once
#include <string>

#include "emit.h"
#include "ttb_model.h"

namespace ttb {

struct VerifyOptions {
  std::string c_file;       // emitted source, its header beside it
  std::string so_file;      // where the compiled object goes
  std::string include_dir;  // holds ttb_model.h
  int points = 3;
};

struct Verified {
  std::string report;          // a one-line account of what was checked
  double compile_seconds = 0;  // of it, the C compiler's wall time
};

Verified verify_model(const Model &m, const Equations &eq, const VerifyOptions &opt);

// The checks above on a model already compiled and loaded (d, the
// descriptor m's code defines), at `points` random points; the account.
std::string check_model(const Model &m, const Equations &eq, const ttb_model *d, int points);

// Compile c_file into so_file (a shared object), linking the archive
// `kernels` into it when not empty (a model with substructures,
// ttb_kernels_path); throws with the compiler's output.
void compile_shared(const std::string &c_file, const std::string &so_file,
                    const std::string &include_dir, const std::string &kernels = "");

}  // namespace ttb
