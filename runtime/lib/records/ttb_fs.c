/* ttb_fs.c: atomic file replacement and mkdir -p (POSIX). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_fs.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- the cleanup registry: fixed slots, read lock-free by a signal handler ---- */

#define CLEANUP_SLOTS 64
static char cleanup_path[CLEANUP_SLOTS][4096];
static volatile sig_atomic_t cleanup_used[CLEANUP_SLOTS];
static pthread_mutex_t cleanup_lock = PTHREAD_MUTEX_INITIALIZER;

void ttb_cleanup_add(const char *path) {
  int i;
  pthread_mutex_lock(&cleanup_lock);
  for (i = 0; i < CLEANUP_SLOTS; i++)
    if (!cleanup_used[i]) {
      snprintf(cleanup_path[i], sizeof cleanup_path[i], "%s", path);
      cleanup_used[i] = 1;
      break;
    }
  pthread_mutex_unlock(&cleanup_lock);
}

void ttb_cleanup_drop(const char *path) {
  int i;
  pthread_mutex_lock(&cleanup_lock);
  for (i = 0; i < CLEANUP_SLOTS; i++)
    if (cleanup_used[i] && strcmp(cleanup_path[i], path) == 0) {
      cleanup_used[i] = 0;
      break;
    }
  pthread_mutex_unlock(&cleanup_lock);
}

void ttb_cleanup_run(void) {
  int i;
  for (i = CLEANUP_SLOTS - 1; i >= 0; i--) /* files before the folders they are in */
    if (cleanup_used[i] && unlink(cleanup_path[i]) != 0) rmdir(cleanup_path[i]);
}

static void release(ttb_atomic *a) {
  if (a->tmp) ttb_cleanup_drop(a->tmp);
  free(a->path);
  free(a->tmp);
  a->fp = NULL;
  a->path = a->tmp = NULL;
}

/* The temporary name is "<path>.tmp.<pid>.<n>", created with O_EXCL and mode
   0666 (so the umask applies, unlike mkstemp's 0600). */
int ttb_atomic_open(ttb_atomic *a, const char *path, ttb_error *err) {
  size_t len = strlen(path) + 64;
  unsigned n;
  int fd = -1;
  a->fp = NULL;
  a->path = malloc(strlen(path) + 1);
  a->tmp = malloc(len);
  if (!a->path || !a->tmp) {
    release(a);
    return ttb_fail(err, TTB_ENOMEM, "out of memory opening %s", path);
  }
  strcpy(a->path, path);
  for (n = 0; n < 1000 && fd < 0; n++) {
    snprintf(a->tmp, len, "%s.tmp.%ld.%u", path, (long)getpid(), n);
    fd = open(a->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    int e = errno;
    release(a);
    return ttb_fail(err, TTB_EIO, "cannot create a temporary file next to %s: %s", path,
                    strerror(e));
  }
  ttb_cleanup_add(a->tmp);
  a->fp = fdopen(fd, "w");
  if (!a->fp) {
    int e = errno;
    close(fd);
    unlink(a->tmp);
    release(a);
    return ttb_fail(err, TTB_EIO, "cannot open a stream for %s: %s", path, strerror(e));
  }
  return 0;
}

int ttb_write_error(FILE *fp) {
  int e;
  clearerr(fp);
  errno = 0;
  if (fflush(fp) == 0 && write(fileno(fp), "\n", 1) == 1) return EIO;
  e = errno;
  return e ? e : EIO;
}

int ttb_atomic_commit(ttb_atomic *a, ttb_error *err) {
  int e = 0, rc = 0;
  if (ferror(a->fp))
    e = ttb_write_error(a->fp);
  else if (fflush(a->fp) != 0 || fsync(fileno(a->fp)) != 0)
    e = errno;
  if (fclose(a->fp) != 0 && !e) e = errno;
  a->fp = NULL;
  if (!e && rename(a->tmp, a->path) != 0) e = errno;
  if (e) {
    unlink(a->tmp);
    rc = ttb_fail(err, TTB_EIO, "cannot write %s: %s", a->path, strerror(e));
  }
  release(a);
  return rc;
}

void ttb_atomic_abort(ttb_atomic *a) {
  if (a->fp) fclose(a->fp);
  if (a->tmp) unlink(a->tmp);
  release(a);
}

int ttb_mkdirs(const char *path, ttb_error *err) {
  size_t len = strlen(path), i;
  char *buf = malloc(len + 1);
  int rc = 0;
  if (!buf) return ttb_fail(err, TTB_ENOMEM, "out of memory creating %s", path);
  strcpy(buf, path);
  for (i = 1; i <= len && rc == 0; i++) {
    if (buf[i] != '/' && buf[i] != '\0') continue;
    buf[i] = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
      rc = ttb_fail(err, TTB_EIO, "cannot create directory %s: %s", buf, strerror(errno));
    buf[i] = path[i];
  }
  if (rc == 0) {
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
      rc = ttb_fail(err, TTB_EIO, "%s exists and is not a directory", path);
  }
  free(buf);
  return rc;
}

/* Opens path for reading without blocking (a FIFO neither blocks nor is read)
   and checks it is a regular file of at most max_bytes: the descriptor, or
   -1 with err set naming path as `what`. */
static int open_regular(const char *path, long max_bytes, const char *what, struct stat *st,
                        ttb_error *err) {
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    ttb_fail(err, TTB_EIO, "cannot read %s %s: %s", what, path, strerror(errno));
    return -1;
  }
  if (fstat(fd, st) != 0 || !S_ISREG(st->st_mode)) {
    ttb_fail(err, TTB_EIO, "%s %s is not a regular file", what, path);
    close(fd);
    return -1;
  }
  if (st->st_size > max_bytes) {
    ttb_fail(err, TTB_EIO, "%s %s is larger than %ld MiB", what, path, max_bytes >> 20);
    close(fd);
    return -1;
  }
  return fd;
}

