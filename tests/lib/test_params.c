/* test_params.c: parameter defaults, overrides and their errors; numbers from text. */
#include <float.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_number.h"
#include "ttb_params.h"

/* ttb_number: subnormals are numbers, underflow to 0 and overflow not. */
static void parse_numbers(void) {
  double v = -1;
  CHECK_INT(ttb_number("1e-308", &v), 0);
  CHECK(v == 1e-308 && v > 0.0 && v < DBL_MIN); /* a subnormal, exactly the literal */
  CHECK_INT(ttb_number("4.9406564584124654e-324", &v), 0);
  CHECK(v > 0.0 && v / 2 == 0.0); /* the smallest subnormal */
  CHECK_INT(ttb_number("0e-999", &v), 0);
  CHECK(v == 0.0);
  CHECK_INT(ttb_number("-2.5", &v), 0);
  CHECK(v == -2.5);
  CHECK_INT(ttb_number("1e-400", &v), -1); /* underflows to zero */
  CHECK_INT(ttb_number("1e400", &v), -1);
  CHECK_INT(ttb_number("inf", &v), -1);
  CHECK_INT(ttb_number("nan", &v), -1);
  CHECK_INT(ttb_number("1x", &v), -1);
  CHECK_INT(ttb_number("", &v), -1);
  CHECK_INT(ttb_number("0x10", &v), -1); /* decimal only: strtod reads 16 */
}

int main(void) {
  const ttb_model *m = &test_chain_model;
  double p[7];
  ttb_error err;
  int i;

  ttb_params_defaults(m, p);
  for (i = 0; i < 7; i++) CHECK(p[i] == m->param_defaults[i]);
  CHECK_INT(ttb_param_index(m, "k2"), CHAIN_K2);
  CHECK_INT(ttb_param_index(m, "k9"), -1);

  CHECK_INT(ttb_params_set(m, p, "k2=1.5e3", &err), TTB_OK);
  CHECK(p[CHAIN_K2] == 1500.0);
  CHECK_INT(ttb_params_set(m, p, "g=-9.81", &err), TTB_OK);
  CHECK(p[CHAIN_G] == -9.81);
  CHECK(p[CHAIN_K1] == m->param_defaults[CHAIN_K1]);

  CHECK_INT(ttb_params_set(m, p, "mm2=3", &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "'mm2'");
  CHECK_CONTAINS(err.msg, "did you mean 'm2'");
  CHECK_INT(ttb_params_set(m, p, "gg=3", &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "did you mean 'g'");
  CHECK_INT(ttb_params_set(m, p, "k3=12abc", &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "'12abc' is not a finite number");
  CHECK_INT(ttb_params_set(m, p, "k3=", &err), TTB_EPARAM);
  CHECK_INT(ttb_params_set(m, p, "k3=nan", &err), TTB_EPARAM);
  CHECK_INT(ttb_params_set(m, p, "k3=1e999", &err), TTB_EPARAM);
  CHECK_INT(ttb_params_set(m, p, "k3", &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "name=value");
  CHECK_INT(ttb_params_set(m, p, "=4", &err), TTB_EPARAM);
  CHECK(p[CHAIN_K3] == m->param_defaults[CHAIN_K3]); /* failures leave p alone */
  CHECK_INT(ttb_params_set(&test_tan_model, p, "a=1", &err), TTB_EPARAM);
  CHECK_CONTAINS(err.msg, "no parameters");
  parse_numbers();
  return test_report("test_params");
}
