/* ttb_random.c: splitmix64 uniforms, Box-Muller normals. */
#include "ttb_random.h"

#include <math.h>

void ttb_rng_seed(ttb_rng *r, uint64_t seed) {
  r->state = seed;
  r->has_spare = 0;
}

#define GOLDEN_GAMMA 0x9e3779b97f4a7c15ULL

/* splitmix64's output for state z: a deviate in (0, 1) from its top 53 bits. */
static double mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return ((double)(z >> 11) + 0.5) / 9007199254740992.0;
}

double ttb_rng_uniform(ttb_rng *r) { return mix(r->state += GOLDEN_GAMMA); }

double ttb_rng_uniform_at(uint64_t seed, uint64_t n) { return mix(seed + (n + 1) * GOLDEN_GAMMA); }

double ttb_rng_gauss(ttb_rng *r) {
  double rad, a;
  if (r->has_spare) {
    r->has_spare = 0;
    return r->spare;
  }
  rad = sqrt(-2.0 * log(ttb_rng_uniform(r)));
  a = 6.283185307179586 * ttb_rng_uniform(r);
  r->spare = rad * sin(a);
  r->has_spare = 1;
  return rad * cos(a);
}
