/*
 * bench_train.h: the shipped models/ttbi_train.lua with other arguments, for
 * the benchmarks that run a train of any length over any number of track modes.
 */
#ifndef BENCH_TRAIN_H
#define BENCH_TRAIN_H

#include "ttb_registry.h"

/* The arguments CARS=cars and MODES=modes of ttbi_train.lua into args.
   Returns 0 or a ttb_status. */
int bench_train_args(int cars, int modes, ttb_model_arg args[2], ttb_error *err);

#endif
