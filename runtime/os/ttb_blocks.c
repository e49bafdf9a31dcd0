/* ttb_blocks.c: finding a model's own building blocks and hashing them into the cache key. */
#define _GNU_SOURCE
#include "ttb_blocks.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ttb_hash.h"
#include "ttb_paths.h"

/* Whether rel is identifiers joined by '/' (no "..", no absolute path). */
static int valid_rel(const char *rel) {
  int start = 1;
  for (; *rel; rel++) {
    char c = *rel;
    if (c == '/') {
      if (start) return 0;
      start = 1;
    } else if (c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
               (!start && c >= '0' && c <= '9')) {
      start = 0;
    } else {
      return 0;
    }
  }
  return !start;
}

/* Whether dir/rel.lua is a regular file, into path. */
static int found_in(const char *dir, size_t len, const char *rel, char *path) {
  struct stat st;
  return len > 0 && ttb_pathf(path, "%.*s/%s.lua", (int)len, dir, rel) == 0 &&
         stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int ttb_model_folder(const char *model_file, char *dir) {
  char name[TTB_PATH_MAX];
  const char *slash = strrchr(model_file, '/');
  int len = !slash ? 0 : slash == model_file ? 1 : (int)(slash - model_file);
  if (slash ? ttb_pathf(name, "%.*s", len, model_file) : ttb_pathf(name, ".")) return -1;
  return realpath(name, dir) ? 0 : -1;
}

int ttb_block_find(const char *model_file, const char *rel, char *path) {
  char dir[TTB_PATH_MAX];
  const char *p = getenv("TTB_PATH");
  if (!valid_rel(rel)) return -1;
  if (ttb_model_folder(model_file, dir) == 0 && found_in(dir, strlen(dir), rel, path)) return 0;
  while (p && *p) {
    size_t len = strcspn(p, ":");
    if (found_in(p, len, rel, path)) return 0;
    p += len + (p[len] == ':');
  }
  return -1;
}

uint64_t ttb_block_key_start(const char *file_key) { return strtoull(file_key, NULL, 16); }

uint64_t ttb_block_key(uint64_t h, const char *rel, const char *path, uint64_t content) {
  h = ttb_hash_bytes(h, rel, strlen(rel) + 1);
  h = ttb_hash_bytes(h, path, strlen(path) + 1);
  return ttb_hash_u64(h, content);
}
