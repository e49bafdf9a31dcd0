/* ttb_registry.c: shipped-model lookup and the generate-compile-load cache (POSIX). */
#define _GNU_SOURCE /* realpath */
#include "ttb_registry.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ttb_blocks.h"
#include "ttb_fs.h"
#include "ttb_hash.h"
#include "ttb_number.h"
#include "ttb_paths.h"
#include "ttb_cache.h"
#include "ttb_spawn.h"
#include "ttb_text.h"

#define LOG_SHOWN 1500 /* bytes of ttbgen's output quoted in an error */
#define TTB_MODEL_FILE_MAX (16L << 20) /* a model file larger than 16 MiB is not one */


const ttb_model *ttb_model_find(const ttb_model *const *list, const char *name) {
  for (; *list; list++)
    if (strcmp((*list)->name, name) == 0) return *list;
  return NULL;
}

typedef struct pathlist {
  char **v;
  size_t n, cap;
} pathlist;

static int pathlist_add(pathlist *l, const char *s) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 32;
    char **v = realloc(l->v, cap * sizeof *v);
    if (!v) return -1;
    l->v = v;
    l->cap = cap;
  }
  if (!(l->v[l->n] = malloc(strlen(s) + 1))) return -1;
  strcpy(l->v[l->n++], s);
  return 0;
}

static void pathlist_free(pathlist *l) {
  size_t i;
  for (i = 0; i < l->n; i++) free(l->v[i]);
  free(l->v);
}

static int ends_with(const char *s, const char *suffix) {
  size_t a = strlen(s), b = strlen(suffix);
  return a >= b && strcmp(s + a - b, suffix) == 0;
}

