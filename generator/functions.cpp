#include "functions.h"

#include <sstream>

namespace ttb {
using namespace GiNaC;

static ex span_eval(const ex &x, const ex &a, const ex &b) {
  if (is_a<numeric>(x) && is_a<numeric>(a) && is_a<numeric>(b)) {
    const numeric &xv = ex_to<numeric>(x);
    return (xv >= ex_to<numeric>(a) && xv <= ex_to<numeric>(b)) ? ex(1) : ex(0);
  }
  return span(x, a, b).hold();
}

static ex span_evalf(const ex &x, const ex &a, const ex &b) {
  return span_eval(x.evalf(), a.evalf(), b.evalf());
}

static ex span_deriv(const ex &, const ex &, const ex &, unsigned) { return 0; }

REGISTER_FUNCTION(span, eval_func(span_eval).evalf_func(span_evalf).derivative_func(span_deriv))
}  // namespace ttb

namespace ttb {
std::string to_text(const GiNaC::ex &e) {
  std::ostringstream s;
  s << e;
  return s.str();
}
}  // namespace ttb
