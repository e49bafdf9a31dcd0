/* test_instance.c: the test models set up as instances (test_models.h). */
#include <stdio.h>
#include <stdlib.h>

#include "test_models.h"

ttb_instance *test_instance(const ttb_model *m, const double *p) {
  ttb_error err;
  ttb_instance *in = ttb_instance_new(m, &err);
  if (in && p) ttb_instance_set_params(in, p);
  if (!in || ttb_instance_update(in, &err)) {
    fprintf(stderr, "test_instance %s: %s\n", m->name, err.msg);
    exit(2);
  }
  return in;
}