/* Appends the paths of the .lua files under dir (recursively) to l. */
static int find_lua(const char *dir, pathlist *l) {
  DIR *d = opendir(dir);
  struct dirent *de;
  int rc = 0;
  if (!d) return -1;
  while (rc == 0 && (de = readdir(d))) {
    char path[TTB_PATH_MAX];
    struct stat st;
    if (de->d_name[0] == '.') continue;
    if (ttb_pathf(path, "%s/%s", dir, de->d_name) || stat(path, &st) != 0)
      continue;
    if (S_ISDIR(st.st_mode))
      rc = find_lua(path, l);
    else if (S_ISREG(st.st_mode) && ends_with(de->d_name, ".lua"))
      rc = pathlist_add(l, path);
  }
  closedir(d);
  return rc;
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Hashes the text s (with its end) into *h. */
static void hash_text(uint64_t *h, const char *s) { *h = ttb_hash_bytes(*h, s, strlen(s) + 1); }

/* Hashes the real folder of file: its own blocks are found from it. */
static void hash_folder(uint64_t *h, const char *file) {
  char dir[TTB_PATH_MAX];
  hash_text(h, ttb_model_folder(file, dir) == 0 ? dir : file);
}

/* Hashes the C compiler ttbgen runs ($CC, else cc): its name, its real path
   and its program (its flags are ttbgen's, hashed with it). */
static void hash_compiler(uint64_t *h) {
  const char *cc = getenv("CC");
  char found[TTB_PATH_MAX], real[TTB_PATH_MAX];
  cc = cc && *cc ? cc : "cc";
  hash_text(h, cc);
  if (ttb_find_program(cc, found) && realpath(found, real)) {
    hash_text(h, real);
    ttb_hash_file(h, real);
  }
}

int ttb_model_arg_parse(const char *text, ttb_model_arg *a, ttb_error *err) {
  const char *eq = strchr(text, '=');
  size_t len = eq ? (size_t)(eq - text) : 0, i;
  double v;
  int ok = eq && len > 0 && len < sizeof a->name &&
           (text[0] == '_' || (text[0] >= 'a' && text[0] <= 'z') || (text[0] >= 'A' && text[0] <= 'Z'));
  for (i = 1; ok && i < len; i++)
    ok = text[i] == '_' || (text[i] >= 'a' && text[i] <= 'z') || (text[i] >= 'A' && text[i] <= 'Z') ||
         (text[i] >= '0' && text[i] <= '9');
  if (!ok)
    return ttb_fail(err, TTB_EINVAL, "--arg %.200s: not NAME=VALUE with NAME an identifier", text);
  if (ttb_number(eq + 1, &v) != 0)
    return ttb_fail(err, TTB_EINVAL, "--arg %.200s: the value '%.100s' is not a decimal number", text,
                    eq + 1);
  memcpy(a->name, text, len);
  a->name[len] = '\0';
  ttb_number_text(v, a->value, sizeof a->value);
  return 0;
}

int ttb_model_hash(const char *file, const char *libdir, const char *gen, char hex[17],
                   ttb_error *err) {
  return ttb_model_hash_args(file, libdir, gen, NULL, 0, hex, err);
}

int ttb_model_hash_args(const char *file, const char *libdir, const char *gen,
                        const ttb_model_arg *args, int nargs, char hex[17], ttb_error *err) {
  uint64_t h = TTB_HASH_START;
  pathlist l = {NULL, 0, 0};
  char abi[64];
  size_t i, skip = strlen(libdir);
  int rc = 0;

  const char *base = strrchr(file, '/');
  base = base ? base + 1 : file;
  if ((rc = ttb_input_file(file, TTB_MODEL_FILE_MAX, "model file", err))) return rc;
  hash_text(&h, base); /* the name makes the symbols */
  if (ttb_hash_file(&h, file) != 0)
    return ttb_fail(err, TTB_EIO, "cannot read model file %s: %s", file, strerror(errno));
  hash_folder(&h, file);
  if (find_lua(libdir, &l) != 0) {
    pathlist_free(&l);
    return ttb_fail(err, TTB_EIO, "cannot read the Lua library %s: %s (set TTB_LIB)", libdir,
                    strerror(errno));
  }
  if (l.n > 0) qsort(l.v, l.n, sizeof *l.v, cmp_str);
  for (i = 0; i < l.n && rc == 0; i++) {
    hash_text(&h, l.v[i] + skip); /* name relative to libdir */
    if (ttb_hash_file(&h, l.v[i]) != 0)
      rc = ttb_fail(err, TTB_EIO, "cannot read %s: %s", l.v[i], strerror(errno));
  }
  pathlist_free(&l);
  if (rc) return rc;
  snprintf(abi, sizeof abi, "TTB_MODEL_ABI=%d ttb %s", TTB_MODEL_ABI, TTB_VERSION);
  hash_text(&h, abi);
  if (getenv("TTB_PATH")) hash_text(&h, getenv("TTB_PATH"));
  ttb_hash_file(&h, gen); /* a rebuilt generator invalidates the cache; a missing one shows later */
  {
    /* the kernels the generator links into a model with substructures
       (ttb_kernels_path); absent or unknown, nothing is hashed and such a
       model fails to build */
    char kernels[TTB_PATH_MAX];
    if (ttb_kernels_path(gen, kernels, sizeof kernels) == 0) ttb_hash_file(&h, kernels);
  }
  hash_compiler(&h);
  for (i = 0; i < (size_t)nargs; i++) { /* another value is another entry */
    hash_text(&h, args[i].name);
    hash_text(&h, args[i].value);
  }
  ttb_hash_hex(h, hex);
  return 0;
}

/* The seal of the entry of file key key (ttb_blocks.h): the key extended by
   the blocks its deps text lists (their relative paths, one a line), each
   found again now as ttbgen would find it, with its content now. -1 when one
   is not found or cannot be read (the entry is stale). */
static int entry_seal(const char *file, const char *key, char *deps, char seal[17]) {
  uint64_t h = ttb_block_key_start(key);
  char *line, *next, path[TTB_PATH_MAX];
  for (line = deps; line && *line; line = next) {
    uint64_t content = TTB_HASH_START;
    if ((next = strchr(line, '\n'))) *next++ = '\0';
    if (ttb_block_find(file, line, path) != 0 || ttb_hash_file(&content, path) != 0) return -1;
    h = ttb_block_key(h, line, path, content);
  }
  ttb_hash_hex(h, seal);
  return 0;
}

/* The seal of the entry whose deps file is path (as entry_seal); "-", which
   no entry is sealed with, when it is missing, unsafe or stale. */
static void seal_of(const char *file, const char *key, const char *path, char seal[17]) {
  char *deps = ttb_cache_read(path);
  if (!deps || entry_seal(file, key, deps, seal) != 0) strcpy(seal, "-");
  free(deps);
}

/* The first LOG_SHOWN bytes of path, for an error message. */
static void read_head(const char *path, char *buf, size_t size) {
  FILE *fp = fopen(path, "rb");
  size_t n = 0;
  if (fp) {
    n = fread(buf, 1, size - 1, fp);
    fclose(fp);
  }
  while (n > 0 && (buf[n - 1] == '\n' || buf[n - 1] == ' ')) n--;
  buf[n] = '\0';
}

/* The progress lines of a generation, "ttbgen: [T s] ..." (generator/progress.h),
   passed on to stderr as ttbgen writes them into its log, control bytes shown
   as \xHH, after one line naming the model file. */
typedef struct progress_tail {
  const char *log, *file;
  long offset; /* bytes of the log read */
  int passed;  /* lines passed on */
} progress_tail;

static void pass_progress(void *ctx) {
  progress_tail *p = ctx;
  char buf[4096], shown[2 * sizeof buf];
  size_t n;
  FILE *fp = fopen(p->log, "rb");
  if (!fp) return;
  while (fseek(fp, p->offset, SEEK_SET) == 0 && (n = fread(buf, 1, sizeof buf - 1, fp)) > 0) {
    char *line = buf, *end;
    buf[n] = '\0';
    if (!strrchr(buf, '\n')) {
      if (n < sizeof buf - 1) break; /* a line not yet complete */
      p->offset += (long)n;          /* one too long to pass on: skipped */
      continue;
    }
    for (; (end = strchr(line, '\n')); line = end + 1) {
      *end = '\0';
      if (strncmp(line, "ttbgen: [", 9) != 0) continue;
      if (p->passed++ == 0)
        fprintf(stderr, "ttb: generating %s into the cache\n", ttb_text_shown(shown, sizeof shown, p->file, 0));
      fprintf(stderr, "%s\n", ttb_text_shown(shown, sizeof shown, line, 0));
    }
    p->offset += (long)(line - buf);
  }
  fclose(fp);
}

/* Runs `gen file --out dir --so --lib lib --deps list --key key` and
   `--arg NAME=VALUE` for each of the nargs args, stdout and stderr to
   dir/ttbgen.log, its progress lines passed on to stderr. */
static int run_generator(const char *gen, const char *file, const char *dir, const char *lib,
                         const char *list, const char *key, const ttb_model_arg *args,
                         int nargs, ttb_error *err) {
  char log[TTB_PATH_MAX], out[LOG_SHOWN + 1], why[TTB_ERROR_MAX];
  char *argv[12 + 2 * TTB_MODEL_MAX_ARGS], given[TTB_MODEL_MAX_ARGS][sizeof args->name + sizeof args->value + 1];
  ttb_child child;
  int rc, i;
  if (!ttb_have_program(gen))
    return ttb_fail(err, TTB_EGEN,
                    "cannot run the generator %s: not an executable program (build target "
                    "ttbgen or set TTB_GEN)",
                    gen);
  ttb_pathf(log, "%s/ttbgen.log", dir); /* dir is a checked cache path, shorter than this */
  argv[0] = (char *)gen;
  argv[1] = (char *)file;
  argv[2] = "--out";
  argv[3] = (char *)dir;
  argv[4] = "--so";
  argv[5] = "--lib";
  argv[6] = (char *)lib;
  argv[7] = "--deps";
  argv[8] = (char *)list;
  argv[9] = "--key";
  argv[10] = (char *)key;
  for (i = 0; i < nargs; i++) {
    snprintf(given[i], sizeof given[i], "%s=%s", args[i].name, args[i].value);
    argv[11 + 2 * i] = "--arg";
    argv[12 + 2 * i] = given[i];
  }
  argv[11 + 2 * nargs] = NULL;
  progress_tail tail = {log, file, 0, 0};
  if ((rc = ttb_spawn(&child, argv, log, 0, err)) ||
      (rc = ttb_spawn_wait_ticking(&child, "ttbgen", pass_progress, &tail, err)) == 0)
    return rc;
  read_head(log, out, sizeof out);
  snprintf(why, sizeof why, "%s", err ? err->msg : "ttbgen failed");
  return ttb_fail(err, TTB_EGEN, "%s on %s:\n%s", why, file, out);
}

/* Makes sure the cache entry <root>/<key> holds <name>.so sealed for the
   blocks file loads now (seal, ttb_blocks.h), generating it when missing (or
   not valid, or its blocks changed or moved) in a private directory renamed
   into place. */
static int ensure_generated(const char *file, const char *name, const char *root,
                            const char *key, const char *gen, const char *lib,
                            const ttb_model_arg *args, int nargs, char *so, char seal[17],
                            int *generated, ttb_error *err) {
  char tmp[TTB_PATH_MAX], tmpso[TTB_PATH_MAX], deps[TTB_PATH_MAX];
  int rc, lock;
  *generated = 0;
  if (ttb_pathf(deps, "%s/%s/%s.deps", root, key, name)) return ttb_fail(err, TTB_EIO, "cache path too long");
  seal_of(file, key, deps, seal);
  if ((rc = ttb_cache_lookup(root, key, name, seal, so, err)) != 0) return rc < 0 ? rc : 0;
  if ((rc = ttb_cache_begin(root, key, tmp, &lock, err))) return rc;
  if (ttb_pathf(deps, "%s/%s.deps", tmp, name) || ttb_pathf(tmpso, "%s/%s.so", tmp, name))
    rc = ttb_fail(err, TTB_EIO, "cache path too long under %s", root);
  if (!rc) rc = run_generator(gen, file, tmp, lib, deps, key, args, nargs, err);
  if (!rc && access(tmpso, R_OK) != 0)
    rc = ttb_fail(err, TTB_EGEN, "ttbgen succeeded on %s but wrote no %s.so", file, name);
  if (rc) {
    ttb_cache_discard(tmp, lock);
    return rc;
  }
  seal_of(file, key, deps, seal);
  if ((rc = ttb_cache_commit(root, key, name, seal, tmp, lock, so, err))) return rc;
  *generated = 1;
  return 0;
}

/* The model name of FILE.lua: its basename without .lua, a C identifier. */
static int model_name(const char *file, char *name, size_t size, ttb_error *err) {
  const char *base = strrchr(file, '/');
  size_t len, i;
  base = base ? base + 1 : file;
  len = strlen(base) - 4;
  if (len == 0 || len >= size)
    return ttb_fail(err, TTB_EINVAL, "model file %s: no usable model name", file);
  for (i = 0; i < len; i++) {
    char c = base[i];
    if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
          (i > 0 && c >= '0' && c <= '9')))
      return ttb_fail(err, TTB_EINVAL,
                      "model file %s: the name '%.*s' is not a C identifier (rename the file)",
                      file, (int)len, base);
  }
  memcpy(name, base, len);
  name[len] = '\0';
  return 0;
}

