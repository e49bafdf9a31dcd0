/* ttb_cache.c: the checked cache of generated models (POSIX, Linux /proc). */
#define _GNU_SOURCE
#include "ttb_cache.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ttb_hash.h"
#include "ttb_paths.h"

#define SUM_SUFFIX ".sum"


/* Whether st is this user's and not writable by group or others. */
static int ours(const struct stat *st) {
  return st->st_uid == geteuid() && !(st->st_mode & (S_IWGRP | S_IWOTH));
}

/* Why path (lstat'ed into st) may not be trusted as a kind ("directory",
   "file"), or NULL when it may. */
static const char *distrust(const struct stat *st, int dir) {
  if (S_ISLNK(st->st_mode)) return "is a symbolic link";
  if (dir ? !S_ISDIR(st->st_mode) : !S_ISREG(st->st_mode))
    return dir ? "is not a directory" : "is not a regular file";
  if (st->st_uid != geteuid()) return "belongs to another user";
  if (st->st_mode & (S_IWGRP | S_IWOTH)) return "is writable by group or others";
  return NULL;
}

static int refuse(ttb_error *err, const char *path, const char *why) {
  return ttb_fail(err, TTB_EIO,
                  "the model cache %s %s: ttb does not load code from it (remove it, or set "
                  "XDG_CACHE_HOME to a folder of your own)",
                  path, why);
}

/* Removes dir and everything in it, following no link (an entry is flat,
   but a killed ttbgen may leave its private folder inside). */
static void remove_tree(const char *dir) {
  DIR *d = opendir(dir);
  struct dirent *de;
  if (d) {
    while ((de = readdir(d))) {
      char path[TTB_PATH_MAX];
      struct stat st;
      if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0) continue;
      if (ttb_pathf(path, "%s/%s", dir, de->d_name) || lstat(path, &st) != 0) continue;
      if (S_ISDIR(st.st_mode)) remove_tree(path);
      else unlink(path);
    }
    closedir(d);
  }
  rmdir(dir);
}

/* Why dir, a folder on the way to the cache root, may not be trusted, or
   NULL: it must be root's or this user's, and writable by no one else unless
   it is sticky (as /tmp), so that no one else can swap what is inside. */
static const char *distrust_parent(const struct stat *st) {
  if (!S_ISDIR(st->st_mode)) return "is not a directory";
  if (st->st_uid != 0 && st->st_uid != geteuid()) return "belongs to another user";
  if ((st->st_mode & (S_IWGRP | S_IWOTH)) && !(st->st_mode & S_ISVTX))
    return "is writable by group or others";
  return NULL;
}

/* The next component of *p (skipping slashes) into c; 0 when none is left. */
static int next_component(const char **p, char *c) {
  size_t n;
  while (**p == '/') (*p)++;
  n = strcspn(*p, "/");
  if (n == 0) return 0;
  memcpy(c, *p, n);
  c[n] = '\0';
  *p += n;
  return 1;
}

/* Opens folder c in the checked folder fd at real (creating it 0700 when
   missing), no link followed: the descriptor, -1 (errno) otherwise. */
