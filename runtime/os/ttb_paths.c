/* ttb_paths.c: the program's own folder and what lies relative to it (Linux). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_paths.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int ttb_pathf(char *buf, const char *fmt, ...) {
  va_list ap;
  int n;
  va_start(ap, fmt);
  n = vsnprintf(buf, TTB_PATH_MAX, fmt, ap);
  va_end(ap);
  return n >= 0 && n < TTB_PATH_MAX ? 0 : -1;
}

int ttb_program_dir(char *buf, size_t size) {
  ssize_t n = readlink("/proc/self/exe", buf, size - 1);
  char *slash;
  if (n <= 0 || (size_t)n >= size - 1) return -1;
  buf[n] = '\0';
  if (!(slash = strrchr(buf, '/'))) return -1;
  *slash = '\0';
  return 0;
}

void ttb_generator_path(char *buf, size_t size) {
  const char *env = getenv("TTB_GEN");
  char dir[4096];
  if (env && *env) {
    snprintf(buf, size, "%s", env);
    return;
  }
  if (ttb_program_dir(dir, sizeof dir) == 0) {
    snprintf(buf, size, "%s/ttbgen", dir);
    if (access(buf, X_OK) == 0) return;
    snprintf(buf, size, "%s/../bin/ttbgen", dir);
    if (access(buf, X_OK) == 0) return;
  }
  snprintf(buf, size, "ttbgen");
}

/* rel ("include/ttb", "lib/libttb_kernels.a") in the tree of program's bin/
   folder (NULL: this program's) into buf: 0; the bare rel and -1 when that
   folder is not known (a program found on PATH). */
static int beside_bin(const char *program, const char *rel, char *buf, size_t size) {
  char dir[4096];
  const char *slash = program ? strrchr(program, '/') : NULL;
  if (program && slash)
    snprintf(dir, sizeof dir, "%.*s", (int)(slash - program), program);
  if ((program && !slash) || (!program && ttb_program_dir(dir, sizeof dir) != 0)) {
    snprintf(buf, size, "%s", rel);
    return -1;
  }
  snprintf(buf, size, "%s/../%s", dir, rel);
  return 0;
}

void ttb_library_path(char *buf, size_t size) {
  const char *env = getenv("TTB_LIB");
  if (env && *env)
    snprintf(buf, size, "%s", env);
  else
    beside_bin(NULL, "share/ttb/models", buf, size);
}

void ttb_include_path(char *buf, size_t size) { beside_bin(NULL, "include/ttb", buf, size); }

int ttb_kernels_path(const char *program, char *buf, size_t size) {
  return beside_bin(program, "lib/libttb_kernels.a", buf, size);
}

int ttb_find_program(const char *prog, char *found) {
  const char *path = getenv("PATH"), *s;
  if (strchr(prog, '/')) return ttb_pathf(found, "%s", prog) == 0 && access(prog, X_OK) == 0;
  for (s = path ? path : ""; *s;) {
    size_t len = strcspn(s, ":");
    if (len > 0 && ttb_pathf(found, "%.*s/%s", (int)len, s, prog) == 0 && access(found, X_OK) == 0)
      return 1;
    s += len;
    if (*s == ':') s++;
  }
  return 0;
}

int ttb_have_program(const char *prog) {
  char found[TTB_PATH_MAX];
  return ttb_find_program(prog, found);
}