static int check_abi(const ttb_model *m, const char *from, ttb_error *err) {
  if (m->abi == TTB_MODEL_ABI) return 0;
  return ttb_fail(err, TTB_EABI,
                  "model %s (%s) has descriptor ABI %d, this runtime expects %d; regenerate it "
                  "(remove the cache entry)",
                  m->name, from, m->abi, TTB_MODEL_ABI);
}

/* Loads the entry's shared object h->so_path sealed with seal and takes its
   descriptor, which must record seal as its sources' hash; *stale = 1 when it
   records another (copied from another entry, or its blocks changed while it
   was generated): the entry is to be made again. */
static int load_entry(const char *file, const char *name, const char *seal, ttb_model_handle *h,
                      int *stale, ttb_error *err) {
  char sym[300];
  const ttb_model *m;
  int rc;
  *stale = 0;
  if ((rc = ttb_cache_load(h->so_path, seal, &h->dl, &h->fd, err))) return rc;
  snprintf(sym, sizeof sym, "%s_model", name);
  m = dlsym(h->dl, sym);
  if (!m) {
    rc = ttb_fail(err, TTB_EDLOPEN, "%s defines no symbol %s (model file %s)", h->so_path, sym,
                  file);
  } else if (!(rc = check_abi(m, h->so_path, err))) {
    if (m->hash && strcmp(m->hash, seal) == 0) {
      h->model = m;
      return 0;
    }
    *stale = 1;
    rc = ttb_fail(err, TTB_EGEN,
                  "%s was generated from other sources (%s) than its cache key %s (model file %s)",
                  h->so_path, m->hash ? m->hash : "none", seal, file);
  }
  ttb_model_close(h);
  return rc;
}

