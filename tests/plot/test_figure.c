/*
 * test_figure.c: a multi-panel figure is a PNG of the size its grid asks for
 * (signature and IHDR read back); bad panels are refused before gnuplot runs;
 * a missing gnuplot is TTB_ENOGNUPLOT and writes nothing; a failing one leaves
 * the previous figure in place.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "test_util.h"
#include "ttb_figure.h"
#include "ttb_fs.h"

#define N 201

typedef struct png {
  long bytes, width, height; /* bytes = -1: no file, -2: not a PNG */
} png;

static long be32(const unsigned char *b) {
  return ((long)b[0] << 24) | ((long)b[1] << 16) | ((long)b[2] << 8) | (long)b[3];
}

/* The file size and the IHDR dimensions of the PNG at path. */
static png png_read(const char *path) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[24];
  png r = {-1, 0, 0};
  FILE *fp = fopen(path, "rb");
  if (!fp) return r;
  if (fread(head, 1, sizeof head, fp) != sizeof head || memcmp(head, sig, 8) != 0 ||
      memcmp(head + 12, "IHDR", 4) != 0) {
    r.bytes = -2;
  } else {
    fseek(fp, 0, SEEK_END);
    r.bytes = ftell(fp);
    r.width = be32(head + 16);
    r.height = be32(head + 20);
  }
  fclose(fp);
  return r;
}

int main(void) {
  static double t[N], s[N], c[N], rows[N][3]; /* rows: (t, a, b) interleaved */
  ttb_curve waves[2], strided[2], lonely = {"no points", t, s, 0, 0, 0, 0};
  ttb_panel panels[4], empty = {"empty", NULL, NULL, NULL, 0};
  ttb_error err;
  png a, b;
  int i;

  for (i = 0; i < N; i++) {
    t[i] = rows[i][0] = 0.01 * i;
    s[i] = rows[i][1] = sin(3 * t[i]);
    c[i] = rows[i][2] = 1e-3 * cos(3 * t[i]);
  }
  waves[0] = (ttb_curve){"sin 3t", t, s, N, 0, TTB_CURVE_AUTO, 0};
  waves[1] = (ttb_curve){"it's cos", t, c, N, 0, 0, 0};
  strided[0] = (ttb_curve){"a, from rows", &rows[0][0], &rows[0][1], N, 3, 0, 0};
  strided[1] = (ttb_curve){NULL, &rows[0][0], &rows[0][2], N, 3, 0, 0};
  panels[0] = (ttb_panel){"(a) both", "t [s]", "y [m]", waves, 2};
  panels[1] = (ttb_panel){"(b) strided", "t [s]", "y [m]", strided, 2};
  panels[2] = (ttb_panel){NULL, NULL, NULL, waves + 1, 1};
  panels[3] = (ttb_panel){"(d) Δt, x₁/L", "x₁/L [-]", "θ [rad]", waves, 1};

  CHECK_INT(ttb_mkdirs(TEST_TMP, &err), TTB_OK);
  remove(TEST_TMP "/f.png");
  remove(TEST_TMP "/g.png");
  remove(TEST_TMP "/n.png");

  CHECK_INT(ttb_figure(TEST_TMP "/f.png", panels, 4, 2, "a 'quoted' title", &err), TTB_OK);
  a = png_read(TEST_TMP "/f.png");
  CHECK_INT(a.width, 2 * 560);
  CHECK_INT(a.height, 2 * 400 + 40);
  CHECK_BETWEEN(a.bytes, 10000, 2000000);

  CHECK_INT(ttb_figure(TEST_TMP "/g.png", panels, 3, 5, NULL, &err), TTB_OK);
  b = png_read(TEST_TMP "/g.png");
  CHECK_INT(b.width, 3 * 560); /* no more columns than panels */
  CHECK_INT(b.height, 400);

  CHECK_INT(ttb_figure(TEST_TMP "/n.png", &empty, 1, 1, NULL, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "panel 1 has no curves");
  panels[2].curves = &lonely;
  CHECK_INT(ttb_figure(TEST_TMP "/n.png", panels, 4, 2, NULL, &err), TTB_EINVAL);
  CHECK_CONTAINS(err.msg, "panel 3, curve 1 has no points");
  CHECK_INT(png_read(TEST_TMP "/n.png").bytes, -1);
  panels[2].curves = waves + 1;

  setenv("TTB_GNUPLOT", TEST_TMP "/no/gnuplot", 1);
  CHECK_INT(ttb_figure(TEST_TMP "/n.png", panels, 4, 2, "x", &err), TTB_ENOGNUPLOT);
  CHECK_CONTAINS(err.msg, "not found");
  CHECK_INT(png_read(TEST_TMP "/n.png").bytes, -1);

  setenv("TTB_GNUPLOT", "false", 1);
  CHECK_INT(ttb_figure(TEST_TMP "/f.png", panels, 1, 1, "x", &err), TTB_EPLOT);
  CHECK_CONTAINS(err.msg, "failed writing");
  b = png_read(TEST_TMP "/f.png");
  CHECK_INT(b.bytes, a.bytes);
  CHECK_INT(b.width, a.width);
  return test_report("test_figure");
}
