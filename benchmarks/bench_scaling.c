/*
 * bench_scaling: how generation and the generated code grow with the model.
 * Prints figures, asserts nothing.
 *
 * Models: the shipped models/ttbi_train.lua (the paper's track and bridge
 * under a train of coupled cars, bench_train.h) at 1, 2, 4 and 8 cars with
 * 4, 8 and 16 sine modes per track layer (its arguments CARS and MODES),
 * generated into a private folder. For each, ttbgen generates and verifies it (--so), and the figures are:
 *   coordinates; operations per rhs (accelerations and rhs) and per jac_x,
 *   as ttbgen counts them; the emitted C (source and header, bytes); the
 *   wall time of every stage, the C compiler's share of verify, and the
 *   whole run; the peak memory of the generator and of the C compiler (as
 *   ttbgen reports them); the time of one rhs evaluation of the verified
 *   shared object (best of 5 batches of at least 0.2 s, at the static
 *   equilibrium of t = 0, at t = 0.3 t_end) and per operation.
 *   bench_scaling [--gen TTBGEN] [--lib LIBDIR] [--include DIR] [CARSxMODES ...]
 * --gen runs another ttbgen (an older build, for a figure before a change);
 * an older ttbgen may not print the compile time or the memory ("-").
 */
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bench_train.h"
#include "ttb_fs.h"
#include "ttb_instance.h"
#include "ttb_interrupt.h"
#include "ttb_parallel.h"
#include "ttb_paths.h"
#include "ttb_spawn.h"

#ifndef BENCH_SOURCE_MODELS
#define BENCH_SOURCE_MODELS "models"
#endif

typedef struct figures {
  int nq;
  long ops_rhs, ops_jac, bytes;
  double load, derive, emit, verify, compile, total, wall; /* seconds; compile < 0: not told */
  long mem_gen, mem_cc;                                     /* MiB; < 0: not told */
  double ns_rhs;
} figures;

/* The number after `key` in text, or fallback. */
static double after(const char *text, const char *key, double fallback) {
  const char *at = strstr(text, key);
  return at ? strtod(at + strlen(key), NULL) : fallback;
}

static void parse_log(const char *log, const char *name, figures *f) {
  char key[300];
  snprintf(key, sizeof key, "ttbgen: %s: ", name);
  f->nq = (int)after(log, key, -1);
  f->ops_rhs = (long)after(log, "operations: accelerations ", 0) + (long)after(log, ", rhs ", 0);
  f->ops_jac = (long)after(log, ", jac_x ", 0);
  f->load = after(log, "time: load ", NAN);
  f->derive = after(log, "derive ", NAN);
  f->emit = after(log, "emit ", NAN);
  f->verify = after(log, "verify ", NAN);
  f->compile = after(log, "(compile ", -1);
  f->total = after(log, "total ", NAN);
  f->mem_gen = (long)after(log, "peak memory: generator ", -1);
  f->mem_cc = (long)after(log, "C compiler ", -1);
}

/* ns per rhs of the shared object so at the equilibrium of t = 0. */
static double time_rhs(const char *so, const char *name, ttb_error *err) {
  char symbol[300];
  void *dl = dlopen(so, RTLD_NOW | RTLD_LOCAL);
  const ttb_model *m;
  ttb_instance *in = NULL;
  double best = INFINITY, *xdot = NULL, t;
  int batch;
  if (!dl) return ttb_fail(err, TTB_EDLOPEN, "%s", dlerror()), NAN;
  snprintf(symbol, sizeof symbol, "%s_model", name);
  if (!(m = dlsym(dl, symbol)) || m->abi != TTB_MODEL_ABI) {
    ttb_fail(err, TTB_EABI, "%s: no %s of this ABI", so, symbol);
    dlclose(dl);
    return NAN;
  }
  if ((in = ttb_instance_new(m, err)) && ttb_instance_equilibrium(in, 0.0, err) == 0 &&
      (xdot = malloc(sizeof(double) * (size_t)m->nx))) {
    t = 0.3 * in->t_end;
    for (batch = 0; batch < 5; batch++) {
      long n = 0, reps = 1000;
      double t0 = ttb_now(), dt;
      do {
        long k;
        for (k = 0; k < reps; k++) m->rhs(t, in->x0, in->p, in->w, xdot);
        n += reps;
      } while ((dt = ttb_now() - t0) < 0.2);
      best = fmin(best, 1e9 * dt / (double)n);
    }
  }
  free(xdot);
  ttb_instance_free(in);
  dlclose(dl);
  return best;
}

