// test_shipped: the code in generated/ of every shipped model, as the build
// compiles and links it, against GiNaC's equations of the model file.
//
// Reference: each model file loaded and derived again here (lua_frontend,
// lagrange: GiNaC expressions, no expression graph and no emitted C), and
// at 12 random points (state and time) the verifier's checks run on the
// linked descriptor instead of a freshly compiled one: rhs against a dense
// solve of GiNaC's M and f, the mass matrix, outputs and static residual
// against GiNaC, reports against GiNaC, and jac_x, jac_p, K, outputs_jac and
// static_jac_p against central differences of the linked functions, zeros
// outside their sparsity patterns (verify.h has the tolerances). So the
// graph, its derivatives, the loops and the C compiler all stand between
// the two sides.
#include <cstdio>
#include <string>

#include "lagrange.h"
#include "lua_frontend.h"
#include "ttb_shipped.h"
#include "verify.h"

int main(int argc, char **argv) {
  std::string models = argc > 1 ? argv[1] : "models";
  int failures = 0, n = 0;
  for (const ttb_model *const *d = ttb_shipped_models; *d; ++d, ++n) {
    try {
      ttb::Model m = ttb::load_model(models + "/" + (*d)->name + ".lua", models);
      ttb::Equations eq = ttb::derive(m);
      std::printf("%s: %s\n", (*d)->name, ttb::check_model(m, eq, *d, 12).c_str());
    } catch (const std::exception &e) {
      std::fprintf(stderr, "%s: %s\n", (*d)->name, e.what());
      ++failures;
    }
  }
  std::printf("test_shipped: %d models, %d failed\n", n, failures);
  return failures != 0 || n == 0;
}
