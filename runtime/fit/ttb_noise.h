/*
 * ttb_noise.h: reproducible Gaussian noise for synthetic data (splitmix64
 * and Box-Muller), the same on every platform for a given seed.
 */
#ifndef TTB_NOISE_H
#define TTB_NOISE_H

#include <stdint.h>

typedef struct ttb_noise {
  uint64_t state;
  double spare;
  int has_spare;
} ttb_noise;

void ttb_noise_seed(ttb_noise *n, uint64_t seed);

/* A standard normal deviate. */
double ttb_noise_gauss(ttb_noise *n);

#endif