static int open_file(const char *file, const ttb_model_arg *args, int nargs, ttb_model_handle *h,
                     ttb_error *err) {
  char gen[TTB_PATH_MAX], lib[TTB_PATH_MAX], name[256], key[17], root[TTB_PATH_MAX], seal[17];
  int rc, stale, tries;

  ttb_generator_path(gen, sizeof gen);
  ttb_library_path(lib, sizeof lib);
  if ((rc = model_name(file, name, sizeof name, err))) return rc;
  if (nargs < 0 || nargs > TTB_MODEL_MAX_ARGS)
    return ttb_fail(err, TTB_EINVAL, "model file %s: at most %d arguments", file, TTB_MODEL_MAX_ARGS);
  if ((rc = ttb_model_hash_args(file, lib, gen, args, nargs, key, err))) return rc;
  if ((rc = ttb_cache_root(root, err))) return rc;
  for (tries = 0; tries < 2; tries++) { /* a stale descriptor: made again, once */
    rc = ensure_generated(file, name, root, key, gen, lib, args, nargs, h->so_path, seal,
                          &h->generated, err);
    if (rc || (rc = load_entry(file, name, seal, h, &stale, err)) == 0 || !stale) return rc;
    ttb_cache_remove(root, key);
  }
  return rc;
}

