/* ttb_noise.c: splitmix64 uniforms, Box-Muller normals. */
#include "ttb_noise.h"

#include <math.h>

void ttb_noise_seed(ttb_noise *n, uint64_t seed) {
  n->state = seed;
  n->has_spare = 0;
}

/* A uniform deviate in (0, 1). */
static double uniform(ttb_noise *n) {
  uint64_t z = (n->state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}

double ttb_noise_gauss(ttb_noise *n) {
  double r, a;
  if (n->has_spare) {
    n->has_spare = 0;
    return n->spare;
  }
  r = sqrt(-2.0 * log(uniform(n)));
  a = 6.283185307179586 * uniform(n);
  n->spare = r * sin(a);
  n->has_spare = 1;
  return r * cos(a);
}