int ttb_input_file(const char *path, long max_bytes, const char *what, ttb_error *err) {
  struct stat st;
  int fd = open_regular(path, max_bytes, what, &st, err);
  if (fd < 0) return TTB_EIO;
  close(fd);
  return 0;
}

char *ttb_read_regular(const char *path, long max_bytes, const char *what, size_t *len,
                       ttb_error *err) {
  struct stat st;
  int fd = open_regular(path, max_bytes, what, &st, err);
  size_t got = 0, size;
  char *text;
  if (fd < 0) return NULL;
  size = (size_t)st.st_size;
  if (!(text = malloc(size + 1))) {
    close(fd);
    ttb_fail(err, TTB_ENOMEM, "cannot read %s %s: out of memory", what, path);
    return NULL;
  }
  while (got < size) { /* a file that shrinks meanwhile ends early; one that grows is cut */
    ssize_t n = read(fd, text + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ttb_fail(err, TTB_EIO, "cannot read %s %s: %s", what, path, strerror(errno));
      close(fd);
      free(text);
      return NULL;
    }
    if (n == 0) break;
    got += (size_t)n;
  }
  close(fd);
  text[got] = '\0';
  if (len) *len = got;
  return text;
}

char *ttb_read_text(const char *path, long max_bytes, const char *what, ttb_error *err) {
  FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
  size_t len = 0, cap = 4096, n;
  char *text = NULL;
  int e = 0;
  if (!fp) {
    ttb_fail(err, TTB_EIO, "cannot read %s %s: %s", what, path, strerror(errno));
    return NULL;
  }
  for (;;) {
    char *t = realloc(text, cap + 1);
    if (!t) {
      e = ENOMEM;
      break;
    }
    text = t;
    n = fread(text + len, 1, cap - len, fp);
    len += n;
    if (len < cap) {
      if (ferror(fp)) e = errno ? errno : EIO;
      break;
    }
    if ((long)cap >= max_bytes) {
      e = EFBIG;
      break;
    }
    cap = (long)(2 * cap) > max_bytes ? (size_t)max_bytes : 2 * cap;
  }
  if (fp != stdin) fclose(fp);
  if (e) {
    free(text);
    ttb_fail(err, TTB_EIO, "cannot read %s %s: %s", what, path,
             e == EFBIG ? "it is too large" : strerror(e));
    return NULL;
  }
  text[len] = '\0';
  return text;
}