/* The file of shipped model m in the block library's folder, generated
   with the nargs arguments args instead of its compiled-in copy. */
static int open_shipped_file(const ttb_model *m, const ttb_model_arg *args, int nargs,
                             ttb_model_handle *h, ttb_error *err) {
  char lib[TTB_PATH_MAX], file[TTB_PATH_MAX];
  ttb_library_path(lib, sizeof lib);
  if (ttb_pathf(file, "%s/%s.lua", lib, m->name))
    return ttb_fail(err, TTB_EIO, "the block library's path %s is too long", lib);
  if (access(file, R_OK) != 0)
    return ttb_fail(err, TTB_ENOTFOUND,
                    "model %s with --arg: its file %s is not there (set TTB_LIB): %s", m->name,
                    file, strerror(errno));
  return open_file(file, args, nargs, h, err);
}

int ttb_model_open(const char *arg, const ttb_model *const *shipped, ttb_model_handle *h,
                   ttb_error *err) {
  return ttb_model_open_args(arg, NULL, 0, shipped, h, err);
}

int ttb_model_open_args(const char *arg, const ttb_model_arg *args, int nargs,
                        const ttb_model *const *shipped, ttb_model_handle *h, ttb_error *err) {
  const ttb_model *const *s;
  const ttb_model *m;
  char names[1024];
  size_t k = 0;
  h->model = NULL;
  h->dl = NULL;
  h->generated = 0;
  h->so_path[0] = '\0';
  if (ends_with(arg, ".lua")) return open_file(arg, args, nargs, h, err);
  if ((m = ttb_model_find(shipped, arg)) && nargs > 0) return open_shipped_file(m, args, nargs, h, err);
  if ((h->model = m)) return check_abi(h->model, "shipped", err);
  names[0] = '\0';
  for (s = shipped; *s && k + 2 < sizeof names; s++)
    k += (size_t)snprintf(names + k, sizeof names - k, "%s%s", k ? ", " : "", (*s)->name);
  return ttb_fail(err, TTB_ENOTFOUND,
                  "unknown model '%s'; shipped models: %s; or give a model file NAME.lua", arg,
                  k ? names : "(none)");
}

void ttb_model_close(ttb_model_handle *h) {
  if (h->dl) {
    dlclose(h->dl);
    close(h->fd);
  }
  h->dl = NULL;
  h->model = NULL;
}
