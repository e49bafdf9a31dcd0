/* ttb_fileset.c: sets of result files replaced together (ttb_fs.h): the
   private folder, its lock, the commit journal, and the recovery of the
   folders of runs that died. */
#define _POSIX_C_SOURCE 200809L
#include "ttb_fs.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define LOCK ".lock"         /* in the private folder, locked while its run lives */
#define LOCK_NEW ".lock.new" /* the lock file before it is locked */
#define JOURNAL ".commit"    /* in the private folder: what commit moves and removes */
#define PREFIX ".ttb."       /* private folders: PREFIX<pid>.XXXXXX */

/* A write lock on all of the open file fd (fcntl: released when the process
   ends, however, and not inherited by children); 0 when taken. */
static int lock_file(int fd) {
  struct flock l;
  memset(&l, 0, sizeof l);
  l.l_type = F_WRLCK;
  l.l_whence = SEEK_SET;
  return fcntl(fd, F_SETLK, &l);
}

/* Locks the new private folder: its lock file is created under another name
   and locked before it is renamed LOCK, so that a LOCK that is not locked
   belongs to a run that ended. Without locks (a file system that has none)
   the folder is not locked, and is never taken for a dead run's. */
static void lock_folder(ttb_fileset *fs) {
  char tmp[8192], path[8192];
  snprintf(tmp, sizeof tmp, "%s/" LOCK_NEW, fs->dir);
  snprintf(path, sizeof path, "%s/" LOCK, fs->dir);
  ttb_cleanup_add(tmp);
  fs->lock = open(tmp, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fs->lock >= 0 && (lock_file(fs->lock) != 0 || rename(tmp, path) != 0)) {
    close(fs->lock);
    fs->lock = -1;
  }
  unlink(tmp);
  ttb_cleanup_drop(tmp);
  if (fs->lock >= 0) ttb_cleanup_add(path);
}

/* Whether name may be a member: a plain file name, not the folder's own. */
static int member_name(const char *name) {
  return name[0] && !strchr(name, '/') && strlen(name) < 256 && strcmp(name, ".") != 0 &&
         strcmp(name, "..") != 0 && strcmp(name, LOCK) != 0 && strcmp(name, LOCK_NEW) != 0 &&
         strcmp(name, JOURNAL) != 0 && strncmp(name, JOURNAL ".tmp.", strlen(JOURNAL) + 5) != 0;
}

/* Replays the journal of the dead run's folder dir into out: the members it
   still holds are moved into place, the stale files removed, so that a run
   killed between its renames leaves the whole new set, not a mix. */
static void roll_forward(const char *out, const char *dir) {
  char path[8192], from[8192], to[8192], *text, *line, *next;
  snprintf(path, sizeof path, "%s/" JOURNAL, dir);
  if (!(text = ttb_read_text(path, 1L << 16, "a commit journal", NULL))) return;
  for (line = text; *line; line = next) {
    next = line + strcspn(line, "\n");
    if (*next) *next++ = '\0';
    if (strncmp(line, "move ", 5) == 0 && member_name(line + 5)) {
      snprintf(from, sizeof from, "%s/%s", dir, line + 5);
      snprintf(to, sizeof to, "%s/%s", out, line + 5);
      if (access(from, F_OK) == 0) rename(from, to);
    } else if (strncmp(line, "remove ", 7) == 0 && member_name(line + 7)) {
      snprintf(to, sizeof to, "%s/%s", out, line + 7);
      unlink(to);
    }
  }
  free(text);
}

/* Empties and removes folder dir (its files only: a private folder holds no
   folders). */
static void remove_folder(const char *dir) {
  char path[8192];
  struct dirent *e;
  DIR *d = opendir(dir);
  while (d && (e = readdir(d)))
    if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) {
      snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
      unlink(path);
    }
  if (d) closedir(d);
  rmdir(dir);
}

/* The private folders in out of runs that ended without removing theirs
   (kill -9, a crash, a power cut): their LOCK is no longer locked. Each is
   rolled forward when it was committing, then removed. This process's own
   folders are not looked at (closing a lock file would release its lock). */
static void recover(const char *out) {
  char mine[64], dir[4400], path[4500];
  struct dirent *e;
  DIR *d = opendir(out);
  snprintf(mine, sizeof mine, PREFIX "%ld.", (long)getpid());
  while (d && (e = readdir(d))) {
    int fd;
    if (strncmp(e->d_name, PREFIX, strlen(PREFIX)) != 0 ||
        strncmp(e->d_name, mine, strlen(mine)) == 0)
      continue;
    if (snprintf(dir, sizeof dir, "%s/%s", out, e->d_name) >= (int)sizeof dir) continue;
    snprintf(path, sizeof path, "%s/" LOCK, dir);
    if ((fd = open(path, O_RDWR | O_CLOEXEC)) < 0) continue; /* no lock: not known dead */
    if (lock_file(fd) == 0) { /* its run is gone: ours now */
      roll_forward(out, dir);
      remove_folder(dir);
    }
    close(fd);
  }
  if (d) closedir(d);
}