static int bench(const char *gen, const char *lib, const char *inc, const char *dir, int cars,
                 int modes, figures *f, ttb_error *err) {
  const char *name = "ttbi_train";
  char out[4096], log_path[4200], so[4200], c_file[4200], h_file[4200], given[2][200];
  char *argv[16], *log;
  const char *temporaries[5] = {so, c_file, h_file, log_path, out};
  ttb_model_arg args[2];
  ttb_child child;
  struct stat st;
  double t0;
  int rc, i = 0;
  memset(f, 0, sizeof *f);
  snprintf(out, sizeof out, "%s/%s_%dx%d", dir, name, cars, modes);
  snprintf(log_path, sizeof log_path, "%s.log", out);
  snprintf(c_file, sizeof c_file, "%s/%s.c", out, name);
  snprintf(h_file, sizeof h_file, "%s/%s.h", out, name);
  snprintf(so, sizeof so, "%s/%s.so", out, name);
  for (i = 0; i < 5; i++) ttb_cleanup_add(temporaries[i]);  /* should the benchmark be stopped */
  if ((rc = bench_train_args(cars, modes, args, err)) || (rc = ttb_mkdirs(out, err))) return rc;
  for (i = 0; i < 2; i++) snprintf(given[i], sizeof given[i], "%.128s=%.31s", args[i].name, args[i].value);
  i = 0;
  argv[i++] = (char *)gen, argv[i++] = BENCH_SOURCE_MODELS "/ttbi_train.lua";
  argv[i++] = "--out", argv[i++] = out;
  argv[i++] = "--arg", argv[i++] = given[0], argv[i++] = "--arg", argv[i++] = given[1];
  argv[i++] = "--so", argv[i++] = "--lib", argv[i++] = (char *)lib;
  argv[i++] = "--include", argv[i++] = (char *)inc, argv[i] = NULL;
  t0 = ttb_now();
  if ((rc = ttb_spawn(&child, argv, log_path, 0, err)) == 0)
    rc = ttb_spawn_wait(&child, "ttbgen", err);
  f->wall = ttb_now() - t0;
  if (!(log = ttb_read_text(log_path, 1L << 20, "the ttbgen log", NULL))) log = calloc(1, 1);
  if (rc) {
    fprintf(stderr, "%s\n", log ? log : "");
  } else {
    parse_log(log, name, f);
    f->bytes = (stat(c_file, &st) == 0 ? (long)st.st_size : 0) +
               (stat(h_file, &st) == 0 ? (long)st.st_size : 0);
    f->ns_rhs = time_rhs(so, name, err);
    if (isnan(f->ns_rhs)) rc = err->status;
  }
  free(log);
  for (i = 0; i < 5; i++) {
    if (i < 4) remove(temporaries[i]);
    else rmdir(temporaries[i]);
    ttb_cleanup_drop(temporaries[i]);
  }
  return rc;
}

static void print_mib(long v) {
  if (v < 0) printf(" %6s", "-");
  else printf(" %6ld", v);
}

