/* ttb_gnuplot.c: gnuplot launcher (its commands on a pipe, ttb_spawn.h). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_gnuplot.h"

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ttb_fs.h"
#include "ttb_paths.h"
#include "ttb_spawn.h"
#include "ttb_text.h"

/* The first text of the script being written that ttb_gnuplot_string
 * refused, shown escaped; empty while none was. One per thread: a script is
 * written by the thread that draws it. */
static __thread char refused[160];

void ttb_gnuplot_string(FILE *gp, const char *s) {
  const char *c;
  for (c = s; *c; c++)
    if ((unsigned char)*c < 0x20 || *c == 0x7f) {
      if (!refused[0]) ttb_text_shown(refused, sizeof refused, s, 0);
      fputs("''", gp);
      return;
    }
  fputc('\'', gp);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', gp);
    fputc(*s, gp);
  }
  fputc('\'', gp);
}

/* The script script(gp, ctx) writes, with terminal and output set, in a
 * buffer (*text, *len; the caller frees it); TTB_EINVAL when it holds text
 * ttb_gnuplot_string refused. */
static int script_text(const char *tmp, int width, int height, int font_pt,
                       ttb_gnuplot_script_fn script, const void *ctx, char **text, size_t *len,
                       ttb_error *err) {
  FILE *gp = open_memstream(text, len);
  if (!gp) return ttb_fail(err, TTB_ENOMEM, "out of memory writing a plot's script");
  refused[0] = '\0';
  fprintf(gp, "set terminal pngcairo size %d,%d noenhanced font 'sans,%d'\nset output ",
          width, height, font_pt);
  ttb_gnuplot_string(gp, tmp);
  fputc('\n', gp);
  script(gp, ctx);
  fputs("set output\n", gp);
  if (fclose(gp) != 0) {
    free(*text);
    return ttb_fail(err, TTB_ENOMEM, "out of memory writing a plot's script");
  }
  if (refused[0]) {
    free(*text);
    return ttb_fail(err, TTB_EINVAL,
                    "a plot's title, label or path holds a control character: \"%s\"", refused);
  }
  return 0;
}

/* Whether the file at path is a whole PNG: its signature first and its IEND
   chunk last. A gnuplot that ran out of disk space leaves a file that lacks
   its end, and exits 0 all the same. */
static int whole_png(const char *path) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  unsigned char head[8], tail[12];
  FILE *fp = fopen(path, "rb");
  int ok = fp && fread(head, 1, 8, fp) == 8 && memcmp(head, sig, 8) == 0 &&
           fseek(fp, -12L, SEEK_END) == 0 && fread(tail, 1, 12, fp) == 12 &&
           memcmp(tail, iend, 12) == 0;
  if (fp) fclose(fp);
  return ok;
}

int ttb_gnuplot_png(const char *path, int width, int height, int font_pt,
                    ttb_gnuplot_script_fn script, const void *ctx, ttb_error *err) {
  const char *prog = getenv("TTB_GNUPLOT");
  char *argv[2];
  ttb_atomic a;
  ttb_child child;
  FILE *gp;
  struct stat st;
  struct sigaction ignore, old;
  char *text;
  size_t len;
  int rc, wrote;

  if (ttb_text_has_control(path, 0)) {
    char shown[512];
    return ttb_fail(err, TTB_EINVAL, "the plot's path holds a control character: \"%s\"",
                    ttb_text_shown(shown, sizeof shown, path, 0));
  }
  if (!prog || !*prog) prog = "gnuplot";
  if (!ttb_have_program(prog))
    return ttb_fail(err, TTB_ENOGNUPLOT, "gnuplot (%s) not found; %s not plotted", prog, path);
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  if ((rc = script_text(a.tmp, width, height, font_pt, script, ctx, &text, &len, err))) {
    ttb_atomic_abort(&a);
    return rc;
  }
  argv[0] = (char *)prog;
  argv[1] = NULL;
  if (ttb_spawn(&child, argv, NULL, 1, err) || !(gp = child.in)) {
    free(text);
    ttb_atomic_abort(&a);
    return ttb_fail(err, TTB_EPLOT, "cannot start gnuplot (%s)", prog);
  }
  ignore.sa_handler = SIG_IGN; /* a gnuplot that dies early must not kill us */
  sigemptyset(&ignore.sa_mask);
  ignore.sa_flags = 0;
  sigaction(SIGPIPE, &ignore, &old);
  fwrite(text, 1, len, gp);
  free(text);
  rc = ttb_spawn_wait(&child, "gnuplot", err);
  sigaction(SIGPIPE, &old, NULL);
  wrote = rc == 0 && stat(a.tmp, &st) == 0 && st.st_size > 0;
  if (!wrote || !whole_png(a.tmp)) {
    char why[TTB_ERROR_MAX];
    snprintf(why, sizeof why, "%s", rc && err ? err->msg
                                    : !wrote ? "it wrote nothing"
                                             : "the PNG lacks its end (IEND chunk): a full disk?");
    ttb_atomic_abort(&a);
    return ttb_fail(err, TTB_EPLOT, "gnuplot (%s) failed writing %s: %s", prog, path, why);
  }
  return ttb_atomic_commit(&a, err); /* fsyncs the file gnuplot wrote */
}
