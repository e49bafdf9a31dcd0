/*
 * test_registry.c: shipped-model lookup and the generate-compile-load cache,
 * with fake_ttbgen.sh standing in for ttbgen (it compiles test_osc as the
 * model). Checks that the loaded model computes what the linked one does, that
 * the cache is hit and invalidated by a library change, that a descriptor
 * made from other sources than its key is refused, where a user's block is
 * found, and the errors.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdlib.h>

#include "test_models.h"
#include "test_util.h"
#include "ttb_blocks.h"
#include "ttb_fs.h"
#include "ttb_registry.h"

static const ttb_model *const shipped[] = {&test_osc_model, &test_chain_model, NULL};

static void write_file(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  CHECK(fp != NULL);
  if (fp) {
    fputs(text, fp);
    fclose(fp);
  }
}

static int count_lines(const char *path) {
  FILE *fp = fopen(path, "r");
  int n = 0, c;
  if (!fp) return 0;
  while ((c = fgetc(fp)) != EOF) n += c == '\n';
  fclose(fp);
  return n;
}

/* Entries of dir whose name contains ".tmp." (left-over generation dirs). */
static int count_tmp(const char *dir) {
  DIR *d = opendir(dir);
  struct dirent *de;
  int n = 0;
  if (!d) return -1;
  while ((de = readdir(d))) n += strstr(de->d_name, ".tmp.") != NULL;
  closedir(d);
  return n;
}

static void test_shipped(void) {
  ttb_model_handle h;
  ttb_error err;
  CHECK_INT(ttb_model_open("test_chain", shipped, &h, &err), TTB_OK);
  CHECK(h.model == &test_chain_model && h.dl == NULL);
  ttb_model_close(&h);
  CHECK_INT(ttb_model_open("test_chian", shipped, &h, &err), TTB_ENOTFOUND);
  CHECK_CONTAINS(err.msg, "'test_chian'");
  CHECK_CONTAINS(err.msg, "test_osc, test_chain");
  CHECK(ttb_model_find(shipped, "test_osc") == &test_osc_model);
  CHECK(ttb_model_find(shipped, "test") == NULL);
}

static void test_generate(void) {
  const char *count = TEST_TMP "/count";
  ttb_model_handle h;
  ttb_error err;
  char h1[17], h2[17], h3[17];
  double x[2] = {0.3, -1.2}, f1[2], f2[2];

  CHECK_INT(ttb_model_open(TEST_TMP "/osc_a.lua", shipped, &h, &err), TTB_OK);
  CHECK(h.model != NULL && h.dl != NULL && h.generated == 1);
  CHECK_CONTAINS(h.so_path, TEST_TMP "/cache/ttb/");
  CHECK_CONTAINS(h.so_path, "/osc_a.so");
  CHECK_INT(count_lines(count), 1);
  if (h.model) {
    const ttb_model *m = h.model;
    ttb_instance *in = test_instance(m, NULL);
    CHECK(m != &test_osc_model);
    CHECK_INT(m->nq, 1);
    m->rhs(0.7, x, in->p, in->w, f1);
    test_osc_model.rhs(0.7, x, test_osc_model.param_defaults, in->w, f2);
    CHECK(f1[0] == f2[0] && f1[1] == f2[1]);
    ttb_instance_free(in);
  }
  ttb_model_close(&h);

  CHECK_INT(ttb_model_open(TEST_TMP "/osc_a.lua", shipped, &h, &err), TTB_OK);
  CHECK_INT(h.generated, 0); /* cache hit */
  CHECK_INT(count_lines(count), 1);
  ttb_model_close(&h);

  CHECK_INT(ttb_model_hash(TEST_TMP "/osc_a.lua", TEST_TMP "/lib", FAKE_TTBGEN, h1, &err), 0);
  write_file(TEST_TMP "/lib/ttb/block.lua", "return { k = 2 }\n");
  CHECK_INT(ttb_model_hash(TEST_TMP "/osc_a.lua", TEST_TMP "/lib", FAKE_TTBGEN, h2, &err), 0);
  CHECK(strcmp(h1, h2) != 0);
  write_file(TEST_TMP "/lib/extra.lua", "return {}\n");
  CHECK_INT(ttb_model_hash(TEST_TMP "/osc_a.lua", TEST_TMP "/lib", FAKE_TTBGEN, h3, &err), 0);
  CHECK(strcmp(h2, h3) != 0 && strlen(h3) == 16);

  CHECK_INT(ttb_model_open(TEST_TMP "/osc_a.lua", shipped, &h, &err), TTB_OK);
  CHECK_INT(h.generated, 1); /* library changed: regenerated */
  CHECK_INT(count_lines(count), 2);
  ttb_model_close(&h);
  CHECK_INT(count_tmp(TEST_TMP "/cache/ttb"), 0);
}

/* Two generated models open at once are two libraries: each its own symbol
   and name (they are loaded through /proc/self/fd/N, and a reused N would
   give the first library back). */
static void test_two_at_once(void) {
  ttb_model_handle a, b;
  ttb_error err;
  CHECK_INT(ttb_model_open(TEST_TMP "/osc_a.lua", shipped, &a, &err), TTB_OK);
  CHECK_INT(ttb_model_open(TEST_TMP "/osc_b.lua", shipped, &b, &err), TTB_OK);
  CHECK(a.model != NULL && b.model != NULL && a.model != b.model);
  if (a.model && b.model) {
    CHECK(strcmp(a.model->name, "osc_a") == 0);
    CHECK(strcmp(b.model->name, "osc_b") == 0);
  }
  ttb_model_close(&b);
  ttb_model_close(&a);
}

/* A descriptor recording another hash than its entry's key: made again once,
   then refused. */
