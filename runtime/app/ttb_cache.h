/*
 * ttb_cache.h: the cache of generated models, which trusts nothing it did not
 * write itself.
 *
 *   <root>        $XDG_CACHE_HOME/ttb, else $HOME/.cache/ttb; created 0700
 *   <root>/<key>/ one entry: <name>.so, <name>.so.sum (written by ttb when the
 *                 entry is made: the hash of the entry's seal, the model's
 *                 whole key, and of the shared object), <name>.deps (the user's
 *                 blocks it loaded), <name>.c, <name>.h, ttbgen.log
 *
 * The root is reached from "/" one folder at a time, each checked to be
 * root's or this user's and writable by no one else (or sticky, as /tmp)
 * before the next is opened from it. The root, an entry and its files are used
 * only when they are this user's, not writable by group or others, and not
 * symbolic links; a shared object is loaded only through the descriptor its
 * sum was checked on, so it cannot be swapped in between, and only when its
 * sum holds for the seal asked for, so that one copied from another entry (or
 * an entry whose blocks changed since) is made again. An entry of ours that
 * fails a check (truncated, patched, copied, files missing) is removed and
 * made again; anything not ours is refused with a message. Entries are made in
 * a private temporary directory <key>.tmp.<pid>.XXXXXX, locked (flock) while
 * its run lives, that is renamed into place, so concurrent runs never see half
 * an entry; a temporary nobody holds locked is of a run that ended (killed,
 * wherever it ran) and is removed when the root is next opened.
 */
#ifndef TTB_CACHE_H
#define TTB_CACHE_H

#include <stddef.h>

#include "ttb_paths.h"
#include "ttb_status.h"

/* The cache root (created 0700 when missing, its real path, stale
   temporaries removed) into root; TTB_EIO when it cannot be made or is not
   safe to use (the message says why). */
int ttb_cache_root(char *root, ttb_error *err);

/* Whether root/key holds a valid entry for name sealed with seal: 1 (so =
   its shared object), 0 when there is none (an invalid one of ours is
   removed), < 0 when it is not safe to use. */
int ttb_cache_lookup(const char *root, const char *key, const char *name, const char *seal,
                     char *so, ttb_error *err);

/* A new private temporary directory for an entry into tmp, locked through
   the descriptor *lock while this process lives. */
int ttb_cache_begin(const char *root, const char *key, char *tmp, int *lock, ttb_error *err);

/* Seals tmp (it must hold <name>.so) with seal and renames it to root/key;
   when another run was first, its entry is used if valid. so = the entry's
   shared object. tmp is gone and lock closed after it, whatever it returns. */
int ttb_cache_commit(const char *root, const char *key, const char *name, const char *seal,
                     const char *tmp, int lock, char *so, ttb_error *err);

/* Removes tmp and its files, and closes its lock. */
void ttb_cache_discard(const char *tmp, int lock);

/* The text of file path in an entry when it is trustworthy (ours, regular,
   not a link), to be freed; NULL otherwise. */
char *ttb_cache_read(const char *path);

/* Removes the entry root/key (when it is ours). */
void ttb_cache_remove(const char *root, const char *key);

/* dlopen()s the checked shared object so (whose sum must match for seal) through
   /proc/self/fd/<fd>; *dl = the handle, *fd = the descriptor, to be closed
   after dlclose (while it is open no other model loaded after it gets the same
   /proc path, which dlopen would take for this library). TTB_EDLOPEN when it
   cannot be loaded or fails its checks. */
int ttb_cache_load(const char *so, const char *seal, void **dl, int *fd, ttb_error *err);

#endif
