/* ttb_plot.c: gnuplot driver (POSIX popen). */
#define _POSIX_C_SOURCE 200809L
#include "ttb_plot.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "ttb_fs.h"

/* s as a gnuplot single-quoted string ('' stands for '). */
static void put_gp_string(FILE *fp, const char *s) {
  fputc('\'', fp);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', fp);
    fputc(*s, fp);
  }
  fputc('\'', fp);
}

/* s as a shell single-quoted word, for popen. */
static int shell_quote(char *buf, size_t size, const char *s) {
  size_t k = 0;
  buf[k++] = '\'';
  for (; *s; s++) {
    if (k + 5 >= size) return -1;
    if (*s == '\'') {
      memcpy(buf + k, "'\\''", 4);
      k += 4;
    } else {
      buf[k++] = *s;
    }
  }
  if (k + 2 > size) return -1;
  buf[k++] = '\'';
  buf[k] = '\0';
  return 0;
}

static void write_script(FILE *gp, const char *tmp, const ttb_record *r, const int *cols,
                         int n, const char *title) {
  int ncolumns = n <= 4 ? 1 : n <= 16 ? 2 : 3;
  int nrows = (n + ncolumns - 1) / ncolumns, k;
  long i;
  fprintf(gp, "set terminal pngcairo size %d,%d noenhanced font 'sans,9'\nset output ",
          640 * ncolumns, 60 + 220 * nrows);
  put_gp_string(gp, tmp);
  fputs("\n$data << EOD\n", gp);
  for (i = 0; i < r->nrow; i++) {
    fprintf(gp, "%.10g", TTB_RECORD_AT(r, i, -1));
    for (k = 0; k < n; k++) fprintf(gp, " %.10g", TTB_RECORD_AT(r, i, cols ? cols[k] : k));
    fputc('\n', gp);
  }
  fprintf(gp, "EOD\nset multiplot layout %d,%d title ", nrows, ncolumns);
  put_gp_string(gp, title);
  fputs("\nset grid\nset xlabel 't [s]'\n", gp);
  for (k = 0; k < n; k++) {
    int j = cols ? cols[k] : k;
    char label[512];
    snprintf(label, sizeof label, "%s [%s]", r->names[j], r->units[j]);
    fputs("set title ", gp);
    put_gp_string(gp, label);
    fprintf(gp, "\nplot $data using 1:%d with lines lw 1.2 notitle\n", k + 2);
  }
  fputs("unset multiplot\nset output\n", gp);
}

int ttb_plot(const char *path, const ttb_record *r, const int *cols, int ncols,
             const char *title, ttb_error *err) {
  const char *prog = getenv("TTB_GNUPLOT");
  char cmd[4200];
  ttb_atomic a;
  FILE *gp;
  struct stat st;
  struct sigaction ignore, old;
  int rc, status;

  if (!prog || !*prog) prog = "gnuplot";
  if (!ttb_have_program(prog))
    return ttb_fail(err, TTB_ENOGNUPLOT, "gnuplot (%s) not found; %s not plotted", prog, path);
  if (shell_quote(cmd, sizeof cmd, prog))
    return ttb_fail(err, TTB_EINVAL, "gnuplot path too long: %s", prog);
  if ((rc = ttb_atomic_open(&a, path, err))) return rc;
  gp = popen(cmd, "w");
  if (!gp) {
    ttb_atomic_abort(&a);
    return ttb_fail(err, TTB_EPLOT, "cannot start gnuplot (%s)", prog);
  }
  ignore.sa_handler = SIG_IGN; /* a gnuplot that dies early must not kill us */
  sigemptyset(&ignore.sa_mask);
  ignore.sa_flags = 0;
  sigaction(SIGPIPE, &ignore, &old);
  write_script(gp, a.tmp, r, cols, cols ? ncols : r->ncol, title);
  status = pclose(gp);
  sigaction(SIGPIPE, &old, NULL);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      stat(a.tmp, &st) != 0 || st.st_size == 0) {
    ttb_atomic_abort(&a);
    return ttb_fail(err, TTB_EPLOT, "gnuplot (%s) failed writing %s (exit status %d)", prog,
                    path, WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  return ttb_atomic_commit(&a, err); /* fsyncs the file gnuplot wrote */
}
