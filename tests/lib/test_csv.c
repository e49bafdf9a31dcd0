/*
 * test_csv.c: the time-history CSV and the atomic-replace helper: a committed
 * file has the expected header and values, an aborted write leaves the old
 * file byte for byte, and no temporary file stays behind; a failed write's
 * cause (a full device, /dev/full) is found again; the CSV reader reads a
 * table with LF, CR LF or CR-only line ends, and with a UTF-8 byte-order
 * mark, as the same table.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "ttb_csv.h"
#include "ttb_fs.h"
#include "ttb_table.h"

static long read_file(const char *path, char *buf, long size) {
  FILE *fp = fopen(path, "rb");
  long n;
  if (!fp) return -1;
  n = (long)fread(buf, 1, (size_t)size - 1, fp);
  fclose(fp);
  buf[n] = '\0';
  return n;
}

static int count_entries(const char *dir) {
  DIR *d = opendir(dir);
  struct dirent *de;
  int n = 0;
  if (!d) return -1;
  while ((de = readdir(d)))
    if (de->d_name[0] != '.') n++;
  closedir(d);
  return n;
}

static void test_write(const char *path) {
  static const char *const names[] = {"y_a", "acc"};
  static const char *const units[] = {"m", "m/s^2"};
  ttb_history r;
  ttb_error err;
  char buf[4096], *line;
  double y[2];
  int i;
  CHECK_INT(ttb_history_init(&r, 2, names, units, 0, &err), TTB_OK);
  for (i = 0; i < 40; i++) { /* beyond the initial capacity */
    y[0] = 0.1 * i;
    y[1] = 1.0 / 3.0 - i;
    CHECK_INT(ttb_history_append(&r, 0.5 * i, y, &err), TTB_OK);
  }
  CHECK_INT(ttb_csv_write(path, &r, &err), TTB_OK);
  ttb_history_free(&r);
  CHECK(read_file(path, buf, sizeof buf) > 0);
  line = strtok(buf, "\n");
  CHECK(line && strcmp(line, "t [s],y_a [m],acc [m/s^2]") == 0);
  for (i = 0; i < 40; i++) {
    double t, a, b;
    line = strtok(NULL, "\n");
    CHECK(line && sscanf(line, "%lf,%lf,%lf", &t, &a, &b) == 3);
    if (!line) break;
    CHECK(t == 0.5 * i);
    CHECK_NEAR(a, 0.1 * i, 1e-10 * (1.0 + 0.1 * i)); /* %.10g */
    CHECK_NEAR(b, 1.0 / 3.0 - i, 1e-9 * (1.0 + i));
  }
  CHECK(strtok(NULL, "\n") == NULL);
}

static void test_atomic(const char *dir, const char *path) {
  ttb_atomic a;
  ttb_error err;
  char buf[256], bad[512];
  FILE *fp = fopen(path, "w");
  CHECK(fp != NULL);
  if (!fp) return;
  fputs("old contents\n", fp);
  fclose(fp);
  CHECK_INT(count_entries(dir), 1);

  CHECK_INT(ttb_atomic_open(&a, path, &err), TTB_OK);
  fputs("new, half written", a.fp);
  fflush(a.fp);
  CHECK_INT(count_entries(dir), 2); /* the temporary file, in the same directory */
  read_file(path, buf, sizeof buf);
  CHECK(strcmp(buf, "old contents\n") == 0); /* not yet replaced */
  ttb_atomic_abort(&a);
  read_file(path, buf, sizeof buf);
  CHECK(strcmp(buf, "old contents\n") == 0);
  CHECK_INT(count_entries(dir), 1);

  CHECK_INT(ttb_atomic_open(&a, path, &err), TTB_OK);
  fputs("new contents\n", a.fp);
  CHECK_INT(ttb_atomic_commit(&a, &err), TTB_OK);
  read_file(path, buf, sizeof buf);
  CHECK(strcmp(buf, "new contents\n") == 0);
  CHECK_INT(count_entries(dir), 1);

  snprintf(bad, sizeof bad, "%s/no/such/dir/x.csv", dir);
  CHECK_INT(ttb_atomic_open(&a, bad, &err), TTB_EIO);
  CHECK_CONTAINS(err.msg, bad);
}

/* A stream on a full device fails its writes; ttb_write_error names ENOSPC. */
static void test_write_error(void) {
  FILE *fp = fopen("/dev/full", "w");
  char block[8192];
  int i;
  if (!fp) {
    printf("no /dev/full here: write-error test skipped\n");
    return;
  }
  memset(block, 'x', sizeof block);
  for (i = 0; i < 16; i++) fwrite(block, 1, sizeof block, fp);
  CHECK(ferror(fp));
  CHECK_INT(ttb_write_error(fp), ENOSPC);
  fclose(fp);
}

/* The table of text written to path, read back: its header and fields joined. */
static void read_joined(const char *path, const char *text, char *out, size_t size) {
  ttb_table t;
  ttb_error err;
  FILE *fp = fopen(path, "wb");
  long r;
  int c;
  out[0] = '\0';
  if (!fp) return;
  fputs(text, fp);
  fclose(fp);
  CHECK_INT(ttb_table_read(path, &t, &err), TTB_OK);
  if (t.ncol == 0) return;
  for (c = 0; c < t.ncol; c++) snprintf(out + strlen(out), size - strlen(out), "%s|", t.header[c]);
  for (r = 0; r < t.nrow; r++)
    for (c = 0; c < t.ncol; c++)
      snprintf(out + strlen(out), size - strlen(out), "%ld:%s|", t.line[r],
               ttb_table_text(&t, r, c));
  ttb_table_free(&t);
}

static void test_line_ends(const char *dir) {
  char path[512], lf[512], other[512];
  snprintf(path, sizeof path, "%s/ends.csv", dir);
  read_joined(path, "# comment\nx [m], y [m]\n0, 1\n\n2.5, -3\n", lf, sizeof lf);
  CHECK(strcmp(lf, "x [m]|y [m]|3:0|3:1|5:2.5|5:-3|") == 0);
  read_joined(path, "# comment\r\nx [m], y [m]\r\n0, 1\r\n\r\n2.5, -3\r\n", other,
              sizeof other);
  CHECK(strcmp(other, lf) == 0);
  read_joined(path, "# comment\rx [m], y [m]\r0, 1\r\r2.5, -3", other, sizeof other);
  CHECK(strcmp(other, lf) == 0);
  read_joined(path, "\xEF\xBB\xBF# comment\nx [m], y [m]\n0, 1\n\n2.5, -3\n", other,
              sizeof other);
  CHECK(strcmp(other, lf) == 0);
  printf("line ends: %s\n", lf);
}

int main(void) {
  char path[512];
  ttb_error err;
  CHECK_INT(ttb_mkdirs(TEST_TMP "/write/a/b", &err), TTB_OK);
  CHECK_INT(ttb_mkdirs(TEST_TMP "/write/a/b", &err), TTB_OK); /* exists already */
  CHECK_INT(ttb_mkdirs(TEST_TMP "/atomic", &err), TTB_OK);
  remove(TEST_TMP "/atomic/h.csv");
  snprintf(path, sizeof path, "%s", TEST_TMP "/write/a/b/h.csv");
  test_write(path);
  test_atomic(TEST_TMP "/atomic", TEST_TMP "/atomic/h.csv");
  test_write_error();
  test_line_ends(TEST_TMP "/write");
  return test_report("test_csv");
}