int ttb_fileset_open(ttb_fileset *fs, const char *out_dir, ttb_error *err) {
  int rc;
  memset(fs, 0, sizeof *fs);
  fs->lock = -1;
  if ((rc = ttb_mkdirs(out_dir, err))) return rc;
  recover(out_dir);
  snprintf(fs->out, sizeof fs->out, "%s", out_dir);
  if (snprintf(fs->dir, sizeof fs->dir, "%s/" PREFIX "%ld.XXXXXX", out_dir, (long)getpid()) >=
          (int)sizeof fs->dir ||
      !mkdtemp(fs->dir))
    return ttb_fail(err, TTB_EIO, "cannot create a folder in %s: %s", out_dir, strerror(errno));
  ttb_cleanup_add(fs->dir);
  lock_folder(fs);
  return 0;
}

int ttb_fileset_path(ttb_fileset *fs, const char *name, char *path, size_t size) {
  int i;
  if (!member_name(name) || snprintf(path, size, "%s/%s", fs->dir, name) >= (int)size) return -1;
  for (i = 0; i < fs->n; i++)
    if (strcmp(fs->name[i], name) == 0) return 0; /* asked for again: one member */
  if (fs->n == TTB_FILESET_MAX) return -1;
  snprintf(fs->name[fs->n++], sizeof fs->name[0], "%s", name);
  ttb_cleanup_add(path);
  return 0;
}

/* Removes the members, the journal and the lock from the private folder,
   and the folder. */
static void fileset_clear(ttb_fileset *fs) {
  static const char *const own[] = {JOURNAL, LOCK};
  char path[8192];
  int i;
  for (i = 0; i < fs->n; i++) {
    snprintf(path, sizeof path, "%s/%s", fs->dir, fs->name[i]);
    unlink(path);
    ttb_cleanup_drop(path);
  }
  for (i = 0; i < 2; i++) {
    snprintf(path, sizeof path, "%s/%s", fs->dir, own[i]);
    unlink(path);
    ttb_cleanup_drop(path);
  }
  if (fs->lock >= 0) close(fs->lock);
  fs->lock = -1;
  rmdir(fs->dir);
  ttb_cleanup_drop(fs->dir);
}

/* moved[i] = whether member i was written (and is to be moved). */
static void written(const ttb_fileset *fs, int *moved) {
  char path[8192];
  int i;
  for (i = 0; i < fs->n; i++) {
    snprintf(path, sizeof path, "%s/%s", fs->dir, fs->name[i]);
    moved[i] = access(path, F_OK) == 0;
  }
}

/* Whether stale name is to be removed: no member moved replaces it. */
static int is_removed(const ttb_fileset *fs, const int *moved, const char *stale) {
  int i;
  for (i = 0; i < fs->n; i++)
    if (moved[i] && strcmp(fs->name[i], stale) == 0) return 0;
  return member_name(stale);
}

/* The journal: a "move NAME" line per member moved, a "remove NAME" line
   per stale file, fsynced before the first rename. */
static int write_journal(const ttb_fileset *fs, const int *moved, const char *const *stale,
                         ttb_error *err) {
  char path[8192];
  ttb_atomic a;
  int i, rc;
  snprintf(path, sizeof path, "%s/" JOURNAL, fs->dir);
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  for (i = 0; i < fs->n; i++)
    if (moved[i]) fprintf(a.fp, "move %s\n", fs->name[i]);
  for (i = 0; stale && stale[i]; i++)
    if (is_removed(fs, moved, stale[i])) fprintf(a.fp, "remove %s\n", stale[i]);
  return ttb_atomic_commit(&a, err);
}

/* Signals are held while the set is moved into place: an interrupt then
   comes after the whole set (kill -9, which cannot be held, is rolled
   forward by the next set opened in the folder: recover). */
int ttb_fileset_commit(ttb_fileset *fs, const char *const *stale, ttb_error *err) {
  char from[8192], to[8192];
  sigset_t all, old;
  int moved[TTB_FILESET_MAX], i, rc;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, &old);
  written(fs, moved);
  if ((rc = write_journal(fs, moved, stale, err)) == 0) {
    for (i = 0; i < fs->n && rc == 0; i++) {
      if (!moved[i]) continue;
      snprintf(from, sizeof from, "%s/%s", fs->dir, fs->name[i]);
      snprintf(to, sizeof to, "%s/%s", fs->out, fs->name[i]);
      if (rename(from, to) != 0)
        rc = ttb_fail(err, TTB_EIO, "cannot write %s: %s", to, strerror(errno));
    }
    for (i = 0; rc == 0 && stale && stale[i]; i++)
      if (is_removed(fs, moved, stale[i])) {
        snprintf(to, sizeof to, "%s/%s", fs->out, stale[i]);
        unlink(to); /* an older run's, not of this set */
      }
  }
  fileset_clear(fs);
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  return rc;
}

void ttb_fileset_abort(ttb_fileset *fs) { fileset_clear(fs); }
