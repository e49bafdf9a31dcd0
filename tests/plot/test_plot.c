/*
 * test_plot.c: gnuplot writes a PNG (checked by its signature); a missing
 * gnuplot is reported as TTB_ENOGNUPLOT and writes nothing; a failing one
 * leaves the previous plot in place.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "test_util.h"
#include "ttb_fs.h"
#include "ttb_plot.h"

static long png_size(const char *path) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[8];
  long size;
  FILE *fp = fopen(path, "rb");
  if (!fp) return -1;
  size = fread(head, 1, 8, fp) == 8 && memcmp(head, sig, 8) == 0 ? 0 : -2;
  fseek(fp, 0, SEEK_END);
  if (size == 0) size = ftell(fp);
  fclose(fp);
  return size;
}

int main(void) {
  static const char *const names[] = {"r_cy", "theta_cz"};
  static const char *const units[] = {"m", "rad"};
  static const int second[] = {1};
  ttb_history r;
  ttb_error err;
  long full, one;
  int i;

  CHECK_INT(ttb_mkdirs(TEST_TMP, &err), TTB_OK);
  remove(TEST_TMP "/p.png");
  remove(TEST_TMP "/q.png");
  ttb_history_init(&r, 2, names, units, 0, &err);
  for (i = 0; i <= 200; i++) {
    double y[2];
    y[0] = sin(0.1 * i);
    y[1] = 1e-3 * cos(0.1 * i);
    ttb_history_append(&r, 0.01 * i, y, &err);
  }
  CHECK_INT(ttb_plot(TEST_TMP "/p.png", &r, NULL, 0, "it's a test", &err), TTB_OK);
  full = png_size(TEST_TMP "/p.png");
  CHECK(full > 1000);
  CHECK_INT(ttb_plot(TEST_TMP "/q.png", &r, second, 1, "one panel", &err), TTB_OK);
  one = png_size(TEST_TMP "/q.png");
  CHECK(one > 1000 && one < full);

  setenv("TTB_GNUPLOT", TEST_TMP "/no/gnuplot", 1);
  remove(TEST_TMP "/n.png");
  CHECK_INT(ttb_plot(TEST_TMP "/n.png", &r, NULL, 0, "x", &err), TTB_ENOGNUPLOT);
  CHECK_CONTAINS(err.msg, "not found");
  CHECK_INT(png_size(TEST_TMP "/n.png"), -1);

  setenv("TTB_GNUPLOT", "false", 1);
  CHECK_INT(ttb_plot(TEST_TMP "/p.png", &r, NULL, 0, "x", &err), TTB_EPLOT);
  CHECK_INT(png_size(TEST_TMP "/p.png"), full);
  ttb_history_free(&r);
  return test_report("test_plot");
}
