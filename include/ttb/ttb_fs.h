/*
 * ttb_fs.h: atomic file replacement and directory creation.
 *
 * Every writer of the runtime goes through ttb_atomic_*: it writes a
 * temporary file in the target's directory, and ttb_atomic_commit flushes,
 * fsyncs and renames it over the target, so the target is either the old file
 * or the complete new one, never a partial one.
 */
#ifndef TTB_FS_H
#define TTB_FS_H

#include <stdio.h>

#include "ttb_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_atomic {
  FILE *fp;   /* write the new contents here */
  char *path; /* the target */
  char *tmp;  /* the temporary file, in the target's directory */
} ttb_atomic;

/* Creates the temporary file for target path and opens a->fp on it. */
int ttb_atomic_open(ttb_atomic *a, const char *path, ttb_error *err);

/* Flushes, fsyncs and closes a->fp, then renames the temporary file over the
   target. On any failure the temporary file is removed and the target left as
   it was. a is released either way. */
int ttb_atomic_commit(ttb_atomic *a, ttb_error *err);
/* The cause of an earlier failed write on fp (ferror set), which the stream
   keeps no record of: the errno of flushing it again and writing a byte to
   its file now (a full disk is full still: ENOSPC, "No space left on
   device"), EIO when that succeeds. For a file about to be discarded. */
int ttb_write_error(FILE *fp);

/* Closes and removes the temporary file; the target is untouched. */
void ttb_atomic_abort(ttb_atomic *a);

/* A set of result files replaced together (a run's CSV, summary and plot):
   each is written in a private folder in out_dir (.ttb.<pid>.XXXXXX, locked
   by its run while it lives: a lock file under fcntl's write lock), and
   commit moves them all into place at the end, with signals held, after
   writing a journal of its renames into the folder; so an interrupted run
   leaves the old set or the new one, not a mix. A run killed outright
   (kill -9, a crash) leaves its folder; the next set opened in out_dir finds
   it unlocked, replays its journal when it was committing (the whole new set
   is then in place) and removes it. ttb_fileset.c. */
#define TTB_FILESET_MAX 16
typedef struct ttb_fileset {
  char out[4096], dir[4096];
  int n;
  char name[TTB_FILESET_MAX][256];
  int lock; /* the private folder's lock file, -1 when it has none */
} ttb_fileset;

/* Creates out_dir (mkdir -p), recovers the folders dead runs left in it
   (above), and creates the private folder. */
int ttb_fileset_open(ttb_fileset *fs, const char *out_dir, ttb_error *err);
/* Where member `name` is to be written (in the private folder), into path
   (a name asked for again is the same member); -1 when the set is full, the
   path too long, or name is not a plain file name (a '/', "..", or one of
   the folder's own: .lock, .commit). */
int ttb_fileset_path(ttb_fileset *fs, const char *name, char *path, size_t size);
/* Moves every member written into out_dir; the names in stale (NULL-ended)
   that were not written are removed from out_dir, as they belong to an older
   run. The private folder is removed either way. */
int ttb_fileset_commit(ttb_fileset *fs, const char *const *stale, ttb_error *err);
void ttb_fileset_abort(ttb_fileset *fs);

/* Files and folders to remove should the process be stopped by a signal:
   temporaries register themselves here (ttb_atomic_*, ttb_fileset_*), and a
   signal handler calls ttb_cleanup_run, which only unlinks and rmdirs. */
void ttb_cleanup_add(const char *path);
void ttb_cleanup_drop(const char *path);
void ttb_cleanup_run(void);

/* Whether path (e.g. a data file named by a user) can be read as an input
   of at most max_bytes: a regular file (not a directory, device or pipe), or
   TTB_EIO naming it as `what`. The file is opened without blocking and
   checked on its descriptor, so a FIFO in its place does not hang. */
int ttb_input_file(const char *path, long max_bytes, const char *what, ttb_error *err);

/* The whole of the regular file path (checked as ttb_input_file does, on the
   descriptor it reads), NUL-terminated, its length in *len (when len is not
   NULL), to be freed; NULL with err naming path as `what`. Every description
   file a user may be handed (model, block, fit, bridge, overrides) is read
   through it. */
char *ttb_read_regular(const char *path, long max_bytes, const char *what, size_t *len,
                       ttb_error *err);

/* The whole text of path (a file or a pipe, "-" standard input) up to
   max_bytes, NUL-terminated, to be freed; NULL with err naming path as
   `what` when it cannot be read, is a directory or is longer. */
char *ttb_read_text(const char *path, long max_bytes, const char *what, ttb_error *err);

/* mkdir -p path (mode 0777 before umask). */
int ttb_mkdirs(const char *path, ttb_error *err);

#ifdef __cplusplus
}
#endif
#endif