int main(int argc, char **argv) {
  static const int all_cars[] = {1, 2, 4, 8}, all_modes[] = {4, 8, 16};
  char gen[4096], lib[4096], inc[4096], dir[] = "/tmp/ttb_bench_scaling.XXXXXX";
  int cars[64], modes[64], n = 0, i, j;
  double ns_op_min = INFINITY, ns_op_max = 0;
  ttb_generator_path(gen, sizeof gen);
  ttb_library_path(lib, sizeof lib);
  ttb_include_path(inc, sizeof inc);
  for (i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--gen") && i + 1 < argc) snprintf(gen, sizeof gen, "%s", argv[++i]);
    else if (!strcmp(argv[i], "--lib") && i + 1 < argc) snprintf(lib, sizeof lib, "%s", argv[++i]);
    else if (!strcmp(argv[i], "--include") && i + 1 < argc) snprintf(inc, sizeof inc, "%s", argv[++i]);
    else if (n < 64 && sscanf(argv[i], "%dx%d", &cars[n], &modes[n]) == 2 && cars[n] > 0 &&
             cars[n] <= 64 && modes[n] > 0 && modes[n] <= 64) n++;
    else {
      fprintf(stderr, "usage: bench_scaling [--gen TTBGEN] [--lib LIBDIR] [--include DIR] "
                      "[CARSxMODES ...]\n");
      return 2;
    }
  }
  if (n == 0)
    for (i = 0; i < 4; i++)
      for (j = 0; j < 3; j++) cars[n] = all_cars[i], modes[n++] = all_modes[j];
  ttb_interrupt_install();
  if (!mkdtemp(dir)) {
    fprintf(stderr, "bench_scaling: cannot make a folder in /tmp: %s\n", strerror(errno));
    return 1;
  }
  ttb_cleanup_add(dir);
  printf("bench_scaling: %s\n", gen);
  printf("%-6s %5s %7s %8s %8s %6s %6s %6s %7s %7s %7s %7s %6s %6s %8s %6s\n", "model", "coord",
         "ops/rhs", "ops/jac", "code[KB]", "load", "derive", "emit", "verify", "compile", "total",
         "wall", "gen", "cc", "ns/rhs", "ns/op");
  printf("%-6s %5s %7s %8s %8s %6s %6s %6s %7s %7s %7s %7s %6s %6s %8s %6s\n", "", "", "", "",
         "", "[s]", "[s]", "[s]", "[s]", "[s]", "[s]", "[s]", "[MiB]", "[MiB]", "", "");
  for (i = 0; i < n; i++) {
    figures f;
    ttb_error err;
    char label[32];
    ttb_error_clear(&err);
    snprintf(label, sizeof label, "%dx%d", cars[i], modes[i]);
    if (bench(gen, lib, inc, dir, cars[i], modes[i], &f, &err)) {
      printf("%-6s failed: %s\n", label, err.msg);
      continue;
    }
    printf("%-6s %5d %7ld %8ld %8.0f %6.2f %6.2f %6.2f %7.2f", label, f.nq, f.ops_rhs, f.ops_jac,
           f.bytes / 1024.0, f.load, f.derive, f.emit, f.verify);
    if (f.compile < 0) printf(" %7s", "-");
    else printf(" %7.2f", f.compile);
    printf(" %7.2f %7.2f", f.total, f.wall);
    print_mib(f.mem_gen);
    print_mib(f.mem_cc);
    printf(" %8.0f %6.3f\n", f.ns_rhs, f.ns_rhs / (double)f.ops_rhs);
    fflush(stdout);
    ns_op_min = fmin(ns_op_min, f.ns_rhs / (double)f.ops_rhs);
    ns_op_max = fmax(ns_op_max, f.ns_rhs / (double)f.ops_rhs);
  }
  rmdir(dir);
  ttb_cleanup_drop(dir);
  if (ns_op_max > 0)
    printf("ns per operation of rhs: %.3f .. %.3f, largest / smallest %.2f\n", ns_op_min,
           ns_op_max, ns_op_max / ns_op_min);
  return 0;
}