static int open_below(int fd, const char *c) {
  int nfd = openat(fd, c, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (nfd < 0 && errno == ENOENT && (mkdirat(fd, c, 0700) == 0 || errno == EEXIST))
    nfd = openat(fd, c, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  return nfd;
}

/* Walks the absolute path from "/" one folder at a time through descriptors,
   making the missing ones, into real (its path with no link, "." or ".."):
   every folder on the way is checked (distrust_parent) on the descriptor the
   next one is opened from. A link (or "..") is resolved by realpath() and the
   walk starts again on the result, at most 40 times (a loop of links ends). */
static int walk_parents(const char *path, char *real, ttb_error *err) {
  char cur[TTB_PATH_MAX], c[TTB_PATH_MAX], link[TTB_PATH_MAX];
  int hops;
  if (ttb_pathf(cur, "%s", path)) return ttb_fail(err, TTB_EIO, "cache path too long");
  for (hops = 0; hops < 40; hops++) {
    const char *p = cur, *why;
    struct stat st;
    int fd = open("/", O_RDONLY | O_DIRECTORY | O_CLOEXEC), nfd, again = 0, up;
    strcpy(real, "");
    while (fd >= 0 && !again && next_component(&p, c)) {
      if (strcmp(c, ".") == 0) continue;
      up = strcmp(c, "..") == 0;
      nfd = up ? -1 : open_below(fd, c);
      if (up || (nfd < 0 && fstatat(fd, c, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode))) {
        /* a link (or ".."): resolved, and the result walked again */
        if (ttb_pathf(link, "%s/%s", real, c) || !realpath(link, c) || ttb_pathf(cur, "%s%s", c, p))
          break;
        again = 1;
        continue;
      }
      if (nfd < 0) break;
      if (fstat(nfd, &st) != 0 || (why = distrust_parent(&st))) {
        close(nfd);
        close(fd);
        return ttb_fail(err, TTB_EIO,
                        "the folder %s/%s above the model cache %s: ttb does not keep code "
                        "under it (set XDG_CACHE_HOME to a folder of your own)",
                        real, c, why ? why : "cannot be read");
      }
      close(fd);
      fd = nfd;
      if (ttb_pathf(link, "%s/%s", real, c) || ttb_pathf(real, "%s", link)) break;
    }
    if (fd >= 0) close(fd);
    if (again) continue;
    if (fd < 0 || *p) break;
    if (!*real) strcpy(real, "/");
    return 0;
  }
  return ttb_fail(err, TTB_EIO, "cannot make or use the folder %s of the model cache: %s", path,
                  hops == 40 ? "too many symbolic links" : strerror(errno));
}

/* Removes the temporaries under root of runs that ended: a run holds a lock
   (flock) on its temporary while it lives, wherever it runs (another
   container, another PID namespace), and the kernel drops it when it dies. */
static void remove_stale(const char *root) {
  DIR *d = opendir(root);
  struct dirent *de;
  if (!d) return;
  while ((de = readdir(d))) {
    char path[TTB_PATH_MAX];
    struct stat st;
    int fd;
    if (!strstr(de->d_name, ".tmp.") || ttb_pathf(path, "%s/%s", root, de->d_name)) continue;
    fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (fstat(fd, &st) == 0 && ours(&st) && flock(fd, LOCK_EX | LOCK_NB) == 0) remove_tree(path);
    close(fd);
  }
  closedir(d);
}

int ttb_cache_root(char *root, ttb_error *err) {
  const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
  char parent[TTB_PATH_MAX], abs[TTB_PATH_MAX], real[TTB_PATH_MAX], cwd[TTB_PATH_MAX];
  struct stat st;
  const char *why;
  int rc;
  if (xdg && *xdg ? ttb_pathf(parent, "%s", xdg) : home && *home ? ttb_pathf(parent, "%s/.cache", home) : -1)
    return ttb_fail(err, TTB_EIO, "no cache directory: set XDG_CACHE_HOME or HOME");
  if (parent[0] != '/' && (!getcwd(cwd, sizeof cwd) || ttb_pathf(abs, "%s/%s", cwd, parent)))
    return ttb_fail(err, TTB_EIO, "cache path too long");
  if ((rc = walk_parents(parent[0] == '/' ? parent : abs, real, err))) return rc;
  if (ttb_pathf(root, "%s/ttb", strcmp(real, "/") ? real : ""))
    return ttb_fail(err, TTB_EIO, "cache path too long");
  if (mkdir(root, 0700) != 0 && errno != EEXIST)
    return ttb_fail(err, TTB_EIO, "cannot create the model cache %s: %s", root, strerror(errno));
  if (lstat(root, &st) != 0)
    return ttb_fail(err, TTB_EIO, "cannot use the model cache %s: %s", root, strerror(errno));
  if ((why = distrust(&st, 1))) return refuse(err, root, why);
  remove_stale(root);
  return 0;
}

/* The stored sum of so into sum; -1 when missing or unsafe. */
static int read_sum(const char *so, uint64_t *sum) {
  char path[TTB_PATH_MAX], text[32];
  struct stat st;
  ssize_t n;
  int fd;
  if (ttb_pathf(path, "%s" SUM_SUFFIX, so)) return -1;
  if ((fd = open(path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC)) < 0) return -1;
  n = fstat(fd, &st) == 0 && !distrust(&st, 0) ? read(fd, text, sizeof text - 1) : -1;
  close(fd);
  if (n != 16) return -1;
  text[n] = '\0';
  *sum = strtoull(text, NULL, 16);
  return 0;
}

/* The sum of the file open at fd for the entry of key seal: the key, then
   the content, so that a shared object and its sum copied from another
   entry do not match. */
static int hash_fd(int fd, const char *seal, uint64_t *h) {
  unsigned char buf[65536];
  ssize_t n;
  *h = ttb_hash_bytes(TTB_HASH_START, seal, strlen(seal) + 1);
  while ((n = read(fd, buf, sizeof buf)) > 0) *h = ttb_hash_bytes(*h, buf, (size_t)n);
  return n < 0 ? -1 : 0;
}

/* Opens so when it is ours and matches its sum for seal: the descriptor, or
   -1 with why. */
static int open_checked(const char *so, const char *seal, const char **why) {
  struct stat st;
  uint64_t want, got;
  int fd = open(so, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    *why = errno == ELOOP ? "is a symbolic link" : "cannot be opened";
    return -1;
  }
  if (fstat(fd, &st) != 0 || (*why = distrust(&st, 0))) {
    if (!*why) *why = "cannot be read";
    close(fd);
    return -1;
  }
  if (read_sum(so, &want) != 0 || hash_fd(fd, seal, &got) != 0 || got != want) {
    *why = "does not match the checksum ttb wrote when it made this entry (truncated, changed, "
           "copied or stale)";
    close(fd);
    return -1;
  }
  return fd;
}

int ttb_cache_lookup(const char *root, const char *key, const char *name, const char *seal,
                     char *so, ttb_error *err) {
  char dir[TTB_PATH_MAX];
  struct stat st;
  const char *why = NULL;
  int fd;
  if (ttb_pathf(dir, "%s/%s", root, key) || ttb_pathf(so, "%s/%s.so", dir, name))
    return ttb_fail(err, TTB_EIO, "cache path too long under %s", root);
  if (lstat(dir, &st) != 0) return 0;
  if ((why = distrust(&st, 1))) return refuse(err, dir, why);
  if ((fd = open_checked(so, seal, &why)) >= 0) {
    close(fd);
    return 1;
  }
  remove_tree(dir); /* ours, and not usable: made again */
  return 0;
}

int ttb_cache_begin(const char *root, const char *key, char *tmp, int *lock, ttb_error *err) {
  int tries;
  for (tries = 0; tries < 8; tries++) {
    struct stat st;
    if (ttb_pathf(tmp, "%s/%s.tmp.%ld.XXXXXX", root, key, (long)getpid()))
      return ttb_fail(err, TTB_EIO, "cache path too long under %s", root);
    if (!mkdtemp(tmp)) /* mode 0700 */
      return ttb_fail(err, TTB_EIO, "cannot create a directory in the model cache %s: %s", root,
                      strerror(errno));
    *lock = open(tmp, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (*lock >= 0 && flock(*lock, LOCK_EX | LOCK_NB) == 0 && fstat(*lock, &st) == 0 &&
        st.st_nlink > 0)
      return 0;
    if (*lock >= 0) close(*lock); /* another run took it for stale before the lock: again */
    rmdir(tmp);
  }
  return ttb_fail(err, TTB_EIO, "cannot lock a directory in the model cache %s", root);
}

void ttb_cache_discard(const char *tmp, int lock) {
  remove_tree(tmp);
  close(lock);
}

/* Writes the sum of the shared object tmpso for the entry of key seal beside it. */
static int seal_entry(const char *tmpso, const char *seal, ttb_error *err) {
  char path[TTB_PATH_MAX], hex[17];
  uint64_t h;
  int fd = open(tmpso, O_RDONLY | O_NOFOLLOW | O_CLOEXEC), ok;
  FILE *fp;
  if (fd < 0 || hash_fd(fd, seal, &h) != 0) {
    if (fd >= 0) close(fd);
    return ttb_fail(err, TTB_EGEN, "cannot read the generated %s", tmpso);
  }
  close(fd);
  ttb_hash_hex(h, hex);
  if (ttb_pathf(path, "%s" SUM_SUFFIX, tmpso) || !(fp = fopen(path, "wx")))
    return ttb_fail(err, TTB_EIO, "cannot write the checksum of %s", tmpso);
  ok = fputs(hex, fp) >= 0;
  if (fclose(fp) != 0 || !ok) return ttb_fail(err, TTB_EIO, "cannot write the checksum of %s", tmpso);
  return 0;
}

int ttb_cache_commit(const char *root, const char *key, const char *name, const char *seal,
                     const char *tmp, int lock, char *so, ttb_error *err) {
  char dir[TTB_PATH_MAX], tmpso[TTB_PATH_MAX];
  int rc;
  if (ttb_pathf(dir, "%s/%s", root, key) || ttb_pathf(tmpso, "%s/%s.so", tmp, name) ||
      ttb_pathf(so, "%s/%s.so", dir, name)) {
    ttb_cache_discard(tmp, lock);
    return ttb_fail(err, TTB_EIO, "cache path too long under %s", root);
  }
  if ((rc = seal_entry(tmpso, seal, err)) == 0 && rename(tmp, dir) == 0) {
    close(lock);
    return 0;
  }
  if (rc) {
    ttb_cache_discard(tmp, lock);
    return rc;
  }
  rc = errno;
  if (ttb_cache_lookup(root, key, name, seal, so, err) == 1) { /* another run was first */
    ttb_cache_discard(tmp, lock);
    return 0;
  }
  if (rename(tmp, dir) == 0) { /* its invalid entry was just removed */
    close(lock);
    return 0;
  }
  ttb_cache_discard(tmp, lock);
  return ttb_fail(err, TTB_EIO, "cannot move the generated model into %s: %s", dir, strerror(rc));
}

char *ttb_cache_read(const char *path) {
  struct stat st;
  char *text;
  ssize_t n;
  int fd = open(path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return NULL;
  if (fstat(fd, &st) != 0 || distrust(&st, 0) || st.st_size > (1 << 20) ||
      !(text = malloc((size_t)st.st_size + 1))) {
    close(fd);
    return NULL;
  }
  n = read(fd, text, (size_t)st.st_size);
  close(fd);
  if (n != st.st_size) {
    free(text);
    return NULL;
  }
  text[n] = '\0';
  return text;
}

void ttb_cache_remove(const char *root, const char *key) {
  char dir[TTB_PATH_MAX];
  struct stat st;
  if (!ttb_pathf(dir, "%s/%s", root, key) && lstat(dir, &st) == 0 && !distrust(&st, 1)) remove_tree(dir);
}

int ttb_cache_load(const char *so, const char *seal, void **dl, int *fd, ttb_error *err) {
  const char *why = NULL;
  char proc[64];
  *fd = open_checked(so, seal, &why);
  *dl = NULL;
  if (*fd < 0) return ttb_fail(err, TTB_EDLOPEN, "the generated model %s %s", so, why);
  snprintf(proc, sizeof proc, "/proc/self/fd/%d", *fd);
  *dl = dlopen(proc, RTLD_NOW | RTLD_LOCAL);
  if (!*dl) {
    close(*fd);
    *fd = -1;
    return ttb_fail(err, TTB_EDLOPEN, "cannot load the generated model %s: %s", so, dlerror());
  }
  return 0;
}
