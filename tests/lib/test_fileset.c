/*
 * test_fileset.c: sets of files replaced together (ttb_fileset, ttb_fs.h),
 * each outcome read back from the folder:
 *  - a commit moves every member written into place, removes the stale
 *    names it did not write, and leaves no private folder;
 *  - the private folder of a run killed while committing (its lock file no
 *    longer locked, its journal there, one member moved and one not) is
 *    rolled forward by the next set opened: the whole new set, the stale
 *    file removed, the folder gone;
 *  - a dead run's folder without a journal (killed while writing) is
 *    removed, and none of its files is moved;
 *  - the folder of a run that lives (a child holding the lock) is kept, and
 *    removed once the child has ended;
 *  - a journal naming paths outside the folder ("../x") is not followed.
 */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.h"
#include "ttb_fs.h"

#define OUT TEST_TMP "/out"

static void put(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  if (!fp) exit(2);
  fputs(text, fp);
  fclose(fp);
}

/* The text of path (at most 255 bytes), "" when it cannot be read. */
static const char *got(const char *path) {
  static char buf[256];
  FILE *fp = fopen(path, "r");
  size_t n = fp ? fread(buf, 1, sizeof buf - 1, fp) : 0;
  if (fp) fclose(fp);
  buf[n] = '\0';
  return buf;
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

/* A folder as a run leaves it: out/.ttb.<pid>.<tag> with its lock file. */
static void dead_folder(const char *tag, char *dir, size_t size) {
  char path[512];
  snprintf(dir, size, OUT "/.ttb.4242424.%s", tag);
  mkdir(dir, 0700);
  snprintf(path, sizeof path, "%s/.lock", dir);
  put(path, "");
}

static void test_commit(void) {
  ttb_fileset fs;
  ttb_error err;
  char a[512], b[512];
  const char *const stale[] = {"old.png", NULL};
  put(OUT "/old.png", "an older run's plot");
  CHECK_INT(ttb_fileset_open(&fs, OUT, &err), TTB_OK);
  CHECK(ttb_fileset_path(&fs, "a.csv", a, sizeof a) == 0);
  CHECK(ttb_fileset_path(&fs, "b.csv", b, sizeof b) == 0);
  CHECK(ttb_fileset_path(&fs, "../escape", a, sizeof a) != 0);
  CHECK(ttb_fileset_path(&fs, ".lock", a, sizeof a) != 0);
  CHECK(ttb_fileset_path(&fs, "a.csv", a, sizeof a) == 0); /* again: the same member */
  CHECK_INT(fs.n, 2);
  put(a, "new a");
  put(b, "new b");
  CHECK(exists(fs.dir));
  CHECK_INT(ttb_fileset_commit(&fs, stale, &err), TTB_OK);
  CHECK(strcmp(got(OUT "/a.csv"), "new a") == 0);
  CHECK(strcmp(got(OUT "/b.csv"), "new b") == 0);
  CHECK(!exists(OUT "/old.png"));
  CHECK(!exists(fs.dir));
}

static void test_roll_forward(void) {
  ttb_fileset fs;
  ttb_error err;
  char dir[512], path[600];
  put(OUT "/a.csv", "new a"); /* moved before the kill */
  put(OUT "/b.csv", "old b"); /* not yet */
  put(OUT "/c.png", "stale");
  put(TEST_TMP "/x", "outside");
  dead_folder("commit", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/b.csv", dir);
  put(path, "new b");
  snprintf(path, sizeof path, "%s/.commit", dir);
  put(path, "move a.csv\nmove b.csv\nremove c.png\nremove ../x\nmove ../x\n");
  CHECK_INT(ttb_fileset_open(&fs, OUT, &err), TTB_OK);
  CHECK(strcmp(got(OUT "/a.csv"), "new a") == 0);
  CHECK(strcmp(got(OUT "/b.csv"), "new b") == 0);
  CHECK(!exists(OUT "/c.png"));
  CHECK(strcmp(got(TEST_TMP "/x"), "outside") == 0);
  CHECK(!exists(dir));
  ttb_fileset_abort(&fs);
  CHECK(!exists(fs.dir));
}

static void test_dead_writing(void) {
  ttb_fileset fs;
  ttb_error err;
  char dir[512], path[600];
  dead_folder("writing", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/d.csv", dir);
  put(path, "half a file");
  CHECK_INT(ttb_fileset_open(&fs, OUT, &err), TTB_OK);
  CHECK(!exists(dir));
  CHECK(!exists(OUT "/d.csv"));
  ttb_fileset_abort(&fs);
}

static void test_live(void) {
  ttb_fileset fs;
  ttb_error err;
  char dir[512], path[600], c;
  int ready[2], status;
  pid_t child;
  dead_folder("live", dir, sizeof dir);
  snprintf(path, sizeof path, "%s/.lock", dir);
  if (pipe(ready) != 0) exit(2);
  if ((child = fork()) == 0) { /* holds the lock until killed */
    struct flock l;
    int fd = open(path, O_RDWR);
    memset(&l, 0, sizeof l);
    l.l_type = F_WRLCK;
    l.l_whence = SEEK_SET;
    if (fd < 0 || fcntl(fd, F_SETLK, &l) != 0) _exit(1);
    if (write(ready[1], "x", 1) != 1) _exit(1);
    for (;;) pause();
  }
  CHECK(child > 0 && read(ready[0], &c, 1) == 1);
  CHECK_INT(ttb_fileset_open(&fs, OUT, &err), TTB_OK);
  CHECK(exists(dir)); /* its run lives */
  ttb_fileset_abort(&fs);
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  CHECK_INT(ttb_fileset_open(&fs, OUT, &err), TTB_OK);
  CHECK(!exists(dir)); /* and now it is gone */
  ttb_fileset_abort(&fs);
  close(ready[0]);
  close(ready[1]);
}

int main(void) {
  ttb_error err;
  CHECK_INT(ttb_mkdirs(OUT, &err), TTB_OK);
  test_commit();
  test_roll_forward();
  test_dead_writing();
  test_live();
  return test_report("test_fileset");
}