static void test_other_key(void) {
  const char *count = TEST_TMP "/count";
  ttb_model_handle h;
  ttb_error err;
  int before = count_lines(count);
  CHECK_INT(ttb_model_open(TEST_TMP "/stale.lua", shipped, &h, &err), TTB_EGEN);
  CHECK_CONTAINS(err.msg, "was generated from other sources (0123456789abcdef) than its cache key");
  CHECK(h.dl == NULL && h.model == NULL);
  CHECK_INT(count_lines(count), before + 2);
  CHECK_INT(count_tmp(TEST_TMP "/cache/ttb"), 0);
}

/* A user's block: beside the model file first, then the folders of TTB_PATH in
   order; a path that is not identifiers joined by '/' is none. */
static void test_block_find(void) {
  char path[4096];
  ttb_error err;
  CHECK_INT(ttb_mkdirs(TEST_TMP "/here/my", &err), TTB_OK);
  CHECK_INT(ttb_mkdirs(TEST_TMP "/p1/my", &err), TTB_OK);
  CHECK_INT(ttb_mkdirs(TEST_TMP "/p2/my", &err), TTB_OK);
  write_file(TEST_TMP "/p1/my/a.lua", "return 1\n");
  write_file(TEST_TMP "/p2/my/a.lua", "return 2\n");
  write_file(TEST_TMP "/p2/my/b.lua", "return 3\n");
  setenv("TTB_PATH", TEST_TMP "/nowhere::" TEST_TMP "/p1:" TEST_TMP "/p2", 1);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/a", path), 0);
  CHECK(strcmp(path, TEST_TMP "/p1/my/a.lua") == 0);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/b", path), 0);
  CHECK(strcmp(path, TEST_TMP "/p2/my/b.lua") == 0);
  write_file(TEST_TMP "/here/my/a.lua", "return 0\n");
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/a", path), 0);
  CHECK_CONTAINS(path, "/here/my/a.lua");
  CHECK(path[0] == '/'); /* the model's folder as its real path */
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/c", path), -1);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "../here/my/a", path), -1);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "/my/a", path), -1);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my//a", path), -1);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/a/", path), -1);
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/1a", path), -1);
  unsetenv("TTB_PATH");
  CHECK_INT(ttb_block_find(TEST_TMP "/here/m.lua", "my/b", path), -1);
}

static void test_errors(void) {
  ttb_model_handle h;
  ttb_error err;
  CHECK_INT(ttb_model_open(TEST_TMP "/broken.lua", shipped, &h, &err), TTB_EGEN);
  CHECK_CONTAINS(err.msg, "broken.lua:3: syntax error near 'end'");
  CHECK_CONTAINS(err.msg, "exit status 1");
  CHECK_INT(count_tmp(TEST_TMP "/cache/ttb"), 0);

  CHECK_INT(ttb_model_open(TEST_TMP "/old.lua", shipped, &h, &err), TTB_EABI);
  CHECK_CONTAINS(err.msg, "ABI 99");
  CHECK(h.dl == NULL);

  CHECK_INT(ttb_model_open(TEST_TMP "/junk.lua", shipped, &h, &err), TTB_EDLOPEN);
  CHECK_CONTAINS(err.msg, "junk.so");

  CHECK_INT(ttb_model_open(TEST_TMP "/missing.lua", shipped, &h, &err), TTB_EIO);
  CHECK_CONTAINS(err.msg, "missing.lua");

  CHECK_INT(ttb_model_open(TEST_TMP "/bad-name.lua", shipped, &h, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "not a C identifier");

  setenv("TTB_GEN", TEST_TMP "/no/ttbgen", 1);
  CHECK_INT(ttb_model_open(TEST_TMP "/osc_b.lua", shipped, &h, &err), TTB_EGEN);
  CHECK_CONTAINS(err.msg, "TTB_GEN");
  setenv("TTB_GEN", FAKE_TTBGEN, 1);
}

static void test_home_cache(void) {
  ttb_model_handle h;
  ttb_error err;
  unsetenv("XDG_CACHE_HOME");
  setenv("HOME", TEST_TMP "/home", 1);
  CHECK_INT(ttb_model_open(TEST_TMP "/osc_b.lua", shipped, &h, &err), TTB_OK);
  CHECK_CONTAINS(h.so_path, TEST_TMP "/home/.cache/ttb/");
  ttb_model_close(&h);
}

int main(void) {
  ttb_error err;
  CHECK_INT(system("rm -rf '" TEST_TMP "'"), 0);
  CHECK_INT(ttb_mkdirs(TEST_TMP "/lib/ttb", &err), TTB_OK);
  write_file(TEST_TMP "/lib/ttb/block.lua", "return { k = 1 }\n");
  write_file(TEST_TMP "/osc_a.lua", "-- an oscillator\n");
  write_file(TEST_TMP "/osc_b.lua", "-- another oscillator\n");
  write_file(TEST_TMP "/broken.lua", "-- error\n");
  write_file(TEST_TMP "/old.lua", "-- abi99\n");
  write_file(TEST_TMP "/junk.lua", "-- garbage\n");
  write_file(TEST_TMP "/bad-name.lua", "--\n");
  write_file(TEST_TMP "/stale.lua", "-- otherkey\n");
  setenv("XDG_CACHE_HOME", TEST_TMP "/cache", 1);
  setenv("TTB_LIB", TEST_TMP "/lib", 1);
  setenv("TTB_GEN", FAKE_TTBGEN, 1);
  setenv("TTB_FAKE_COUNT", TEST_TMP "/count", 1);
  test_shipped();
  test_generate();
  test_two_at_once();
  test_other_key();
  test_block_find();
  test_errors();
  test_home_cache();
  return test_report("test_registry");
}
