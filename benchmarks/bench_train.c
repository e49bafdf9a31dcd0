/* bench_train.c: the arguments of a train of the benchmarks (bench_train.h). */
#include "bench_train.h"

#include <stdio.h>

int bench_train_args(int cars, int modes, ttb_model_arg args[2], ttb_error *err) {
  char text[2][64];
  snprintf(text[0], sizeof text[0], "CARS=%d", cars);
  snprintf(text[1], sizeof text[1], "MODES=%d", modes);
  if (ttb_model_arg_parse(text[0], &args[0], err) || ttb_model_arg_parse(text[1], &args[1], err))
    return err->status;
  return 0;
}
