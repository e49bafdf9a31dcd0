/*
 * bench_crossing: wall time of one crossing of each shipped model with the
 * paper's integrator, classical RK4 at a fixed step (default 1e-4 s), from the
 * static equilibrium to the model's duration; and the cost of one rhs call.
 * Prints figures, asserts nothing: speed targets live here, not in tests.
 *   bench_crossing [model] [dt] [repeats]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ttb_integrate.h"
#include "ttb_registry.h"
#include "ttb_shipped.h"
#include "ttb_static.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int quiet(void *ctx, double t, const double *x, const double *xdot, ttb_error *err) {
  (void)ctx, (void)t, (void)x, (void)xdot, (void)err;
  return 0;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void bench(const ttb_model *m, double dt, int repeats) {
  double *w = calloc(m->nwork + 1, sizeof(double)), *x0 = calloc(m->nx, sizeof(double));
  double *xd = calloc(m->nx, sizeof(double)), t_end = 1, times[64], t0;
  ttb_integrate_opts o;
  ttb_integrate_stats st;
  ttb_error err;
  long calls = 200000, i;
  int r;
  if (m->duration) m->duration(m->param_defaults, &t_end);
  if (m->precompute(m->param_defaults, w)) {
    printf("%-16s precompute failed at the defaults\n", m->name);
    return;
  }
  if (ttb_initial_state(m, m->param_defaults, w, 0, x0, &err))
    memset(x0, 0, sizeof(double) * m->nx); /* no static equilibrium: from rest */
  ttb_integrate_defaults(&o);
  o.method = ttb_rk4;
  o.dt = dt;
  o.out_every = 1000000000L;
  for (r = 0; r < repeats; ++r) {
    t0 = now();
    if (ttb_integrate(m, m->param_defaults, w, 0, x0, t_end, &o, quiet, NULL, &st, &err)) {
      printf("%-16s failed: %s\n", m->name, err.msg);
      return;
    }
    times[r] = now() - t0;
  }
  qsort(times, repeats, sizeof(double), cmp);
  t0 = now();
  for (i = 0; i < calls; ++i) m->rhs(0.5 * t_end, x0, m->param_defaults, w, xd);
  printf("%-16s %4d states  RK4 dt %.0e to t = %.4g s: %ld steps, median %.1f ms (min %.1f) "
         "over %d runs; rhs %.0f ns/call\n",
         m->name, m->nx, dt, t_end, st.steps, 1e3 * times[repeats / 2], 1e3 * times[0], repeats,
         1e9 * (now() - t0) / calls);
  free(w);
  free(x0);
  free(xd);
}

int main(int argc, char **argv) {
  const char *only = argc > 1 ? argv[1] : NULL;
  double dt = argc > 2 ? atof(argv[2]) : 1e-4;
  int repeats = argc > 3 ? atoi(argv[3]) : 5, k;
  if (repeats < 1 || repeats > 64) repeats = 5;
  for (k = 0; ttb_shipped_models[k]; ++k)
    if (!only || strcmp(only, ttb_shipped_models[k]->name) == 0) bench(ttb_shipped_models[k], dt, repeats);
  return 0;
}
